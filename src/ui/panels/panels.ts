/**
 * The panels around the panes: the setup under each pane, the controls and targets tables, the
 * strips list, diagnostics and the comparison; made with what their fields and rows do, drawn on each fit.
 */
import { renameControl, renameProblem, setCrab, setEnabled, setFlightLine, setK, type Project } from "../../state";
import { describeTyped, giveFloe, placeTyped, type Editing } from "../edits";
import { placedOf, type Outcome, type Solution } from "../fit/fitting";
import { MapSetupPanel } from "../setup/map-setup";
import { mapSetupChanges } from "../setup/map-setup-changes";
import { StripSetup } from "../setup/setup-panel";
import { planarUnitName } from "../setup/units";
import { StripsPanel } from "../strips/strips-panel";
import type { FloePick, PredictOn } from "../tracks/floe-prediction";
import { ComparisonPanel } from "./comparison-panel";
import { ControlsTable } from "./controls-table";
import { DiagnosticsPanel } from "./diagnostics-panel";
import { TargetsTable } from "./targets-table";

/**
 * While a control is dragged the targets table (its first 100 rows) is rewritten once in this
 * many drawn frames, about 10 a second: rewritten every frame, its layout and paint cost more than
 * the refit and the panes together (docs/performance.md, "Dragging over images"). The drop draws it in full.
 */
const TARGETS_TABLE_EVERY_DRAG_FRAMES = 6;

/** What the panels ask of the app, besides its edits. */
export interface PanelsHost extends Editing {
  /** A row clicked: select its point (`additive`: Shift). */
  select(id: string, additive: boolean): void;
  /** A control's row clicked: both panes centred on it. */
  centre(id: string): void;
  /** Delete on a row (the selection when the row is in it). */
  deleteRow(id: string): void;
  /** A control renamed in its row: the selection follows the name. */
  renamed(from: string, to: string): void;
  /** A floe id given to a target: where that floe should be on the strip of another time. */
  predict(pick: FloePick, on: PredictOn): void;
  /** The current strip changed (point ids repeat across strips: the selection goes). */
  stripChanged(): void;
}

/** The panels, each drawn from the project and its fit. */
export class Panels {
  /** The fields under the strip: mirrored, pixel sizes, k. */
  readonly stripSetup: StripSetup;
  /** The map's setup, under the map pane. */
  readonly mapSetup: MapSetupPanel;
  readonly controlsTable: ControlsTable;
  readonly targetsTable: TargetsTable;
  /** The strips list: choose, rename, move, delete, add. */
  readonly strips: StripsPanel;
  readonly diagnostics = new DiagnosticsPanel();
  readonly comparison = new ComparisonPanel();
  /** Frames drawn in the current drag (the targets table follows every TARGETS_TABLE_EVERY_DRAG_FRAMES-th). */
  private dragFrames = 0;

  constructor(host: PanelsHost) {
    this.stripSetup = new StripSetup({
      onMirrored: (on) => host.run(on ? "mirror the film" : "unmirror the film", setFlightLine({ mirrored: on })),
      onPixelSizes: (along, across) =>
        host.run("set the pixel sizes", setFlightLine({ pixelAlong: along, pixelAcross: across })),
      onClearK: () => host.run("let the model estimate k", setK(undefined)),
      onCrab: (deg) =>
        host.run(deg === undefined ? "let the model estimate the crab" : `give the crab ${deg}°`, setCrab(deg)),
    });
    this.controlsTable = newControlsTable(host);
    this.targetsTable = new TargetsTable({
      onSelect: (id, additive) => host.select(id, additive),
      onDescribe: (id, label, time) => describeTyped(host, id, label, time),
      onFloe: (id, floe) => giveFloe(host, id, floe, (pick, on) => host.predict(pick, on)),
      onDelete: (id) => host.deleteRow(id),
    });
    this.mapSetup = new MapSetupPanel(mapSetupChanges(host, () => this.mapSetup));
    this.strips = new StripsPanel(host);
  }

  /**
   * Draw a project and its fit (`reference`: the last good one when this fit was refused) in
   * every panel. While a control is dragged the targets table follows one frame in
   * TARGETS_TABLE_EVERY_DRAG_FRAMES.
   */
  draw(
    project: Project,
    outcome: Outcome,
    reference: Solution | undefined,
    selected: ReadonlySet<string>,
    dragging: boolean,
  ): void {
    const current = outcome.ok ? outcome.solution : undefined;
    this.diagnostics.render(outcome, reference);
    this.diagnostics.follow(project);
    const placed = placedOf(outcome);
    this.stripSetup.render(
      project,
      placed && planarUnitName(project.map, placed.derived.map.kmPerUnit),
      current?.diagnostics.k,
    );
    this.mapSetup.render(project);
    this.strips.render(project);
    this.controlsTable.render(project, placed, current, selected);
    const dragFrame = dragging ? this.dragFrames++ : (this.dragFrames = 0);
    if (dragFrame % TARGETS_TABLE_EVERY_DRAG_FRAMES === 0) this.targetsTable.render(project, placed, current, selected);
  }
}

/** The controls table: a row's click selects its control and centres both panes on it; enable, place and rename in place. */
function newControlsTable(host: PanelsHost): ControlsTable {
  return new ControlsTable({
    onSelect: (id, additive) => {
      host.select(id, additive);
      host.centre(id);
    },
    onEnable: (id, on) => host.run(`${on ? "enable" : "disable"} ${id}`, setEnabled(id, on)),
    onDelete: (id) => host.deleteRow(id),
    onPosition: (id, strip, map) => placeTyped(host, id, strip, map),
    onRefused: (text) => host.say(text, true),
    onRename: (id, name) => {
      const why = renameProblem(host.project(), id, name);
      if (why) return why;
      // The selection follows the name first, so the redraw the rename brings shows it selected.
      host.renamed(id, name.trim());
      host.run(`rename ${id} to ${name.trim()}`, renameControl(id, name));
      return undefined;
    },
  });
}
