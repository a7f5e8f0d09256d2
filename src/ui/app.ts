/** The app: both panes, the tools, the panels and the Data menu around one project, refitted on every change. */
import {
  History,
  moveControl,
  setModel,
  OVERTAKEN,
  type Autosave,
  type Command,
  type Frame,
  type Project,
} from "../state";
import { loadProjections, type MapCoord } from "../crs";
import type { Pixel } from "../strip";
import { deleteIds, resetToSample, step, type Editing, type Edits } from "./edits";
import { layOut, openingNote, type Kept } from "./page";
import { DataMenu } from "./data/data-menu";
import { StatusLine } from "./status-line";
import { needsModels } from "./fit/models-on-demand";
import { FitLoop } from "./fit/fit-loop";
import type { Outcome, Solution } from "./fit/fitting";
import type { MapPane } from "./panes/map-pane";
import { Panes, paneBoxes, type PaneBoxes } from "./panes/panes";
import type { StripPane } from "./panes/strip-pane";
import type { ImageUi } from "./image/open-image";
import { Panels } from "./panels/panels";
import { needsProjections } from "./setup/map-setup-changes";
import type { Sample } from "./sample";
import { Selection } from "./selection";
import { keyActions } from "./tools/key-actions";
import { onShortcut } from "./tools/keys";
import { keepSession, type SessionKeeper } from "./session";
import { HelpDialog } from "./tools/help-dialog";
import { Toolbar } from "./tools/toolbar";
import { TOOLS, type ToolName } from "./tools/tool-list";
import { Tools } from "./tools/tools";
import { ProjectsUi, type ProjectsContext } from "./projects/projects-ui";
import { TracksUi } from "./tracks/tracks-ui";
import { ProjectTracks } from "./tracks/project-tracks";
import { StripFits } from "./fit/strip-fits";

export type { ProjectsContext, Kept };

/** The app on one project: two panes, the tools, the tables, diagnostics, comparison. */
export class App {
  readonly history: History<Project>;
  /** The strip and map panes, their images, the other strips on the map. */
  private readonly panes: Panes;
  /** The setup under each pane, the tables, the strips list, diagnostics, comparison. */
  private readonly panels: Panels;
  readonly tools: Tools;
  private readonly toolbar: Toolbar;
  // Something went right: an error left over a pane goes.
  private readonly status = new StatusLine(() => this.panes?.images.clearProblems());
  private readonly help: HelpDialog;
  /** The Data menu (exports, imports) and the autosave notice. */
  private readonly data: DataMenu;
  /** The selected controls and targets. */
  private readonly selection = new Selection(() => this.fits.redraw());
  /** The quick fits, the worker's full fits and the live drag, each drawn by draw. */
  private readonly fits = new FitLoop({
    project: () => this.history.current,
    draw: (project, outcome, solution) => this.draw(project, outcome, solution),
    checked: (solution, options) => this.panels.comparison.render(solution, options),
  });
  /** Milliseconds per refit-and-redraw, the latest last (for the frame budget). */
  readonly drawTimes = this.fits.drawTimes;
  /** Aborted by destroy: the page-wide listeners added with its signal go with it. */
  private readonly ended = new AbortController();
  /** What follows the history, unsubscribed by destroy. */
  private readonly following: (() => void)[] = [];
  /** The history, with what most parts read, run and say through (edits.ts). */
  private readonly editing: Editing;

  /** The views, tool, selection and layers, kept by the autosave. */
  private readonly session: SessionKeeper | undefined;
  /** The autosave, when there is one (the browser tests wait on its writes). */
  readonly autosave: Autosave | undefined;
  /** The person's projects (the bar, the list, a sample made one's own on its first edit). */
  readonly projects: ProjectsUi | undefined;
  /** The floes' drift: arrows, table, prediction, exports (shown by `tracks.show`, issue 15). */
  readonly tracks: TracksUi;
  /** Every strip's floe sightings, given to `tracks` on each draw. */
  private readonly floes: ProjectTracks;
  /** Every strip's own fit, for the tracks and the strips on the map. */
  readonly stripFits = new StripFits();

