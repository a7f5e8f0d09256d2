/** A person's projects in the page: the bar and the list, a sample made one's own on its first edit, New, and moving between projects. */
import {
  autosaveKey,
  copyName,
  emptyProject,
  isEmptyProject,
  projectNameProblem,
  renameProject,
  type Autosave,
  type Command,
  type History,
  type Project,
  type ProjectEntry,
  type ProjectShelf,
  type Session,
} from "../../state";
import { hold, holders, openLock, undoLock } from "./locks";
import { leaveOpenedNote, openedName, pageUrl, rememberOpened, type Opening, type SampleChoice } from "./opening";
import { ProjectsBar } from "./projects-bar";
import type { ProjectsActions, ProjectsDialog } from "./projects-dialog";
import { lazyPart } from "../lazy";
import type { PassingNote } from "../panels/diagnostics-panel";
import "./projects.css";

/** What the projects ask of the app. */
export interface ProjectsHost {
  readonly history: History<Project>;
  readonly autosave: Autosave | undefined;
  /** Run an edit through the app (undoable, autosaved). */
  run(label: string, command: Command): void;
  say(text: string, problem?: boolean): void;
  /** A lasting line about the project (the diagnostics' notice). */
  notice(text: string): void;
}

/** What the page opened, and the list it opened it from. */
export interface ProjectsContext {
  readonly shelf: ProjectShelf;
  readonly opening: Opening;
  readonly samples: readonly SampleChoice[];
  /** The project the page before this one deleted (the one it had open): its undo is offered here. */
  readonly deleted?: ProjectEntry | undefined;
  /** A project the address named that this browser does not have. */
  readonly missing?: string | undefined;
  /** The sample the project was made from could not be fetched: there is nothing to reset to. */
  readonly noTemplate?: boolean;
  /** What the page before said of the project file it opened as this project (see openFile). */
  readonly opened?: string | undefined;
}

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

/**
 * The projects in the page. A sample opens as a template: nothing is saved until the first edit
 * that changes something, which first makes it the person's own copy (named "<sample> (copy)",
 * listed, autosaved from then on, the address pointing at it), so an edit never writes over a
 * sample. Moving to another project loads the page afresh (after the autosave has written).
 */
export class ProjectsUi {
  readonly bar: ProjectsBar;
  /** The Projects list, made (and put in the page) when it is first shown. */
  private dialog: ProjectsDialog | undefined;
  private forked = false;
  /** What the bar and title show now (see render). */
  private shown = "";
  /** The session while the project is still a template: saved once it is the person's. */
  private pendingSession: Session | undefined;
  /** Deletions this page can undo, the latest last, each with its lock (so other pages' purges spare it). */
  private readonly deletions: { entry: ProjectEntry; release(): void; wasOpen: boolean }[] = [];
  private readonly unsubscribe: () => void;
  /** Set by stop: a list fetched after it is not shown. */
  private stopped = false;

  constructor(
    private readonly host: ProjectsHost,
    private readonly context: ProjectsContext,
  ) {
    this.bar = new ProjectsBar({
      showList: () => void this.showList(),
      rename: (name) => this.renameHere(name),
      saveAsOwn: () => this.saveAsOwn(),
      undoRemove: (id) => void this.undoRemove(id),
    });
    // An edit that came some other way than the app's run (the console): the project is the person's from then on.
    this.unsubscribe = host.history.subscribe((_, step) => {
      if (step && !this.owned) this.makeOwn();
    });
    const d = context.deleted && { entry: context.deleted, release: () => undefined as void, wasOpen: true };
    if (d) {
      this.deletions.push(d);
      void hold(undoLock(d.entry.id)).then((lock) => (d.release = lock.release));
    }
  }

  /**
   * Stop for good (the app is destroyed): the history is no longer followed, and the deletions
   * this page could undo are let go (nothing here can undo them now: the next opening's purge ends them);
   * the list, put in the page when first shown, goes with the app's part of it.
   */
  stop(): void {
    this.stopped = true;
    this.unsubscribe();
    for (const d of this.deletions.splice(0)) d.release();
    this.dialog?.element.remove();
  }

  /** Is the project open here the person's (not a sample as shipped)? */
  get owned(): boolean {
    return this.context.opening.kind === "own" || this.forked;
  }

  /** What the page before said of the project file it opened as this project, if it did. */
  get opened(): string | undefined {
    return this.context.opened;
  }

  /** The project's id (a template's: the id its copy gets). */
  get id(): string {
    return this.context.opening.entry.id;
  }

  /** Before an edit runs: on a sample as shipped, an edit that changes something first makes it the person's copy. */
  beforeEdit(command: Command): void {
    if (this.owned) return;
    const h = this.host.history;
    if (command(h.current) !== h.current) this.makeOwn();
  }

  /** Where the app saves its session: held back while the project is a sample as shipped. */
  saveSession(s: Session): void {
    if (this.owned) this.host.autosave?.saveSession(s);
    else this.pendingSession = s;
  }

