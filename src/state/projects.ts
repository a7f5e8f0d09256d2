/** The list of a person's projects: new, rename, duplicate, delete (undone until the next opening), and the old sample slots. */
import { Autosave, imageKeysOf, imageSlot, type ProjectRecord } from "./autosave";
import type { Project } from "./project";
import {
  autosaveKey,
  deleteEntry,
  ENTRY_KEY_PREFIX,
  isProjectId,
  newProjectId,
  PROJECT_KEY_PREFIX,
  putEntry,
  readEntry,
  type ProjectEntry,
} from "./project-entry";
import { readProjectFileLoading } from "./project-file-text";
import { errorOf, openStores, storageKeys, type BrowserStores } from "./stores";

/** A bundled sample as the list knows it: its id (the page's ?sample=) and its name (the version 1 slot's id). */
export interface SampleName {
  readonly id: string;
  readonly name: string;
}

/** Suffixes of the keys saved beside a project's own (its stamp, a file kept aside): not projects themselves. */
const SIDE_KEY = /:(stamp|unusable)$/;

/** The id in a project's storage key, or undefined for any other key. */
function idOfKey(key: string): string | undefined {
  if (!key.startsWith(PROJECT_KEY_PREFIX) || SIDE_KEY.test(key)) return undefined;
  const id = key.slice(PROJECT_KEY_PREFIX.length);
  return isProjectId(id) ? id : undefined;
}

/**
 * The person's projects, each with its own autosave, session and images (all under
 * `autosaveKey(id)`), listed by their entries (see ProjectEntry). A project is also found by
 * its saved record alone: the slots version 1 kept per sample (id = the sample's name) are
 * listed that way, and so is a project whose entry was never written; either gets its entry on
 * the first listing. A deletion only marks the entry; `purge` removes what is marked (on the
 * next opening of the page), so until then it can be undone.
 */
export class ProjectShelf {
  constructor(
    readonly stores: BrowserStores,
    private readonly samples: readonly SampleName[] = [],
  ) {}

  /** Open the browser's stores; never rejects (without IndexedDB the list lives in localStorage). */
  static async open(
    factory: IDBFactory | undefined,
    storage: Storage | undefined,
    samples: readonly SampleName[] = [],
  ): Promise<ProjectShelf> {
    return new ProjectShelf(await openStores(factory, storage), samples);
  }

  /** The autosave of a project, keeping its entry up to date on every save. */
  autosave(entry: Pick<ProjectEntry, "id" | "created" | "template">): Autosave {
    const { id, created, template } = entry;
    return new Autosave(autosaveKey(id), this.stores, { id, created, ...(template ? { template } : {}) });
  }

  /**
   * Every project, deleted ones included, most recently changed first: those saved (an entry
   * with no project saved under it is none), and those marked deleted.
   */
  async entries(): Promise<ProjectEntry[]> {
    const written = await this.readEntries(),
      saved = await this.savedIds();
    const found = [...written.values()].filter((e) => saved.has(e.id) || e.deleted !== undefined);
    for (const id of saved) {
      if (written.has(id)) continue;
      const entry = await this.entryFromRecord(id);
      found.push(entry);
      await putEntry(this.stores, entry).catch(() => undefined); // listed from its record again next time
    }
    return found.sort((a, b) => b.modified - a.modified || a.name.localeCompare(b.name));
  }

  /** The projects a person has (not deleted), most recently changed first. */
  async list(): Promise<ProjectEntry[]> {
    return (await this.entries()).filter((e) => e.deleted === undefined);
  }

  /** A project by id (deleted or not), or undefined. */
  async find(id: string): Promise<ProjectEntry | undefined> {
    return (await this.entries()).find((e) => e.id === id);
  }

  /** Make a project of `project` (saved at once); rejects when the browser keeps nothing. */
  async create(project: Project, template?: string): Promise<ProjectEntry> {
    const entry = { id: newProjectId(), created: Date.now(), ...(template ? { template } : {}) };
    await this.save(this.autosave(entry), project);
    return (await this.find(entry.id)) ?? { ...entry, name: project.name, modified: entry.created };
  }

