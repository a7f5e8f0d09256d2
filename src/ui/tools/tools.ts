/** The tools (select, flight line, control pair, target, measure k) and their steps on the panes. */
import L from "leaflet";
import type { MapCoord } from "../../crs";
import { addControl, addTarget, idsOf, nextId, setFlightLine, setK, type Command, type Project } from "../../state";
import type { Pixel } from "../../strip";
import type { Solution } from "../fit/fitting";
import { putView, viewOf, type PaneView } from "../panes/framing";
import { KeyCursor, OTHER_PANE_KEY } from "../panes/key-cursor";
import type { MapPane } from "../panes/map-pane";
import { px, type StripPane } from "../panes/strip-pane";
import { dot } from "./dot";
import { measureK } from "./measure-k";
import { landmarkNote, predictCounterpart } from "./prediction";
import { TOOLS, type ToolName } from "./tool-list";

/** What the tools ask of the app. */
export interface ToolHost {
  project(): Project;
  /** The last good fit, for predictions. */
  solution(): Solution | undefined;
  run(label: string, command: Command): void;
  /** Tell the person what to do next, or what went wrong. */
  say(text: string, problem?: boolean): void;
  /** The tool changed: show it on the buttons and cursors. */
  toolChanged(tool: ToolName): void;
  /** A target was added: select it. */
  added(kind: "control" | "target", id: string): void;
}

/** Was this pane click a keyboard cursor's (Enter or Space)? */
const byKeyboard = (e: L.LeafletMouseEvent) => (e.originalEvent as Event | undefined) instanceof KeyboardEvent;

/**
 * The tool in use and its half-done work (the first point of a flight line, one end of a
 * control pair, a segment being measured). Each finished action is one command.
 */
export class Tools {
  tool: ToolName = "select";
  private stripPoints: Pixel[] = [];
  private mapPoints: MapCoord[] = [];
  /** The view a pane had before it was panned to a prediction: Esc puts it back. */
  private panned: { map: L.Map; view: PaneView } | undefined;
  /** The panes' keyboard cursors (Enter there is a click there). */
  readonly stripCursor: KeyCursor;
  mapCursor!: KeyCursor;

  constructor(
    private readonly host: ToolHost,
    private readonly strip: StripPane,
    private map: MapPane,
  ) {
    strip.map.on("click", (e: L.LeafletMouseEvent) => this.stripClick(e.latlng, byKeyboard(e)));
    this.stripCursor = new KeyCursor(strip.map, "strip", {
      describe: (at) => strip.readout.show(at),
      action: () => this.action("strip"),
      enter: () => this.stripPoints.length === 1 && this.acceptPrediction(),
      say: (text) => host.say(text),
      other: () => this.mapCursor.takeKeyboard(),
    });
    this.setMapPane(map);
  }

  /** Work on a new map pane (rebuilt after a change of map setup); half-done work is dropped. */
  setMapPane(map: MapPane): void {
    this.clear();
    this.map = map;
    map.map.on("click", (e: L.LeafletMouseEvent) => this.mapClick(e.latlng, byKeyboard(e)));
    this.mapCursor?.dispose();
    this.mapCursor = new KeyCursor(map.map, "map", {
      describe: (at) => map.readout.show(at),
      action: () => this.action("map"),
      enter: () => this.mapPoints.length === 1 && this.acceptPrediction(),
      say: (text) => this.host.say(text),
      other: () => this.stripCursor.takeKeyboard(),
    });
  }

  /** What a click on a pane does now, as "Enter ..." goes on ("adds a target"); undefined when nothing. */
  action(on: "strip" | "map"): string | undefined {
    const strip = on === "strip",
      n = (strip ? this.stripPoints : this.mapPoints).length;
    switch (this.tool) {
      case "select":
        return strip ? "selects the target there" : undefined;
      case "line":
        return strip ? (n ? "places the flight line's second point" : "places the flight line's start") : undefined;
      case "pair": {
        // This pane's end placed and the other predicted: Enter accepts the prediction.
        if (n === 1 && this.predicted()) return `puts the ${strip ? "map" : "strip"} end where the fit predicts it`;
        const other = (strip ? this.mapPoints : this.stripPoints).length;
        return `places ${other ? "the control's" : "a new control's"} ${on} end`;
      }
      case "target":
        return strip ? "adds a target" : undefined;
      case "measure": {
        // Both ends on the strip first, then the same two on the map.
        const open = strip ? n < 2 : this.stripPoints.length === 2;
        return open ? "places a segment end" : undefined;
      }
    }
  }