  /**
   * Opens the sample (a sample as shipped, or the project a new or saved project falls back
   * on), or the project autosaved (`kept`: a saved project that cannot be used is reported, and
   * the sample opens instead), with the session it was left in. `projects`: what the page
   * opened from the person's list (without it, the sample alone, as in the unit tests).
   */
  constructor(
    private readonly root: HTMLElement,
    sample: Sample,
    kept?: Kept,
    projects?: ProjectsContext,
  ) {
    const fresh = sample.project;
    const saved = kept?.saved.project;
    this.history = new History<Project>(saved instanceof Error || saved === undefined ? fresh : saved);
    const h = this.history;
    const start = h.current;
    // What most parts read, run and say through.
    const edits: Edits = {
      project: () => h.current,
      run: (label: string, command: Command) => this.run(label, command),
      say: (text: string, problem?: boolean) => this.say(text, problem),
    };
    this.editing = { ...edits, history: h };
    this.help = new HelpDialog(root, edits.say, this.ended.signal);
    this.toolbar = this.newToolbar(fresh);
    this.panels = new Panels({
      ...this.editing,
      select: (id, additive) => this.selection.choose(id, additive),
      centre: (id) => {
        this.strip.controls.centre(id);
        this.mapPane.controls.centre(id);
      },
      deleteRow: (id) => this.delete(this.selection.forRow(id)),
      renamed: (from, to) => this.selection.renamed(from, to),
      predict: (pick, on) => this.tracks.predict(pick, on),
      stripChanged: () => this.selection.set([]),
    });
    const boxes = paneBoxes(this.panels.stripSetup, this.panels.mapSetup.element);
    // The project's bar and list.
    this.projects =
      projects &&
      new ProjectsUi(
        { ...edits, history: h, autosave: kept?.autosave, notice: (t) => this.panels.diagnostics.setNotice(t) },
        projects,
      );
    this.toolbar.showReset(
      projects === undefined || (projects.opening.entry.template !== undefined && !projects.noTemplate),
    );
    const keeper = kept?.autosave.unavailable === undefined ? kept?.autosave : undefined;
    this.tracks = new TracksUi({ ...edits, frame: () => this.floes.frame ?? this.fits.lastGood?.derived.map });
    this.floes = new ProjectTracks(
      this.tracks,
      { say: edits.say, takeBack: (text, instead) => this.status.takeBack(text, instead) },
      this.stripFits,
    );
    this.data = this.newData(edits, keeper);
    this.layOut(root, boxes, sample.paper);
    this.panes = this.newPanes(edits, keeper, boxes, start);
    this.tracks.attach(this.mapPane.map, this.strip.map);
    this.toolbar.layers.append(this.panes.stripsOnMap.legend.element);
    // Start fetching and decoding the images now, in the worker, while the first fit runs.
    this.images.sync(start);
    this.tools = this.newTools(edits);
    this.listen();
    this.autosave = kept?.autosave;
    this.session = kept && this.newSession(kept);
    const note = openingNote(this.projects, kept);
    if (note) this.panels.diagnostics.setNotice(note, start);
    // Fetch proj4 now, so a switch to a geographic map does not wait for it.
    void loadProjections().catch(() => undefined);
    this.toolChanged("select");
    this.say(this.projects?.opened ?? TOOLS.select.hint);
    this.update();
    if (kept?.saved.session && saved && !(saved instanceof Error)) this.session?.restore(kept.saved.session);
  }

  /** The Data menu: a project file opened goes to the projects list (a project of its own) where there is one. */
  private newData(edits: Edits, keeper: Autosave | undefined): DataMenu {
    const projects = this.projects;
    return new DataMenu({
      tracks: this.tracks.exports,
      ...edits,
      solution: () => this.fits.lastGood,
      keeper,
      ...(projects && { openProject: projects.list.openFile.bind(projects.list) }),
      stripPyramid: () => this.panes?.images.strip.pyramid(),
    });
  }

