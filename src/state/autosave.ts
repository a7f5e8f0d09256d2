import * as v from "valibot";
import { MAX_ID, MAX_STRIPS } from "../io";
import type { Project } from "./project";
import { putEntry, type ProjectEntry } from "./project-entry";
import { writeProject } from "./project-file";
import { readProjectFileLoading } from "./project-file-text";
import { errorOf, openStores, type BrowserStores } from "./stores";
import { stripsOf } from "./strips";

/** A pane's view as Leaflet has it: the centre as [lat, lng] and the zoom. */
export interface View {
  readonly centre: readonly [number, number];
  readonly zoom: number;
}

/**
 * What a person had open besides the project: each pane's view (the map's for the kind of map
 * it was), the tool, the selection, the layers drawn for checking, the rectified strip's opacity,
 * the strips hidden on the map. Restored on reopening.
 */
export interface Session {
  readonly strip?: View;
  readonly map?: View & { readonly kind: Project["map"]["kind"] };
  readonly tool?: string;
  readonly selected?: readonly string[];
  readonly layers?: Readonly<Record<string, boolean>>;
  /** The rectified strip's opacity, 0 to 1. */
  readonly opacity?: number;
  /** The strips hidden on the map, by id (none: every strip shown). */
  readonly hiddenStrips?: readonly string[];
}

const finite = v.pipe(v.number(), v.finite());
const ViewSchema = v.object({ centre: v.tuple([finite, finite]), zoom: finite });
const SessionSchema = v.object({
  strip: v.optional(ViewSchema),
  map: v.optional(v.object({ ...ViewSchema.entries, kind: v.picklist(["planar", "geographic"]) })),
  tool: v.optional(v.pipe(v.string(), v.maxLength(40))),
  selected: v.optional(v.pipe(v.array(v.pipe(v.string(), v.maxLength(200))), v.maxLength(100_000))),
  layers: v.optional(v.record(v.pipe(v.string(), v.maxLength(40)), v.boolean())),
  opacity: v.optional(v.pipe(finite, v.minValue(0), v.maxValue(1))),
  hiddenStrips: v.optional(v.pipe(v.array(v.pipe(v.string(), v.maxLength(MAX_ID))), v.maxLength(MAX_STRIPS))),
});

/** A session read back: undefined when it is missing or not of the shape written (it is only a convenience). */
export function readSession(value: unknown): Session | undefined {
  const r = v.safeParse(SessionSchema, value);
  return r.success ? r.output : undefined;
}

/** What the autosave found for a project. `project` is an Error when one was saved that cannot be used. */
export interface Saved {
  readonly project: Project | Error | undefined;
  readonly session: Session | undefined;
  /** The ids the reader repaired on opening (readProjectFile), a sentence each; absent when none were. */
  readonly repaired?: readonly string[];
}

/** A project saved in IndexedDB: the project file's text, and when it was written. */
export interface ProjectRecord {
  readonly stamp: number;
  readonly file: string;
}

/** The autosave's message when another tab has saved the project since this one did. */
export const OVERTAKEN =
  "another tab saved this project after this one did, so this tab no longer autosaves (it would overwrite that tab's work)";

/** Runs writes one at a time; a write asked for while one runs replaces any still waiting (the latest wins). */
class LatestWrite {
  private busy: Promise<void> | undefined;
  private next: (() => Promise<void>) | undefined;

  constructor(private readonly outcome: (error: Error | undefined) => void) {}

  write(f: () => Promise<void>): void {
    this.next = f;
    this.busy ??= this.pump();
  }

  /** Resolves once every write asked for so far has finished (or failed). */
  async flushed(): Promise<void> {
    while (this.busy) await this.busy;
  }

  private async pump(): Promise<void> {
    for (let f = this.next; f; f = this.next) {
      this.next = undefined;
      try {
        await f();
        this.outcome(undefined);
      } catch (e) {
        this.outcome(errorOf(e));
      }
    }
    this.busy = undefined;
  }
}

/** What a project's list entry keeps besides its name and last change (see ProjectEntry). */
export type EntryBase = Pick<ProjectEntry, "id" | "created" | "template">;

/**
 * The autosave of one project: after every change the project goes to IndexedDB (and, at once
 * and synchronously, to localStorage as well, so a tab closed mid-write loses nothing; on
 * opening, the later of the two wins). The session and the images a person opened (the
 * original files, by the project's image key) go to IndexedDB only. Without IndexedDB the
 * project is still kept in localStorage; `unavailable` says why images are not. With an
 * `entry`, every save also writes the project's list entry (its name, and when it changed).
 */
