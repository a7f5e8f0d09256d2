/** The Projects list's actions: New, open, rename, duplicate, delete and its undo, and a project file opened as a project of its own. */
import {
  autosaveKey,
  copyName,
  emptyProject,
  projectNameProblem,
  renameProject,
  type Autosave,
  type Project,
  type ProjectEntry,
} from "../../state";
import { hold, holders, openLock, undoLock } from "./locks";
import { leaveOpenedNote, openedName, pageUrl } from "./opening";
import type { ProjectsActions, ProjectsDialog } from "./projects-dialog";
import type { ProjectsContext, ProjectsHost } from "./projects-ui";
import { lazyPart } from "../lazy";

/** A new project's name before the person types one. */
const UNTITLED = "Untitled project";

/** The Projects list and the New project dialog, fetched when the list is first asked for. */
const dialogs = lazyPart("projects list", async () => {
  const [{ ProjectsDialog }, { askNewProject }] = await Promise.all([
    import("./projects-dialog"),
    import("./new-project-dialog"),
  ]);
  return { ProjectsDialog, askNewProject };
});

/** The project open in this page, as the list needs it (ProjectsUi). */
export interface OpenHere {
  /** Is it the person's (not a sample as shipped)? */
  readonly owned: boolean;
  /** Its id (a template's: the id its copy gets). */
  readonly id: string;
  /** Rename it: an undoable edit (on a sample, it makes it one's own first); why not, when it cannot be. */
  renameHere(name: string): string | undefined;
  /** The bar and the page's title afresh. */
  render(p: Project): void;
}

/**
 * The person's list of projects: moving to another project loads the page afresh (after the
 * autosave has written); a deletion can be undone here until the page is reloaded.
 */
export class ProjectsList {
  /** The Projects list, made (and put in the page) when it is first shown. */
  private dialog: ProjectsDialog | undefined;
  /** Deletions this page can undo, the latest last, each with its lock (so other pages' purges spare it). */
  private readonly deletions: { entry: ProjectEntry; release(): void; wasOpen: boolean }[] = [];
  /** Set by stop: a list fetched after it is not shown. */
  private stopped = false;

  constructor(
    private readonly host: ProjectsHost,
    private readonly context: ProjectsContext,
    private readonly here: OpenHere,
  ) {
    const d = context.deleted && { entry: context.deleted, release: () => undefined as void, wasOpen: true };
    if (d) {
      this.deletions.push(d);
      void hold(undoLock(d.entry.id)).then((lock) => (d.release = lock.release));
    }
  }

  /**
   * Stop for good (the app is destroyed): the deletions this page could undo are let go (nothing
   * here can undo them now: the next opening's purge ends them); the list, put in the page when
   * first shown, goes with the app's part of it.
   */
  stop(): void {
    this.stopped = true;
    for (const d of this.deletions.splice(0)) d.release();
    this.dialog?.element.remove();
  }

  /** The latest deletion this page can undo, for the bar's Undo. */
  get lastDeleted(): ProjectEntry | undefined {
    return this.deletions.at(-1)?.entry;
  }

  /** The list, fetched and put in the page when first shown, with the projects as they are now. */
  async show(): Promise<void> {
    const loaded = await dialogs((text, problem) => this.host.say(text, problem));
    if (!loaded || this.stopped) return;
    if (!this.dialog) {
      this.dialog = new loaded.ProjectsDialog(this.actions());
      document.body.append(this.dialog.element);
    }
    this.dialog.show(await this.view());
  }

  /** What the list's buttons do. */
  private actions(): ProjectsActions {
    return {
      open: (id) => void this.go(pageUrl({ project: id })),
      openSample: (id) => void this.go(pageUrl({ sample: id })),
      create: () => this.create(),
      rename: (id, name) => this.rename(id, name),
      duplicate: (id) => this.duplicate(id),
      remove: (id) => this.remove(id),
      undoRemove: (id) => this.undoRemove(id),
    };
  }

  private async view() {
    const entries = await this.context.shelf.list();
    const current = this.here.owned ? this.here.id : undefined;
    // The open project's own name, which its saved entry may not have caught up with.
    const name = this.host.history.current.name;
    return {
      entries: entries.map((e) => (e.id === current ? { ...e, name } : e)),
      current,
      samples: this.context.samples,
      deleted: this.deletions.map((d) => d.entry),
    };
  }

  private async refresh(said?: string): Promise<void> {
    if (this.dialog?.open) this.dialog.render(await this.view());
    if (said !== undefined) {
      this.dialog?.say(said);
      this.host.say(said);
    }
    this.here.render(this.host.history.current);
  }

  /** Load another page (a project, a sample) once the autosave has written what it has. */
  private async go(url: string): Promise<void> {
    await this.host.autosave?.flushed();
    window.location.assign(url);
  }

  private async create(): Promise<void> {
    const names = new Set((await this.context.shelf.list()).map((e) => e.name));
    let untitled = UNTITLED;
    for (let i = 2; names.has(untitled); i++) untitled = `${UNTITLED} ${i}`;
    const asked = await (await dialogs((text, problem) => this.host.say(text, problem)))?.askNewProject(untitled);
    if (!asked) return;
    try {
      const entry = await this.context.shelf.create(emptyProject(asked.name, asked.map));
      await this.go(pageUrl({ project: entry.id, created: "1" }));
    } catch (e) {
      this.failed(`The new project could not be kept`, e);
    }
  }