  /** The panes in their boxes: a map pane rebuilt on a new kind of map takes the tools, the tracks and the session over. */
  private newPanes(edits: Edits, keeper: Autosave | undefined, boxes: PaneBoxes, start: Project): Panes {
    return new Panes(boxes, start, this.stripFits, {
      ...edits,
      drop: (id, frame, at) => this.drop(id, frame, at),
      drag: (id, frame, at) => this.fits.drag(id, frame, at),
      select: (id, additive) => this.selection.choose(id, additive),
      layers: () => this.toolbar.layerStates(),
      opacity: () => this.toolbar.opacityValue(),
      rebuilt: (pane) => {
        this.tools.setMapPane(pane);
        this.tracks.attach(pane.map);
        this.session?.follow(pane.map);
        this.toolChanged(this.tools.tool);
      },
      keeper,
      beforePick: () => this.tools.use("select"),
      dropData: (files) => void files.reduce((done, f) => done.then(() => this.data.dropped(f)), Promise.resolve()),
      stripShown: () => this.data.render(this.history.current),
      dragging: () => this.fits.dragging,
      switched: () => {
        this.fits.redraw();
        this.session?.capture();
      },
    });
  }

  /** Clicks on the strip, the history's steps and the page's keys. */
  private listen(): void {
    const h = this.history;
    this.strip.map.on("click", (e) => {
      if (this.tools.tool === "select") this.selection.pickOnStrip(this.strip, e.latlng, h.current.targets);
    });
    this.following.push(h.subscribe(() => this.update()));
    // After the redraw: a step that brought an image puts the view from before it back on undo; any step clears a pane's error.
    this.following.push(
      h.subscribe((p, step) => {
        this.images.clearProblems();
        this.images.moved(p, step);
      }),
    );
    const { help, tracks, panes, tools, selection, toolbar } = this;
    const keys = keyActions({
      help,
      tracks,
      panes,
      tools,
      selection,
      toolbar,
      step: (way) => step(this.editing, way),
      remove: (ids) => this.delete(ids),
    });
    document.addEventListener("keydown", (e) => onShortcut(e, keys), { signal: this.ended.signal });
  }

  /** The tools (select, pair, target, line, measure), drawing after they add a point. */
  private newTools(edits: Edits): Tools {
    return new Tools(
      {
        ...edits,
        solution: () => this.fits.lastGood,
        toolChanged: (tool) => this.toolChanged(tool),
        added: (_kind, id) => {
          this.selection.set([id]);
          this.fits.draw(this.history.current, this.fits.lastOutcome ?? { ok: false, message: "" });
        },
      },
      this.strip,
      this.mapPane,
    );
  }

  /** The toolbar: model, tools, layers, undo and redo, reset, help. */
  private newToolbar(fresh: Project): Toolbar {
    return new Toolbar({
      // Switching the model several times in a row is one step.
      onModel: (name) => this.run(`switch the model to ${name}`, setModel(name), "model"),
      onTool: (tool) => this.tools.use(tool),
      onLayer: (name, on) => {
        if (name === "tracks") this.tracks.setShown(on);
        else this.panes.setLayer(name, on);
        this.session?.capture();
      },
      onOpacity: (o) => {
        this.mapPane.setOpacity(o);
        this.session?.capture();
      },
      onUndo: () => step(this.editing, "undo"),
      onRedo: () => step(this.editing, "redo"),
      onReset: () => void resetToSample(this.editing, fresh),
      onHelp: () => this.help.toggle(),
    });
  }

  /** The page (page.ts), each part where it goes. */
  private layOut(root: HTMLElement, panes: PaneBoxes, paper: Sample["paper"]): void {
    const { projects, toolbar, data, panels, tracks } = this;
    const parts = { projects, toolbar, data, status: this.status.element, panes, panels, tracks };
    layOut(root, parts, paper, (text, problem) => this.say(text, problem), this.ended.signal);
  }

  /** Every change saved (a save that fails is said, with the project file offered), and the session kept. */
  private newSession(kept: Kept): SessionKeeper {
    const autosave = kept.autosave,
      h = this.history;
    autosave.onOutcome = (e) => this.data.saved(e === undefined, e?.message === OVERTAKEN);
    this.following.push(h.subscribe((p) => autosave.saveProject(p)));
    return keepSession(
      {
        project: () => h.current,
        panes: this.panes,
        tools: this.tools,
        toolbar: this.toolbar,
        selection: this.selection,
        redraw: () => this.fits.redraw(),
      },
      // A sample as shipped keeps no session until it is the person's.
      (s) => (this.projects ? this.projects.saveSession(s) : autosave.saveSession(s)),
    );
  }