export class Autosave {
  /** Why IndexedDB could not be used (then images are not kept), or undefined. */
  readonly unavailable: string | undefined;
  /** Told after every project save: undefined when it is kept, else the error that stopped it. */
  onOutcome: (error: Error | undefined) => void = () => undefined;
  private readonly projectWrites = new LatestWrite((e) => this.onOutcome(e));
  private readonly sessionWrites = new LatestWrite(() => undefined);
  private readonly imageWrites = new Set<Promise<unknown>>();
  private stamp = 0;
  /** Set once another tab has saved this project after this one: this one then saves no more. */
  private overtaken = false;

  private readonly db: BrowserStores["db"];
  private readonly storage: Storage | undefined;

  /** The autosave under `key` in stores already open (see openStores); `entry`: the list entry it keeps up to date. */
  constructor(
    readonly key: string,
    private readonly stores: BrowserStores,
    private readonly entry?: EntryBase,
  ) {
    this.db = stores.db;
    this.storage = stores.storage;
    this.unavailable = stores.unavailable;
  }

  /** Open the autosave for `key`; never rejects (a refused IndexedDB leaves localStorage). */
  static async open(key: string, factory: IDBFactory | undefined, storage: Storage | undefined): Promise<Autosave> {
    return new Autosave(key, await openStores(factory, storage));
  }

  /** The saved project (the later of IndexedDB's and localStorage's) and session. */
  async load(): Promise<Saved> {
    const local = this.readLocal();
    let record: ProjectRecord | undefined, session: Session | undefined, unreadable: Error | undefined;
    if (this.db) {
      try {
        record = await this.db.projects.get<ProjectRecord>(this.key);
      } catch (e) {
        // unreadable: localStorage's copy, if any, still counts (it is the newest: a failed write removes it)
        record = undefined;
        unreadable = errorOf(e);
      }
      try {
        session = readSession(await this.db.sessions.get(this.key));
      } catch {
        session = undefined; // only a convenience
      }
    }
    const useLocal = local && (!record || !(typeof record.stamp === "number" && record.stamp >= local.stamp));
    const text = useLocal ? local.file : record?.file;
    this.stamp = Math.max(local?.stamp ?? 0, typeof record?.stamp === "number" ? record.stamp : 0);
    // Not "nothing saved": the images the saved project names must not be forgotten.
    if (text === undefined && unreadable)
      return { project: new Error(`the saved project could not be read (${unreadable.message})`), session };
    if (text === undefined) return { project: undefined, session };
    if (typeof text !== "string") {
      await this.setAsideFile(() => JSON.stringify(text) ?? String(text));
      return { project: new Error("the saved record is not a project file"), session };
    }
    try {
      // A proj string as the map's CRS is read through proj4, which the page loads on demand.
      const { project, repaired } = await readProjectFileLoading(text);
      return { project, session, ...(repaired.length ? { repaired } : {}) };
    } catch (e) {
      // The sample opens instead, and its first save would overwrite this file: a person's work, kept aside.
      await this.setAsideFile(() => text);
      return { project: errorOf(e), session };
    }
  }

  /** Where a saved project that could not be used is kept aside. */
  private get asideKey(): string {
    return `${this.key}:unusable`;
  }

  private async setAsideFile(text: () => string): Promise<void> {
    try {
      const file = text();
      if (this.db) await this.db.projects.put(this.asideKey, { stamp: Date.now(), file } satisfies ProjectRecord);
      else this.storage?.setItem(this.asideKey, file);
    } catch {
      // nothing more to do: the notice still says the saved project could not be used
    }
  }

  /** The text of the last saved project that could not be used (kept aside on opening), if any. */
  async setAside(): Promise<string | undefined> {
    try {
      const r = await this.db?.projects.get<ProjectRecord>(this.asideKey);
      if (typeof r?.file === "string") return r.file;
      return this.storage?.getItem(this.asideKey) ?? undefined;
    } catch {
      return undefined;
    }
  }

  /** localStorage's copy and its stamp (0 for one written before stamps: any IndexedDB copy is newer). */
  private readLocal(): ProjectRecord | undefined {
    try {
      const file = this.storage?.getItem(this.key);
      if (file === null || file === undefined) return undefined;
      const stamp = Number(this.storage?.getItem(`${this.key}:stamp`) ?? 0);
      return { file, stamp: Number.isFinite(stamp) ? stamp : 0 };
    } catch {
      return undefined; // storage refused (private mode)
    }
  }