  /** What the page says about the project it opened (`saved`: what the autosave had; an Error: unusable). */
  openingNote(saved: Project | Error | undefined): string | PassingNote {
    const { opening: o, missing } = this.context;
    const p = this.host.history.current;
    const gone =
      missing === undefined
        ? ""
        : `There is no project "${missing}" in this browser (deleted, or made in another one). `;
    const fallback = o.entry.template ? "the sample" : "an empty project";
    if (o.kind === "template")
      return `${gone}The sample "${o.sample.name}", as shipped: your first edit makes it a project of your own, "${o.entry.name}" (the sample never changes). Projects starts a new one of your own.`;
    if (saved instanceof Error)
      return `${gone}The autosaved project could not be used (${saved.message}); opened ${fallback} instead, and kept the saved file aside.`;
    if (!saved) return `${gone}"${o.entry.name}" had nothing saved yet: it starts from ${fallback}.`;
    if (this.context.opened !== undefined) return this.context.opened;
    // The new project's advice holds while it is empty: it goes with the strip image, or the first point.
    if (o.created) return (q) => (isEmptyProject(q) ? newProjectNote(q) : undefined);
    return `${gone}Reopened your autosaved project "${p.name}".${o.entry.template ? " Reset to sample puts the sample back." : ""}`;
  }

  /** The bar and the page's title for the project as it is now. */
  render(p: Project): void {
    const o = this.context.opening;
    const from = this.context.samples.find((s) => s.id === o.entry.template)?.name;
    const template = this.owned ? undefined : o.kind === "template" ? o.sample.name : undefined;
    const deleted = this.deletions.at(-1)?.entry;
    // Drawn on every frame of a drag: nothing to do unless what it shows changed.
    const shown = JSON.stringify([p.name, template, from, deleted?.id]);
    if (shown === this.shown) return;
    this.shown = shown;
    this.bar.render({
      name: p.name,
      ...(template ? { template } : {}),
      ...(from && !template ? { from } : {}),
      ...(deleted ? { deleted } : {}),
    });
    document.title = `${p.name}${template ? " (sample)" : ""} · unbend`;
  }

  /** The sample becomes the person's copy: renamed, saved (the history's listener), the address its own. */
  private makeOwn(): void {
    const o = this.context.opening;
    if (this.owned || o.kind !== "template") return;
    this.forked = true;
    const h = this.host.history;
    // Named as a copy from its first state on, so undo never gives back the sample's name; but an
    // edit run past beforeEdit (the console) is a step already, and the copy keeps the sample's name.
    if (!h.canUndo && !h.canRedo) h.rebase(renameProject(o.entry.name)(h.current));
    window.history.replaceState(null, "", pageUrl({ project: o.entry.id }));
    rememberOpened(this.context.shelf.stores.storage, o.entry.id);
    if (this.pendingSession) this.host.autosave?.saveSession(this.pendingSession);
    this.host.notice(
      `This is now your own project, "${h.current.name}", listed under Projects; the sample "${o.sample.name}" stays as shipped.`,
    );
    this.render(h.current);
  }

  private saveAsOwn(): void {
    this.makeOwn();
    this.host.say(`Saved as your own project "${this.host.history.current.name}": rename it in the Project field.`);
  }

  /** Rename the project open here: an undoable edit (on a sample, it makes it one's own first). */
  private renameHere(name: string): string | undefined {
    const why = projectNameProblem(name);
    if (why) return why;
    this.host.run(`rename the project to ${name.trim()}`, renameProject(name));
    return undefined;
  }

  private async showList(): Promise<void> {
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
    const current = this.owned ? this.id : undefined;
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
    this.render(this.host.history.current);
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
    if (this.owned) taken.push(here);
    const name = openedName(read.name, file, taken);
    let entry: ProjectEntry;
    try {
      entry = await this.context.shelf.adopt(renameProject(name)(read), keep);
    } catch (e) {
      return e instanceof Error ? e.message : String(e);
    }
    const o = this.context.opening;
    const before = this.owned
      ? `"${here}" is as you left it, under Projects`
      : `the sample "${o.kind === "template" ? o.sample.name : here}" stays as shipped`;
    leaveOpenedNote(entry.id, `Opened ${file} (${details}) as a project of its own, "${name}"; ${before}.${repairs}`);
    await this.go(pageUrl({ project: entry.id }));
    return undefined;
  }

  /** Is project `id` open in another page? (This page holds its own project's lock; without Web Locks: no.) */
  private async openElsewhere(id: string): Promise<boolean> {
    const n = (await holders())?.get(openLock(autosaveKey(id))) ?? 0;
    return n > (this.owned && id === this.id ? 1 : 0);
  }

  private async rename(id: string, name: string): Promise<string | undefined> {
    const why = projectNameProblem(name);
    if (why) return why;
    if (this.owned && id === this.id) {
      this.renameHere(name);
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
    if (this.owned && id === this.id) await this.host.autosave?.flushed();
    const list = await this.context.shelf.list();
    const from = list.find((e) => e.id === id);
    if (!from) return this.refresh("That project is no longer in this browser.");
    const name = copyName(
      this.owned && id === this.id ? this.host.history.current.name : from.name,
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
    const here = this.owned && id === this.id;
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

  private async undoRemove(id: string): Promise<void> {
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

/** A new project's advice: what it holds, its map, where to start (while it is empty). */
function newProjectNote(p: Project): string {
  const m = p.map;
  const map = m.kind === "planar" ? `a planar map in ${m.units} (${m.kmPerUnit} km per unit)` : "a geographic map";
  return `New project "${p.name}": empty, with ${map}; change the map under it. Open the strip image first.`;
}
