import { autosaveKey, loadSaved, save } from "./autosave";
import { DiagnosticsPanel } from "./diagnostics-panel";
import { el } from "./dom";
import { solve, type Outcome, type Solution } from "./fitting";
import { History } from "./history";
import { MapPane } from "./map-pane";
import { ComparisonPanel } from "./comparison-panel";
import { paperTables } from "./paper-tables";
import { moveControl, setEnabled, setModel, type Frame, type Project } from "./project";
import type { Sample } from "./sample";
import { StripPane } from "./strip-pane";
import { ControlsTable, TargetsTable } from "./tables";
import { Toolbar } from "./toolbar";

/** Draw timings kept for inspection. */
const DRAW_TIMES_KEPT = 256;

/** The app on one sample: two panes, the toolbar, the tables, diagnostics and the paper's tables. */
export class App {
  readonly history: History<Project>;
  private lastGood: Solution | undefined;
  private readonly strip: StripPane;
  private readonly mapPane: MapPane;
  private readonly toolbar: Toolbar;
  private readonly controlsTable: ControlsTable;
  private readonly targetsTable = new TargetsTable();
  private readonly diagnostics = new DiagnosticsPanel();
  private readonly comparison: ComparisonPanel;
  /** Milliseconds per refit-and-redraw, the latest last, at most DRAW_TIMES_KEPT (for the frame budget). */
  readonly drawTimes: number[] = [];
  /** The latest drag position not yet drawn; drawn once per animation frame. */
  private pendingDrag: { id: string; frame: Frame; x: number; y: number } | undefined;

  /**
   * Opens the sample, or the project autosaved for it in `storage` (a saved project that cannot
   * be used is reported, and the sample opens instead).
   */
  constructor(root: HTMLElement, sample: Sample, model: string, storage?: Storage) {
    const fresh: Project = { model, controls: sample.controls, targets: sample.targets, kmPerUnit: sample.kmPerUnit };
    const key = autosaveKey(sample.name);
    const saved = storage ? loadSaved(storage, key) : undefined;
    this.history = new History<Project>(saved instanceof Error || saved === undefined ? fresh : saved);
    const h = this.history;
    this.toolbar = new Toolbar({
      onModel: (name) => h.run(`model ${name}`, setModel(name)),
      onEnvelope: (on) => this.mapPane.setEnvelope(on),
      onUndo: () => h.undo(),
      onRedo: () => h.redo(),
      onReset: () => h.run("reset to the sample", (p) => (p === fresh ? p : fresh)),
    });
    this.controlsTable = new ControlsTable({
      onSelect: (id) => {
        this.strip.controls.centre(id);
        this.mapPane.controls.centre(id);
      },
      onEnable: (id, on) => h.run(`${on ? "enable" : "disable"} ${id}`, setEnabled(id, on)),
    });
    this.comparison = new ComparisonPanel(sample.kmPerUnit);
    const stripBox = el("div", { class: "unbend-pane", id: "strip-pane", "aria-label": "strip (S along track, t across, positive left of flight)" });
    const mapBox = el("div", { class: "unbend-pane", id: "map-pane", "aria-label": "map (X east, Y north)" });
    root.replaceChildren(
      el("header", {}, el("h1", {}, "unbend"), el("p", {}, `${sample.name}: drag a control on either pane; Ctrl+Z undoes.`), this.toolbar.element),
      el("div", { class: "unbend-panes" },
        el("figure", {}, el("figcaption", {}, "Strip frame: S along track, t across (positive left of flight)"), stripBox),
        el("figure", {}, el("figcaption", {}, "Map: X east, Y north, 1/4 inch units; 20 km = 12.6 units"), mapBox)),
      el("div", { class: "unbend-panels" },
        el("div", {}, this.controlsTable.element, this.targetsTable.element),
        this.diagnostics.element),
      this.comparison.element,
      paperTables(sample),
    );
    this.strip = new StripPane(stripBox, h.current,
      (id, S, t) => this.drop(id, "strip", S, t), (id, S, t) => this.drag(id, "strip", S, t));
    this.mapPane = new MapPane(mapBox, h.current,
      (id, X, Y) => this.drop(id, "map", X, Y), (id, X, Y) => this.drag(id, "map", X, Y));
    h.subscribe(() => this.update());
    if (storage) h.subscribe((p) => save(storage, key, p));
    if (saved instanceof Error) this.diagnostics.setNotice(`The autosaved project could not be used (${saved.message}); opened the sample instead.`);
    else if (saved) this.diagnostics.setNotice("Reopened your autosaved project; Reset to sample puts the sample back.");
    document.addEventListener("keydown", (e) => this.onKey(e));
    this.update();
  }

  private onKey(e: KeyboardEvent): void {
    if (!(e.ctrlKey || e.metaKey) || e.altKey) return;
    const key = e.key.toLowerCase();
    if (key === "z" && !e.shiftKey) this.history.undo();
    else if ((key === "z" && e.shiftKey) || key === "y") this.history.redo();
    else return;
    e.preventDefault();
  }

  /** A drop is a command: it goes on the undo stack, and the fit follows. */
  private drop(id: string, frame: Frame, x: number, y: number): void {
    this.pendingDrag = undefined;
    this.history.run(`move ${id} on the ${frame}`, moveControl(id, frame, x, y));
  }

  /** While dragging, refit and redraw live (at most once a frame) without touching the history. */
  private drag(id: string, frame: Frame, x: number, y: number): void {
    const first = this.pendingDrag === undefined;
    this.pendingDrag = { id, frame, x, y };
    if (!first) return;
    requestAnimationFrame(() => {
      const d = this.pendingDrag;
      if (!d) return; // dropped meanwhile: the command has drawn it
      this.pendingDrag = undefined;
      const started = performance.now();
      const project = moveControl(d.id, d.frame, d.x, d.y)(this.history.current);
      this.show(project, solve(project, true), started);
    });
  }

  /** Refit and redraw; a refused fit shows its message and keeps the last good drawing. */
  private update(): void {
    const project = this.history.current;
    const started = performance.now();
    const outcome = solve(project);
    if (outcome.ok) this.lastGood = outcome.solution;
    this.show(project, outcome, started);
    // Every model refitted, and each again without each control: after an edit, not every frame.
    this.comparison.render(project);
  }

  /** Draw a project with its fit, or with the last good fit when this one was refused. */
  private show(project: Project, outcome: Outcome, started = performance.now()): void {
    this.draw(project, outcome);
    this.drawTimes.push(performance.now() - started);
    if (this.drawTimes.length > DRAW_TIMES_KEPT) this.drawTimes.shift();
  }

  private draw(project: Project, outcome: Outcome): void {
    const solution = outcome.ok ? outcome.solution : this.lastGood;
    this.diagnostics.render(outcome);
    this.toolbar.render(project.model, this.history.undoLabel, this.history.redoLabel);
    this.strip.draw(project, solution);
    this.mapPane.draw(project, solution);
    this.controlsTable.render(project, solution);
    this.targetsTable.render(solution);
  }
}