  /** Switch tool; any half-done work is dropped, and that is said before the new tool's hint. */
  use(tool: ToolName): void {
    const dropped = this.halfDone();
    this.clear();
    this.tool = tool;
    this.host.toolChanged(tool);
    this.host.say(dropped ? `${dropped} ${TOOLS[tool].hint}` : TOOLS[tool].hint);
  }

  /** The half-done work, as a sentence saying it was dropped; undefined when there is none. */
  private halfDone(): string | undefined {
    if (!this.stripPoints.length && !this.mapPoints.length) return undefined;
    switch (this.tool) {
      case "pair":
        return "The half-placed control pair was dropped.";
      case "line":
        return "The flight line's start was dropped.";
      case "measure":
        return "The half-measured segment was dropped.";
      default:
        return undefined;
    }
  }

  /** Back to select after finishing, keeping what was said. */
  private back(): void {
    this.clear();
    this.tool = "select";
    this.host.toolChanged("select");
  }

  /** Esc: drop the half-done work, or with none, go back to select. True when something was cancelled. */
  cancel(): boolean {
    if (this.stripPoints.length || this.mapPoints.length) {
      const panned = this.panned;
      this.clear();
      if (panned) putView(panned.map, panned.view);
      this.host.say(`Cancelled. ${TOOLS[this.tool].hint}`);
      return true;
    }
    if (this.tool !== "select") {
      this.use("select");
      return true;
    }
    return false;
  }

  /** Enter: place the pending pair's other end at its predicted position. */
  acceptPrediction(): boolean {
    if (this.tool !== "pair") return false;
    const predicted = this.predicted();
    if (!predicted) return false;
    if (this.stripPoints.length === 1) this.finishPair(this.stripPoints[0]!, predicted as MapCoord);
    else this.finishPair(predicted as Pixel, this.mapPoints[0]!);
    return true;
  }

  private clear(): void {
    this.stripPoints = [];
    this.mapPoints = [];
    this.panned = undefined;
    this.strip.overlay.clearLayers();
    this.map.overlay.clearLayers();
  }

  /** The predicted other end of a half-placed pair (predictCounterpart), from the fit of the project as it is. */
  predicted(): [number, number] | undefined {
    return this.prediction()?.at;
  }

  private prediction() {
    const end =
      this.stripPoints.length === 1
        ? { strip: this.stripPoints[0]! }
        : this.mapPoints.length === 1
          ? { map: this.mapPoints[0]! }
          : undefined;
    return end && predictCounterpart(this.host.solution(), this.host.project(), end, this.strip, this.map);
  }

  private stripClick(at: L.LatLng, keys: boolean): void {
    const p: Pixel = [at.lng, 0 - at.lat];
    if (this.tool === "line") {
      if (this.stripPoints.length === 0) {
        this.stripPoints = [p];
        this.strip.overlay.addLayer(dot(at, "unbend-pending", "flight line start"));
        this.host.say("Now click a point further along the flight line, in the direction of flight.");
        return;
      }
      const p0 = this.stripPoints[0]!;
      if (p0[0] === p[0] && p0[1] === p[1]) {
        this.host.say("The flight line needs two different points: click further along it.", true);
        return;
      }
      this.clear();
      this.host.run("draw the flight line", setFlightLine({ p0, p1: p }));
      this.back();
      this.host.say("Flight line drawn: S runs along it, t across (positive to its left).");
    } else if (this.tool === "pair") {
      if (this.mapPoints.length === 1) {
        this.finishPair(p, this.mapPoints[0]!);
        return;
      }
      this.clear();
      this.stripPoints = [p];
      this.strip.overlay.addLayer(dot(at, "unbend-pending", "new control on the strip"));
      this.showPrediction("map", keys);
    } else if (this.tool === "target") {
      const id = nextId(idsOf(this.host.project()), "T");
      this.host.run(`add target ${id}`, addTarget({ id, strip: p }));
      this.host.added("target", id);
      this.host.say(
        `Added target ${id}; its map position is in the targets table. ${keys ? "Enter" : "Click"} again for another, Esc to stop.`,
      );
    } else if (this.tool === "measure") {
      if (this.stripPoints.length >= 2) return;
      this.stripPoints.push(p);
      this.strip.overlay.addLayer(dot(at, "unbend-pending", "segment end"));
      if (this.stripPoints.length === 2) {
        this.strip.overlay.addLayer(
          L.polyline(
            this.stripPoints.map((q) => px(q[0], q[1])),
            { color: "#0b6bcb", dashArray: "4 3", interactive: false },
          ),
        );
        this.host.say("Now click the same two points, in the same order, on the map.");
      } else this.host.say("Click the other end of the segment on the strip.");
    }
  }