  /**
   * A project read from a file opens as a project of its own: a new entry in the list, named as
   * the file names it (or after the file), made distinct from the list's names ("X (2)"); the
   * project open here stays as it is, and the page moves to the new one. `keep` moves the file's
   * embedded images into the new project's storage; `details` (what the file held) and `repairs`
   * (what reading it repaired) are for the next page's note. Resolves with why it could not be kept (nothing changed), else never
   * before the page moves on.
   */
  async openFile(
    read: Project,
    file: string,
    keep: (project: Project, autosave: Autosave) => Promise<Project>,
    details: string,
    repairs = "",
  ): Promise<string | undefined> {
    const here = this.host.history.current.name;
    const taken = (await this.context.shelf.list()).map((e) => e.name);
    // The open project's own name, which its entry may not have caught up with.
    if (this.here.owned) taken.push(here);
    const name = openedName(read.name, file, taken);
    let entry: ProjectEntry;
    try {
      entry = await this.context.shelf.adopt(renameProject(name)(read), keep);
    } catch (e) {
      return e instanceof Error ? e.message : String(e);
    }
    const o = this.context.opening;
    const before = this.here.owned
      ? `"${here}" is as you left it, under Projects`
      : `the sample "${o.kind === "template" ? o.sample.name : here}" stays as shipped`;
    leaveOpenedNote(entry.id, `Opened ${file} (${details}) as a project of its own, "${name}"; ${before}.${repairs}`);
    await this.go(pageUrl({ project: entry.id }));
    return undefined;
  }

  /** Is project `id` open in another page? (This page holds its own project's lock; without Web Locks: no.) */
  private async openElsewhere(id: string): Promise<boolean> {
    const n = (await holders())?.get(openLock(autosaveKey(id))) ?? 0;
    return n > (this.here.owned && id === this.here.id ? 1 : 0);
  }

  private async rename(id: string, name: string): Promise<string | undefined> {
    const why = projectNameProblem(name);
    if (why) return why;
    if (this.here.owned && id === this.here.id) {
      this.here.renameHere(name);
      await this.refresh(`Renamed the project to "${name.trim()}" (Ctrl+Z takes it back).`);
      return undefined;
    }
    if (await this.openElsewhere(id)) return "It is open in another tab: rename it there.";
    try {
      await this.context.shelf.rename(id, name.trim());
    } catch (e) {
      return `It could not be renamed: ${e instanceof Error ? e.message : String(e)}.`;
    }
    await this.refresh(`Renamed it to "${name.trim()}".`);
    return undefined;
  }

  private async duplicate(id: string): Promise<void> {
    if (this.here.owned && id === this.here.id) await this.host.autosave?.flushed();
    const list = await this.context.shelf.list();
    const from = list.find((e) => e.id === id);
    if (!from) return this.refresh("That project is no longer in this browser.");
    const name = copyName(
      this.here.owned && id === this.here.id ? this.host.history.current.name : from.name,
      list.map((e) => e.name),
    );
    try {
      await this.context.shelf.duplicate(id, name);
      await this.refresh(`Duplicated "${from.name}" as "${name}".`);
    } catch (e) {
      this.failed(`"${from.name}" could not be duplicated`, e);
    }
  }

  /** Delete a project: marked, so that Undo (here, until the page is reloaded) brings it back whole. */
  private async remove(id: string): Promise<void> {
    const here = this.here.owned && id === this.here.id;
    if (await this.openElsewhere(id)) {
      await this.refresh("That project is open in another tab: close it there first, then delete it.");
      return;
    }
    if (here) await this.host.autosave?.flushed();
    const lock = await hold(undoLock(id));
    try {
      const entry = await this.context.shelf.remove(id);
      // The project open here is gone: the page moves on (the next page offers the undo).
      if (here) return window.location.assign(pageUrl({ deleted: id }));
      this.deletions.push({ entry, ...lock, wasOpen: false });
      await this.refresh(`Deleted "${entry.name}". Undo brings it back until the page is reloaded.`);
    } catch (e) {
      lock.release();
      this.failed("It could not be deleted", e);
    }
  }

  /** Bring a project deleted here back (the bar's Undo, the list's). */
  async undoRemove(id: string): Promise<void> {
    const i = this.deletions.findIndex((d) => d.entry.id === id);
    const d = this.deletions[i];
    if (!d) return;
    const back = await this.context.shelf.restore(id).catch(() => false);
    this.deletions.splice(i, 1);
    d.release();
    if (!back) return this.refresh(`"${d.entry.name}" is no longer in this browser's storage; it cannot come back.`);
    // The project this page's address came from deleting: open it again.
    if (d.wasOpen) return this.go(pageUrl({ project: id }));
    await this.refresh(`"${d.entry.name}" is back.`);
  }

  private failed(what: string, e: unknown): void {
    const text = `${what}: ${e instanceof Error ? e.message : String(e)}. Nothing changed.`;
    this.dialog?.say(text);
    this.host.say(text, true);
  }
}