  /**
   * Make a project of one read from a file (saved at once, under a new id): `keep` first moves
   * what the file embeds (its images) into the new project's storage, given the project and its
   * autosave, and returns the project to save. All or
   * nothing: a project the browser will not take is removed again, and the error says why.
   */
  async adopt(
    project: Project,
    keep: (project: Project, autosave: Autosave) => Promise<Project> = (p) => Promise.resolve(p),
  ): Promise<ProjectEntry> {
    const entry = { id: newProjectId(), created: Date.now() };
    const autosave = this.autosave(entry);
    try {
      await this.save(autosave, await keep(project, autosave));
    } catch (e) {
      await this.erase(entry.id).catch(() => undefined);
      throw errorOf(e);
    }
    return (await this.find(entry.id)) ?? { ...entry, name: project.name, modified: entry.created };
  }

  /**
   * A copy of project `id` named `name`: its file, its session and its kept images. All or
   * nothing: a copy the browser will not take is removed again, and the error says why.
   */
  async duplicate(id: string, name: string): Promise<ProjectEntry> {
    const from = await this.existing(id);
    const source = this.autosave(from);
    const saved = await source.load();
    if (!saved.project || saved.project instanceof Error)
      throw new Error(`"${from.name}" cannot be read${saved.project ? ` (${saved.project.message})` : ""}`);
    const entry = { id: newProjectId(), created: Date.now(), ...(from.template ? { template: from.template } : {}) };
    const copy = this.autosave(entry);
    try {
      for (const key of imageKeysOf(saved.project)) {
        const blob = await source.image(key);
        const refused = blob && (await copy.keepImage(key, blob));
        if (refused) throw refused;
      }
      if (saved.session) copy.saveSession(saved.session);
      await this.save(copy, { ...saved.project, name });
    } catch (e) {
      await this.erase(entry.id);
      throw new Error(`the browser's storage would not take the copy (${errorOf(e).message})`);
    }
    return (await this.find(entry.id))!;
  }

  /** Rename project `id` (not the one open in this page: that one is renamed by an undoable command). */
  async rename(id: string, name: string): Promise<void> {
    const entry = await this.existing(id);
    const autosave = this.autosave(entry);
    const saved = await autosave.load();
    if (!saved.project || saved.project instanceof Error)
      throw new Error(`"${entry.name}" cannot be read${saved.project ? ` (${saved.project.message})` : ""}`);
    await this.save(autosave, { ...saved.project, name });
  }

  /** Mark project `id` deleted: it leaves the list, and stays in storage until `purge` (undo: `restore`). */
  async remove(id: string): Promise<ProjectEntry> {
    const entry = await this.existing(id);
    const deleted = { ...entry, deleted: Math.max(Date.now(), entry.modified) };
    await putEntry(this.stores, deleted);
    return deleted;
  }

  /** Undo a deletion; false when the project is no longer there (purged meanwhile). */
  async restore(id: string): Promise<boolean> {
    const entry = await this.find(id);
    if (!entry) return false;
    const { deleted, ...kept } = entry;
    if (deleted !== undefined) await putEntry(this.stores, kept);
    return true;
  }

  /**
   * Remove for good the projects marked deleted (their file, copies, session, images, entry)
   * but those `spare` names (a page can still undo them), and the kept images no project
   * owns (nor `spare` does: a page that has not saved its project yet). Returns the ids removed.
   */
  async purge(spare: (id: string) => boolean = () => false): Promise<string[]> {
    const all = await this.entries();
    const gone = all.filter((e) => e.deleted !== undefined && !spare(e.id)).map((e) => e.id);
    for (const id of gone) await this.erase(id).catch(() => undefined); // marked still: the next opening tries again
    // Entries with nothing saved under them (an erase cut short before its last step).
    for (const id of (await this.readEntries()).keys())
      if (!all.some((e) => e.id === id)) await deleteEntry(this.stores, id).catch(() => undefined);
    const owners = new Set(all.filter((e) => !gone.includes(e.id)).map((e) => autosaveKey(e.id)));
    const db = this.stores.db;
    try {
      for (const slot of (await db?.images.keys()) ?? []) {
        const owner = slot.slice(0, Math.max(0, slot.indexOf("\u0000")));
        const id = idOfKey(owner);
        if (!owners.has(owner) && !(id !== undefined && spare(id))) await db!.images.delete(slot);
      }
    } catch {
      // a later opening tries again
    }
    return gone;
  }

