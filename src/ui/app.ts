/** The app: both panes, the tools, the panels and the Data menu around one project, refitted on every change. */
import {
  stripFrameOf,
  History,
  moveControl,
  renameControl,
  renameProblem,
  setEnabled,
  setFlightLine,
  setK,
  setModel,
  OVERTAKEN,
  type Autosave,
  type Command,
  type Frame,
  type Project,
} from "../state";
import { loadProjections, type MapCoord } from "../crs";
import type { Pixel } from "../strip";
import { deleteIds, describeTyped, giveFloe, placeTyped, resetToSample, step, type Editing, type Edits } from "./edits";
import { layOut, openingNote, type Kept } from "./page";
import { ComparisonPanel } from "./panels/comparison-panel";
import { DataMenu } from "./data/data-menu";
import { DiagnosticsPanel } from "./panels/diagnostics-panel";
import { el } from "./dom";
import { needsModels } from "./fit/models-on-demand";
import { FitLoop } from "./fit/fit-loop";
import { lazyPart } from "./lazy";
import { placedOf, type Outcome, type Solution } from "./fit/fitting";
import type { MapLayerName, MapPane } from "./panes/map-pane";
import { fitPanes } from "./panes/framing";
import { MapPaneKeeper } from "./panes/map-pane-keeper";
import { MapSetupPanel } from "./setup/map-setup";
import { mapSetupChanges, needsProjections } from "./setup/map-setup-changes";
import { ImageUi } from "./image/open-image";
import type { Sample } from "./sample";
import { StripSetup } from "./setup/setup-panel";
import { planarUnitName } from "./setup/units";
import { onShortcut } from "./tools/keys";
import { SessionKeeper } from "./session";
import { StripPane } from "./panes/strip-pane";
import { ControlsTable } from "./panels/controls-table";
import { TargetsTable } from "./panels/targets-table";
import { Toolbar } from "./tools/toolbar";
import { TOOLS, type ToolName } from "./tools/tool-list";
import { Tools } from "./tools/tools";
import { PaneInvites } from "./projects/invite";
import { ProjectsUi, type ProjectsContext } from "./projects/projects-ui";
import { TracksUi } from "./tracks/tracks-ui";
import { ProjectTracks } from "./tracks/project-tracks";
import { StripsPanel } from "./strips/strips-panel";
import { StripFits } from "./fit/strip-fits";
import { StripsOnMap } from "./overlay/strips-on-map";

/** A click on the strip within this many screen pixels of a target selects it. */
const PICK_RADIUS_PX = 8;
/**
 * While a control is dragged the targets table (its first 100 rows) is rewritten once in this
 * many drawn frames, about 10 a second: rewritten every frame, its layout and paint cost more than
 * the refit and the panes together (docs/performance.md, "Dragging over images"). The drop draws it in full.
 */
const TARGETS_TABLE_EVERY_DRAG_FRAMES = 6;

/** The help dialog (getting started, the keyboard shortcuts), fetched when first opened. */
const helpDialog = lazyPart("help", () => import("./tools/shortcuts"));

export type { ProjectsContext, Kept };