  private mapClick(at: L.LatLng, keys: boolean): void {
    const c = this.map.coordAt(at);
    if (this.tool === "pair") {
      if (this.stripPoints.length === 1) {
        this.finishPair(this.stripPoints[0]!, c);
        return;
      }
      this.clear();
      this.mapPoints = [c];
      this.map.overlay.addLayer(dot(at, "unbend-pending", "new control on the map"));
      this.showPrediction("strip", keys);
    } else if (this.tool === "measure") {
      if (this.stripPoints.length < 2) {
        this.host.say("Measure on the strip first: click both ends of a segment across track.", true);
        return;
      }
      this.mapPoints.push(c);
      this.map.overlay.addLayer(dot(at, "unbend-pending", "segment end"));
      if (this.mapPoints.length === 2) this.finishMeasure();
      else this.host.say("Click the other end on the map.");
    } else if (this.tool === "line" || this.tool === "target") {
      this.host.say(
        this.tool === "line"
          ? "The flight line is drawn on the strip (left pane)."
          : "Targets are added on the strip (left pane).",
        true,
      );
    }
  }

  /** Show the predicted other end of a pair on pane `on` (its keyboard cursor put there), and say what comes next. */
  private showPrediction(on: "map" | "strip", keys: boolean): void {
    const found = this.prediction(),
      q = found?.at;
    // From the keyboard: how to get to the other pane.
    const go = keys ? ` (${OTHER_PANE_KEY.toUpperCase()} takes the keyboard to the ${on})` : "";
    if (!q) {
      this.host.say(`Now click the same point on the ${on}${go}.${found?.why ? ` No prediction: ${found.why}.` : ""}`);
      return;
    }
    const at = on === "map" ? this.map.latLngOf(q as MapCoord) : px(q[0], q[1]);
    (on === "map" ? this.mapCursor : this.stripCursor).moveTo(at);
    const marker = dot(at, "unbend-predicted", "predicted counterpart", "predicted");
    (on === "map" ? this.map.overlay : this.strip.overlay).addLayer(marker);
    const pane = on === "map" ? this.map.map : this.strip.map;
    if (!pane.getBounds().contains(at)) {
      this.panned = { map: pane, view: viewOf(pane) };
      pane.panTo(at, { animate: false });
    }
    if (found?.landmark) return this.host.say(landmarkNote(this.host.project(), found.landmark, go));
    this.host.say(
      keys
        ? `Now the same point on the ${on}${go}: its cursor is on the dashed ring, where the fit predicts it; Enter puts it there.`
        : `Now click the same point on the ${on}: the dashed ring is where the fit predicts it (Enter puts it there).`,
    );
  }

  private finishPair(strip: Pixel, map: MapCoord): void {
    this.clear();
    const id = nextId(idsOf(this.host.project()), "C");
    this.host.run(
      `add control ${id}`,
      addControl({ id, strip: [strip[0], strip[1]], map: [map[0], map[1]], enabled: true }),
    );
    this.host.added("control", id);
    this.host.say(`Added control ${id}. Click the next point on either pane, or Esc to stop.`);
  }

  private finishMeasure(): void {
    const strip = this.stripPoints as [Pixel, Pixel],
      map = this.mapPoints as [MapCoord, MapCoord];
    this.clear();
    const m = measureK(this.host.solution()?.derived, this.host.project().map, strip, map);
    if ("problem" in m) {
      this.host.say(m.problem, true);
      return;
    }
    this.host.run(`measure k = ${m.k.toPrecision(4)}`, setK(m.k));
    this.host.say(m.said, m.skewed);
    this.back();
  }
}