  /** The strip pane. */
  get strip(): StripPane {
    return this.panes.strip;
  }

  /** The map pane for the current map setup. */
  get mapPane(): MapPane {
    return this.panes.mapPane;
  }

  /** The strip and map images: shown, opened, placed. */
  get images(): ImageUi {
    return this.panes.images;
  }

  /**
   * Stop everything the app started (before another project opens in the same page): its workers
   * (the full fit, the comparison, the image decoder, a GeoTIFF export on its way), its page-wide
   * listeners and observers (keys, file drops on the window, the splitter's), its following of the
   * history; then its panes and its part of the page go. Calling it again does nothing.
   */
  destroy(): void {
    if (this.ended.signal.aborted) return;
    this.ended.abort();
    for (const unsubscribe of this.following.splice(0)) unsubscribe();
    this.fits.stop();
    this.panels.comparison.stop();
    this.data.stop();
    this.projects?.stop();
    this.help.close();
    this.panes.stop();
    this.root.replaceChildren();
  }

  /**
   * Run a command through the history (undoable, autosaved; `merge`: see History.run). On a
   * sample as shipped, a command that changes something first makes it the person's copy.
   */
  run(label: string, command: Command, merge?: string): void {
    this.projects?.beforeEdit(command);
    this.history.run(label, command, merge);
  }

  private say(text: string, problem = false): void {
    this.status.say(text, problem);
  }

  private toolChanged(tool: ToolName): void {
    this.images.cancelPick();
    this.panes.showTool(tool);
    this.toolbar.render(this.history.current.model, tool, this.history.undoLabel, this.history.redoLabel);
    this.session?.capture();
  }

  /** Remove these controls and targets, one undoable step, and say so. */
  private delete(ids: readonly string[]): void {
    deleteIds(this.editing, ids, this.selection.ids);
  }

  /** A drop is a command: it goes on the undo stack, and the fit follows. */
  private drop(id: string, frame: Frame, at: Pixel | MapCoord): void {
    this.fits.drop();
    this.run(`move ${id} on the ${frame}`, moveControl(id, frame, at));
  }

  /** Follow the project's map setup, then refit and redraw (see FitLoop). */
  private update(): void {
    // Destroyed: proj4 arriving late (needsProjections) draws nothing.
    if (this.ended.signal.aborted) return;
    const project = this.history.current;
    const say = (text: string, problem?: boolean) => this.say(text, problem),
      again = () => this.update();
    // However the project became geographic (a file, undo, the console), draw it once proj4 is here;
    // a model other than the default comes on demand (docs/performance.md, "First load"): draw once it is here.
    if (needsProjections(project.map, say, again) || needsModels(project, say, again)) return;
    if (this.panes.follow(project)) this.fits.newMap(project.map);
    this.fits.update(project);
  }

  /** Draw a project and its fit (`solution`: the last good one when this fit was refused) everywhere. */
  private draw(project: Project, outcome: Outcome, solution: Solution | undefined): void {
    // A refused fit places nothing: the tables and the map show its points and frames only, and
    // the last good path, marked as such, for reference.
    const current = outcome.ok ? outcome.solution : undefined;
    const reference = outcome.ok ? undefined : solution;
    const dragging = this.fits.dragging,
      selected = this.selection.ids;
    this.toolbar.render(project.model, this.tools?.tool ?? "select", this.history.undoLabel, this.history.redoLabel);
    // A drag's frames hold a fit of a project the history has not got yet: the menu follows the drop.
    if (!dragging) this.data.render(project);
    this.projects?.render(project);
    this.panes.draw(project, current, reference, selected, dragging);
    this.panels.draw(project, outcome, reference, selected, dragging);
    // A drag changes neither the views nor the selection: no session to compare each frame. Nor
    // do the panes' zoom limits and framing follow it (the drop, a command, draws once more).
    if (dragging) return;
    void this.floes.draw(project);
    this.panes.followContent(project);
    this.session?.capture();
  }
}