/** The app on one project: two panes, the tools, the tables, diagnostics, comparison. */
export class App {
  readonly history: History<Project>;
  readonly strip: StripPane;
  /** The map pane and its caption, rebuilt on a new kind of map. */
  private readonly maps: MapPaneKeeper;
  private readonly mapSetup: MapSetupPanel;
  readonly tools: Tools;
  /** The strip and map images: shown, opened, placed. */
  readonly images: ImageUi;
  private readonly toolbar: Toolbar;
  private readonly stripSetup: StripSetup;
  private readonly controlsTable: ControlsTable;
  private readonly targetsTable: TargetsTable;
  private readonly diagnostics = new DiagnosticsPanel();
  private readonly comparison = new ComparisonPanel();
  private readonly status = el("p", { id: "tool-status", "aria-live": "polite" });
  /** The help dialog, made (and put in the page) when it is first opened. */
  private shortcuts: HTMLDialogElement | undefined;
  /** The Data menu (exports, imports) and the autosave notice. */
  private readonly data: DataMenu;
  /** The selected controls and targets, by id. */
  private selected = new Set<string>();
  /** Frames drawn in the current drag (the targets table follows every TARGETS_TABLE_EVERY_DRAG_FRAMES-th). */
  private dragFrames = 0;
  /** The quick fits, the worker's full fits and the live drag, each drawn by draw. */
  private readonly fits = new FitLoop({
    project: () => this.history.current,
    draw: (project, outcome, solution) => this.draw(project, outcome, solution),
    checked: (solution, options) => this.comparison.render(solution, options),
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
  /** What an empty project's panes ask for. */
  private readonly invites: PaneInvites;
  /** The floes' drift: arrows, table, prediction, exports (shown by `tracks.show`, issue 15). */
  readonly tracks: TracksUi;
  /** Every strip's floe sightings, given to `tracks` on each draw. */
  private readonly floes: ProjectTracks;
  /** The strips list: choose, rename, move, delete, add. */
  private readonly strips: StripsPanel;
  /** Every strip's own fit, for the tracks and the strips on the map. */
  readonly stripFits = new StripFits();
  /** The strips other than the current one on the map, each strip's colour and switch. */
  readonly stripsOnMap: StripsOnMap;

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
    this.toolbar = this.newToolbar(fresh);
    this.stripSetup = this.newStripSetup();
    this.controlsTable = this.newControlsTable();
    this.targetsTable = new TargetsTable({
      onSelect: (id, additive) => this.select(id, additive),
      onDescribe: (id, label, time) => describeTyped(this.editing, id, label, time),
      onFloe: (id, floe) => giveFloe(this.editing, id, floe, (pick, on) => this.tracks.predict(pick, on)),
      onDelete: (id) => this.deleteRow(id),
    });
    const stripBox = el("div", {
      class: "unbend-pane",
      id: "strip-pane",
      "aria-label": "strip (image pixels; S along track, t across, positive left of flight)",
    });
    const mapBox = el("div", { class: "unbend-pane", id: "map-pane" }),
      mapCaption = el("figcaption");
    this.mapSetup = new MapSetupPanel(mapSetupChanges(edits, () => this.mapSetup));
    // The project's bar and list.
    this.projects =
      projects &&
      new ProjectsUi(
        { ...edits, history: h, autosave: kept?.autosave, notice: (t) => this.diagnostics.setNotice(t) },
        projects,
      );
    this.toolbar.showReset(
      projects === undefined || (projects.opening.entry.template !== undefined && !projects.noTemplate),
    );
    const panes = el(
      "div",
      { class: "unbend-panes" },
      el("figure", {}, this.stripSetup.caption, stripBox, this.stripSetup.element),
      el("figure", {}, mapCaption, mapBox, this.mapSetup.element),
    );
    const keeper = kept?.autosave.unavailable === undefined ? kept?.autosave : undefined;
    this.tracks = new TracksUi({ ...edits, frame: () => this.floes.frame ?? this.fits.lastGood?.derived.map });
    this.floes = new ProjectTracks(
      this.tracks,
      { say: edits.say, takeBack: (text, instead) => this.takeBack(text, instead) },
      this.stripFits,
    );
    this.strips = new StripsPanel({ ...edits, stripChanged: () => (this.selected = new Set()) });
    this.data = this.newData(edits, keeper);
    this.layOut(root, panes, [stripBox, mapBox], sample.paper);
    this.strip = new StripPane(
      stripBox,
      start,
      () => stripFrameOf(h.current),
      (id, at) => this.drop(id, "strip", at),
      (id, at) => this.fits.drag(id, "strip", at),
      (id, additive) => this.select(id, additive),
    );
    this.maps = this.newMaps(mapBox, mapCaption, start);
    this.tracks.attach(this.mapPane.map, this.strip.map);
    this.images = this.newImages(edits, keeper, stripBox, mapBox);
    this.stripsOnMap = new StripsOnMap(
      {
        project: () => h.current,
        pane: () => this.mapPane,
        dragging: () => this.fits.dragging,
        switched: () => {
          this.fits.redraw();
          this.session?.capture();
        },
      },
      this.stripFits,
      this.images.store,
    );
    this.toolbar.layers.append(this.stripsOnMap.legend.element);
    this.invites = new PaneInvites(stripBox, mapBox);
    // Start fetching and decoding the images now, in the worker, while the first fit runs.
    this.images.sync(start);
    this.tools = this.newTools(edits);
    this.listen();
    this.autosave = kept?.autosave;
    this.session = kept && this.newSession(kept);
    const note = openingNote(this.projects, kept);
    if (note) this.diagnostics.setNotice(note, start);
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
      stripPyramid: () => this.images?.strip.pyramid(),
    });
  }

  /** The map pane's keeper: a pane rebuilt on a new kind of map takes the tools, images, layers and session over. */
  private newMaps(mapBox: HTMLElement, mapCaption: HTMLElement, start: Project): MapPaneKeeper {
    return new MapPaneKeeper(mapBox, mapCaption, start, {
      drop: (id, at) => this.drop(id, "map", at),
      drag: (id, at) => this.fits.drag(id, "map", at),
      select: (id, additive) => this.select(id, additive),
      rebuilt: (pane, project) => {
        this.tools.setMapPane(pane);
        this.images.attachMap(pane.map, project);
        // The new pane draws what the old one did: the layers switched on, the rectified strip as set.
        for (const [name, on] of Object.entries(this.toolbar.layerStates()))
          if (name !== "strip-frame" && name !== "tracks") pane.setLayer(name as MapLayerName, on);
        this.tracks.attach(pane.map);
        pane.setOpacity(this.toolbar.opacityValue());
        pane.setStripImage(this.images.strip.pyramid());
        this.session?.follow(pane.map);
        this.toolChanged(this.tools.tool);
      },
    });
  }

  /** The strip and map images, their bars under the panes, the strip's pyramid drawn rectified on the map. */
  private newImages(edits: Edits, keeper: Autosave | undefined, stripBox: HTMLElement, mapBox: HTMLElement): ImageUi {
    const images = new ImageUi(
      {
        ...edits,
        beforePick: () => this.tools.use("select"),
        keeper,
        dropData: (files) => void files.reduce((done, f) => done.then(() => this.data.dropped(f)), Promise.resolve()),
      },
      this.strip.map,
      this.mapPane.map,
    );
    // The strip decoded (or gone): the rectified strip and the GeoTIFF item follow it, with no fit or edit needed.
    images.strip.onShown = (pyramid) => {
      this.mapPane.setStripImage(pyramid);
      this.data.render(this.history.current);
    };
    this.mapPane.setStripImage(images.strip.pyramid());
    stripBox.after(images.stripBar);
    mapBox.after(images.mapBar);
    return images;
  }

  /** Clicks on the strip, the history's steps and the page's keys. */
  private listen(): void {
    const h = this.history;
    this.strip.map.on("click", (e) => {
      if (this.tools.tool === "select") this.pickTarget(e.latlng);
    });
    this.following.push(h.subscribe(() => this.update()));
    // After the redraw: a step that brought an image puts the view from before it back on undo; any step clears a pane's error.
    this.following.push(
      h.subscribe((p, step) => {
        this.images.clearProblems();
        this.images.moved(p, step);
      }),
    );
    document.addEventListener("keydown", (e) => this.onKey(e), { signal: this.ended.signal });
  }

  /** The tools (select, pair, target, line, measure), drawing after they add a point. */
  private newTools(edits: Edits): Tools {
    return new Tools(
      {
        ...edits,
        solution: () => this.fits.lastGood,
        toolChanged: (tool) => this.toolChanged(tool),
        added: (_kind, id) => {
          this.selected = new Set([id]);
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
        if (name === "strip-frame") this.strip.setFrameShown(on);
        else if (name === "tracks") this.tracks.setShown(on);
        else this.mapPane.setLayer(name, on);
        this.session?.capture();
      },
      onOpacity: (o) => {
        this.mapPane.setOpacity(o);
        this.session?.capture();
      },
      onUndo: () => this.undo(),
      onRedo: () => this.redo(),
      onReset: () => void resetToSample(this.editing, fresh),
      onHelp: () => this.toggleHelp(),
    });
  }

  /** The fields under the strip: mirrored, pixel sizes, k. */
  private newStripSetup(): StripSetup {
    return new StripSetup({
      onMirrored: (on) => this.run(on ? "mirror the film" : "unmirror the film", setFlightLine({ mirrored: on })),
      onPixelSizes: (along, across) =>
        this.run("set the pixel sizes", setFlightLine({ pixelAlong: along, pixelAcross: across })),
      onClearK: () => this.run("let the model estimate k", setK(undefined)),
    });
  }

  /** The controls table: a row's click centres both panes on it; enable and rename in place. */
  private newControlsTable(): ControlsTable {
    return new ControlsTable({
      onSelect: (id, additive) => {
        this.select(id, additive);
        this.strip.controls.centre(id);
        this.mapPane.controls.centre(id);
      },
      onEnable: (id, on) => this.run(`${on ? "enable" : "disable"} ${id}`, setEnabled(id, on)),
      onDelete: (id) => this.deleteRow(id),
      onPosition: (id, strip, map) => placeTyped(this.editing, id, strip, map),
      onRefused: (text) => this.say(text, true),
      onRename: (id, name) => {
        const why = renameProblem(this.history.current, id, name);
        if (why) return why;
        // The selection follows the name first, so the redraw the rename brings shows it selected.
        if (this.selected.delete(id)) this.selected.add(name.trim());
        this.run(`rename ${id} to ${name.trim()}`, renameControl(id, name));
        return undefined;
      },
    });
  }

  /** The page (page.ts), each part where it goes. */
  private layOut(
    root: HTMLElement,
    panes: HTMLElement,
    boxes: [HTMLElement, HTMLElement],
    paper: Sample["paper"],
  ): void {
    layOut(
      root,
      {
        projectsBar: this.projects?.bar.element,
        toolbar: this.toolbar.element,
        dataMenu: this.data.element,
        status: this.status,
        notice: this.data.notice,
        panes,
        boxes: boxes,
        layers: this.toolbar.layers,
        controls: this.controlsTable.element,
        targets: this.targetsTable.element,
        strips: this.strips.element,
        diagnostics: this.diagnostics.element,
        tracks: this.tracks.element,
        comparison: this.comparison.element,
      },
      paper,
      (text, problem) => this.say(text, problem),
      this.ended.signal,
    );
  }

  /** Every change saved (a save that fails is said, with the project file offered), and the session kept. */
  private newSession(kept: Kept): SessionKeeper {
    // Every change saved; a save that fails is said, with the project file offered.
    const autosave = kept.autosave,
      h = this.history;
    autosave.onOutcome = (e) => this.data.saved(e === undefined, e?.message === OVERTAKEN);
    this.following.push(h.subscribe((p) => autosave.saveProject(p)));
    const session = new SessionKeeper(
      {
        strip: this.strip.map,
        map: () => this.mapPane.map,
        project: () => h.current,
        tool: () => this.tools.tool,
        useTool: (t) => this.tools.use(t),
        selected: () => this.selected,
        select: (ids) => {
          this.selected = new Set(ids);
          this.fits.redraw();
        },
        layers: () => this.toolbar.layerStates(),
        setLayer: (name, on) => this.toolbar.setLayer(name, on),
        opacity: () => this.toolbar.opacityValue(),
        setOpacity: (o) => this.toolbar.setOpacity(o),
        hiddenStrips: () => this.stripsOnMap.hiddenStrips(),
        setHiddenStrips: (ids) => this.stripsOnMap.setHidden(ids),
        keepOnContent: () => {
          this.strip.framing.frameIfOff();
          this.mapPane.framing.frameIfOff();
        },
      },
      // A sample as shipped keeps no session until it is the person's.
      (s) => (this.projects ? this.projects.saveSession(s) : autosave.saveSession(s)),
    );
    session.follow(this.strip.map);
    session.follow(this.mapPane.map);
    return session;
  }

  /** The map pane for the current map setup. */
  get mapPane(): MapPane {
    return this.maps.pane;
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
    this.comparison.stop();
    this.images.stop();
    this.data.stop();
    this.projects?.stop();
    this.shortcuts?.close();
    this.stripsOnMap.dispose();
    this.strip.map.remove();
    this.mapPane.map.remove();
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

  /** Undo, saying what was undone. */
  private undo(): void {
    step(this.editing, "undo");
  }

  private redo(): void {
    step(this.editing, "redo");
  }

  private say(text: string, problem = false): void {
    this.status.textContent = text;
    this.status.classList.toggle("unbend-error", problem);
    // Something went right: an error left over a pane goes.
    if (!problem) this.images?.clearProblems();
  }

  /** Put `instead` in place of `text` on the status line if it still says `text` (nothing said since). */
  private takeBack(text: string, instead: string): void {
    if (this.status.textContent !== text) return;
    this.status.textContent = instead;
    this.status.classList.remove("unbend-error");
  }

  private toolChanged(tool: ToolName): void {
    this.images?.cancelPick();
    for (const pane of [this.strip.map.getContainer(), this.mapPane.map.getContainer()]) {
      for (const t of Object.keys(TOOLS)) pane.classList.toggle(`unbend-tool-${t}`, t === tool);
    }
    this.toolbar.render(this.history.current.model, tool, this.history.undoLabel, this.history.redoLabel);
    this.session?.capture();
  }

  private toggleHelp(): void {
    if (this.shortcuts?.open) return this.shortcuts.close();
    void helpDialog((text, problem) => this.say(text, problem)).then((help) => {
      if (!help || this.ended.signal.aborted) return;
      this.shortcuts ??= this.root.appendChild(help.shortcutsDialog());
      if (!this.shortcuts.open) this.shortcuts.showModal();
    });
  }

  private select(id: string, additive: boolean): void {
    if (additive) {
      if (!this.selected.delete(id)) this.selected.add(id);
    } else this.selected = new Set([id]);
    this.fits.redraw();
  }

  /** In select mode a click on the strip selects the nearest target within reach, or clears the selection. */
  private pickTarget(at: L.LatLng): void {
    const best = this.strip.targetNear(at, this.history.current.targets, PICK_RADIUS_PX);
    if (best) this.select(best, false);
    else if (this.selected.size) {
      this.selected = new Set();
      this.fits.redraw();
    }
  }

  private onKey(e: KeyboardEvent): void {
    onShortcut(e, {
      undo: () => this.undo(),
      redo: () => this.redo(),
      help: () => this.toggleHelp(),
      cancel: () => {
        if (this.shortcuts?.open) return false; // the dialog closes itself
        if (this.tracks.cancelPrediction()) return true;
        this.images.cancelPick();
        if (!this.tools.cancel() && this.selected.size) {
          this.selected = new Set();
          this.fits.redraw();
        }
        return true;
      },
      accept: () => this.tools.acceptPrediction() || this.tracks.acceptPrediction(),
      deleteSelection: () => {
        if (!this.selected.size) return false;
        this.delete([...this.selected]);
        return true;
      },
      fit: () => fitPanes([this.strip.framing, this.mapPane.framing]),
      rectified: () => this.toolbar.setLayer("rectified", !this.toolbar.layerStates()["rectified"]),
      tool: (name) => this.tools.use(name),
    });
  }

  /** Delete on a table's row: the selection when the row is in it, else the row's point alone. */
  private deleteRow(id: string): void {
    this.delete(this.selected.has(id) ? [...this.selected] : [id]);
  }

  /** Remove these controls and targets, one undoable step, and say so. */
  private delete(ids: readonly string[]): void {
    deleteIds(this.editing, ids, this.selected);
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
    // However the project became geographic (a file, undo, the console), draw it once proj4 is here.
    if (
      needsProjections(
        project.map,
        (text, problem) => this.say(text, problem),
        () => this.update(),
      )
    )
      return;
    // A model other than the default comes on demand (docs/performance.md, "First load"): draw once it is here.
    if (
      needsModels(
        project,
        (text, problem) => this.say(text, problem),
        () => this.update(),
      )
    )
      return;
    if (this.maps.follow(project)) this.fits.newMap(project.map);
    this.fits.update(project);
  }

  /** Draw a project and its fit (`solution`: the last good one when this fit was refused) everywhere. */
  private draw(project: Project, outcome: Outcome, solution: Solution | undefined): void {
    // A refused fit places nothing: the tables and the map show its points and frames only, and
    // the last good path, marked as such, for reference.
    const current = outcome.ok ? outcome.solution : undefined;
    const reference = outcome.ok ? undefined : solution;
    this.diagnostics.render(outcome, reference);
    this.diagnostics.follow(project);
    this.toolbar.render(project.model, this.tools?.tool ?? "select", this.history.undoLabel, this.history.redoLabel);
    const placed = placedOf(outcome);
    this.stripSetup.render(
      project,
      placed && planarUnitName(project.map, placed.derived.map.kmPerUnit),
      current?.diagnostics.k,
    );
    this.mapSetup.render(project);
    // A drag's frames hold a fit of a project the history has not got yet: the menu follows the drop.
    if (!this.fits.dragging) this.data.render(project);
    this.projects?.render(project);
    this.invites.render(project);
    this.images.sync(project);
    this.strips.render(project);
    this.strip.draw(project, this.selected);
    this.mapPane.dragging = this.fits.dragging;
    this.mapPane.currentLook = this.stripsOnMap.currentLook(project);
    this.mapPane.draw(project, current, this.selected, reference);
    this.controlsTable.render(project, placedOf(outcome), current, this.selected);
    const dragFrame = this.fits.dragging ? this.dragFrames++ : (this.dragFrames = 0);
    if (dragFrame % TARGETS_TABLE_EVERY_DRAG_FRAMES === 0)
      this.targetsTable.render(project, placedOf(outcome), current, this.selected);
    // A drag changes neither the views nor the selection: no session to compare each frame. Nor
    // do the panes' zoom limits and framing follow it (the drop, a command, draws once more).
    if (this.fits.dragging) return;
    void this.floes.draw(project);
    this.stripsOnMap.draw(project);
    this.strip.followContent(project);
    this.mapPane.followContent(project);
    this.session?.capture();
  }
}
