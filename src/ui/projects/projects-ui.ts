/** A person's projects in the page: the bar, the list (projects-list.ts), and a sample made one's own on its first edit. */
import {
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
import { pageUrl, rememberOpened, type Opening, type SampleChoice } from "./opening";
import { ProjectsBar } from "./projects-bar";
import { ProjectsList } from "./projects-list";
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

/**
 * The projects in the page. A sample opens as a template: nothing is saved until the first edit
 * that changes something, which first makes it the person's own copy (named "<sample> (copy)",
 * listed, autosaved from then on, the address pointing at it), so an edit never writes over a
 * sample. Moving to another project loads the page afresh (after the autosave has written).
 */
export class ProjectsUi {
  readonly bar: ProjectsBar;
  /** The Projects list: New, open, rename, duplicate, delete, a project file opened as a project of its own. */
  readonly list: ProjectsList;
  private forked = false;
  /** What the bar and title show now (see render). */
  private shown = "";
  /** The session while the project is still a template: saved once it is the person's. */
  private pendingSession: Session | undefined;
  private readonly unsubscribe: () => void;

  constructor(
    private readonly host: ProjectsHost,
    private readonly context: ProjectsContext,
  ) {
    this.list = new ProjectsList(host, context, this);
    this.bar = new ProjectsBar({
      showList: () => void this.list.show(),
      rename: (name) => this.renameHere(name),
      saveAsOwn: () => this.saveAsOwn(),
      undoRemove: (id) => void this.list.undoRemove(id),
    });
    // An edit that came some other way than the app's run (the console): the project is the person's from then on.
    this.unsubscribe = host.history.subscribe((_, step) => {
      if (step && !this.owned) this.makeOwn();
    });
  }

  /** Stop for good (the app is destroyed): the history is no longer followed, and the list stops (ProjectsList.stop). */
  stop(): void {
    this.unsubscribe();
    this.list.stop();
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
    const deleted = this.list.lastDeleted;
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
  renameHere(name: string): string | undefined {
    const why = projectNameProblem(name);
    if (why) return why;
    this.host.run(`rename the project to ${name.trim()}`, renameProject(name));
    return undefined;
  }
}

/** A new project's advice: what it holds, its map, where to start (while it is empty). */
function newProjectNote(p: Project): string {
  const m = p.map;
  const map = m.kind === "planar" ? `a planar map in ${m.units} (${m.kmPerUnit} km per unit)` : "a geographic map";
  return `New project "${p.name}": empty, with ${map}; change the map under it. Open the strip image first.`;
}