  /** Save the project: localStorage now, IndexedDB next (onOutcome hears how IndexedDB's went). */
  saveProject(project: Project): void {
    // Another tab saved this project after this one last did: saving now would overwrite its work.
    if (this.overtaken || this.localStamp() > this.stamp) {
      this.overtaken = true;
      this.onOutcome(new Error(OVERTAKEN));
      return;
    }
    const file = writeProject(project);
    // Strictly increasing, even when two saves fall in one millisecond or the clock steps back.
    const stamp = (this.stamp = Math.max(this.stamp + 1, Date.now()));
    const local = this.writeLocal(file, stamp);
    const entry = this.entry && { ...this.entry, name: project.name, modified: stamp };
    const db = this.db;
    if (!db) {
      if (entry) void putEntry(this.stores, entry).catch(() => undefined); // the list finds the project by its copy too
      this.onOutcome(local);
      return;
    }
    // Kept when either copy is: localStorage's (newer) then wins on opening.
    this.projectWrites.write(async () => {
      await db.projects.put(this.key, { stamp, file } satisfies ProjectRecord).catch((e: unknown) => {
        if (local) throw e;
      });
      // Quietly: without its entry the list still finds the project by its record (and names it from the file).
      if (entry) await db.meta.put(entry.id, entry).catch(() => undefined);
    });
  }

  /** localStorage's stamp alone (0 when there is none, or storage refuses). */
  private localStamp(): number {
    try {
      const stamp = Number(this.storage?.getItem(`${this.key}:stamp`) ?? 0);
      return Number.isFinite(stamp) ? stamp : 0;
    } catch {
      return 0;
    }
  }

  /** Returns the error when localStorage refused the copy (full, or a project too big for it). */
  private writeLocal(file: string, stamp: number): Error | undefined {
    if (!this.storage) return new Error("no storage");
    try {
      this.storage.setItem(this.key, file);
      this.storage.setItem(`${this.key}:stamp`, String(stamp));
      return undefined;
    } catch (e) {
      // A stale copy must not win over IndexedDB's newer one on the next opening.
      try {
        this.storage.removeItem(this.key);
        this.storage.removeItem(`${this.key}:stamp`);
      } catch {
        // nothing more to do: IndexedDB's copy is the only one
      }
      return errorOf(e);
    }
  }

  /** Save the session (quietly: it is a convenience, never a reason to warn). */
  saveSession(session: Session): void {
    const db = this.db;
    if (db) this.sessionWrites.write(() => db.sessions.put(this.key, session));
  }

  /** Keep an image file a person opened, under the project's image key; resolves with the error, if any. */
  keepImage(imageKey: string, blob: Blob): Promise<Error | undefined> {
    const db = this.db;
    if (!db) return Promise.resolve(new Error(this.unavailable ?? "no IndexedDB"));
    const put = db.images.put(this.imageSlot(imageKey), blob).then(() => undefined, errorOf);
    this.imageWrites.add(put);
    void put.then(() => this.imageWrites.delete(put));
    return put;
  }

  /** An image kept earlier, or undefined when it is not here (never kept, or storage refused). */
  async image(imageKey: string): Promise<Blob | undefined> {
    try {
      const b = await this.db?.images.get<unknown>(this.imageSlot(imageKey));
      return b instanceof Blob ? b : undefined;
    } catch {
      return undefined;
    }
  }

  /** Delete this project's kept images that `keep` does not name (run on opening, after load). */
  async forgetImagesBut(keep: ReadonlySet<string>): Promise<number> {
    if (!this.db) return 0;
    const prefix = this.imageSlot("");
    // The images a project kept aside (one that could not be used) names are kept too.
    const aside = new Set([...((await this.setAside()) ?? "").matchAll(/"key"\s*:\s*"([^"\\]+)"/g)].map((m) => m[1]!));
    let n = 0;
    try {
      for (const slot of await this.db.images.keys()) {
        if (slot.startsWith(prefix) && !keep.has(slot.slice(prefix.length)) && !aside.has(slot.slice(prefix.length))) {
          await this.db.images.delete(slot);
          n++;
        }
      }
    } catch {
      // a later opening tries again
    }
    return n;
  }

  /** Resolves once every save asked for so far (projects, sessions, images) has reached IndexedDB (or failed). */
  async flushed(): Promise<void> {
    await Promise.all([this.projectWrites.flushed(), this.sessionWrites.flushed(), ...this.imageWrites]);
  }

  /** Images are kept per project: two projects never delete each other's images. */
  private imageSlot(imageKey: string): string {
    return imageSlot(this.key, imageKey);
  }
}

/** Where an image a project under `key` names is kept in the images store. */
export const imageSlot = (key: string, imageKey: string) => `${key}\u0000${imageKey}`;

/** The image keys a project names (a person's own images, not bundled ones): every strip's and the map's. */
export function imageKeysOf(p: Project): Set<string> {
  const refs = [...stripsOf(p).map((s) => s.strip.image), p.map.kind === "planar" ? p.map.image : p.map.raster];
  return new Set(refs.flatMap((r) => (r?.key ? [r.key] : [])));
}