  /** Everything kept under project `id`, its entry last (so that a purge cut short is marked still). */
  private async erase(id: string): Promise<void> {
    const key = autosaveKey(id),
      db = this.stores.db;
    if (db) {
      const prefix = imageSlot(key, "");
      for (const slot of await db.images.keys()) if (slot.startsWith(prefix)) await db.images.delete(slot);
      await db.sessions.delete(key);
      await db.projects.delete(`${key}:unusable`);
      await db.projects.delete(key);
    }
    try {
      for (const k of [key, `${key}:stamp`, `${key}:unusable`]) this.stores.storage?.removeItem(k);
    } catch {
      // storage refused: nothing was kept there
    }
    await deleteEntry(this.stores, id);
  }

  /** Save through an autosave and wait for it; rejects with the storage's error. */
  private async save(autosave: Autosave, project: Project): Promise<void> {
    let refused: Error | undefined;
    autosave.onOutcome = (e) => {
      refused = e;
    };
    autosave.saveProject(project);
    await autosave.flushed();
    if (refused) throw refused;
  }

  private async existing(id: string): Promise<ProjectEntry> {
    const entry = await this.find(id);
    if (!entry) throw new Error(`there is no project ${id} in this browser`);
    return entry;
  }

  /** The entries written (IndexedDB's, and localStorage's where an entry has no IndexedDB copy). */
  private async readEntries(): Promise<Map<string, ProjectEntry>> {
    const found = new Map<string, ProjectEntry>();
    const { db, storage } = this.stores;
    for (const k of storageKeys(storage)) {
      if (!k.startsWith(ENTRY_KEY_PREFIX)) continue;
      try {
        const e = readEntry(JSON.parse(storage!.getItem(k) ?? "null"));
        if (e && k === `${ENTRY_KEY_PREFIX}${e.id}`) found.set(e.id, e);
      } catch {
        // not an entry: the project is still found by its record
      }
    }
    try {
      for (const id of (await db?.meta.keys()) ?? []) {
        const e = readEntry(await db!.meta.get(id));
        if (e && e.id === id) found.set(id, e);
      }
    } catch {
      // unreadable: the projects are found by their records
    }
    return found;
  }

  /** The ids of the projects saved, in IndexedDB or localStorage. */
  private async savedIds(): Promise<Set<string>> {
    const ids = new Set<string>();
    const add = (k: string) => {
      const id = idOfKey(k);
      if (id !== undefined) ids.add(id);
    };
    storageKeys(this.stores.storage).forEach(add);
    try {
      ((await this.stores.db?.projects.keys()) ?? []).forEach(add);
    } catch {
      // unreadable: localStorage's copies still count
    }
    return ids;
  }

  /**
   * The entry of a project saved without one: a sample's slot from version 1 (id = the sample's
   * name: it was made from that sample), or an entry that was never written. Named from its file.
   */
  private async entryFromRecord(id: string): Promise<ProjectEntry> {
    const key = autosaveKey(id),
      { db, storage } = this.stores;
    let record: Partial<ProjectRecord> | undefined,
      local: string | null | undefined,
      localStamp = 0;
    try {
      record = await db?.projects.get<ProjectRecord>(key);
    } catch {
      record = undefined;
    }
    try {
      local = storage?.getItem(key);
      localStamp = Number(storage?.getItem(`${key}:stamp`) ?? 0) || 0;
    } catch {
      local = undefined;
    }
    const stamp = typeof record?.stamp === "number" && Number.isFinite(record.stamp) ? record.stamp : 0;
    const text = local && localStamp > stamp ? local : typeof record?.file === "string" ? record.file : local;
    let name = id;
    try {
      if (typeof text === "string") name = (await readProjectFileLoading(text)).project.name || id;
    } catch {
      // unusable: the id names it (opening it says why it cannot be used)
    }
    const when = Math.max(stamp, localStamp);
    const template = this.samples.find((s) => s.name === id)?.id;
    return { id, name, created: when, modified: when, ...(template ? { template } : {}) };
  }
}
