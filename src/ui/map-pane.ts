import L from "leaflet";
import { samplePath } from "../geometry";
import { ControlLayer } from "./control-layer";
import { boxAround, type Box } from "./extent";
import type { Solution } from "./fitting";
import type { Project } from "./project";
import { LABEL_LIMIT } from "./limits";
import { coordinateReadout, fitTo, gridLayer, gridStep, label, ll, simpleMap } from "./pane";
import { PointsLayer } from "./points-layer";

/** The scale bar's distance from the corner, as a fraction of the box height. */
const SCALE_INSET = 0.06;

/** The Leaflet pane that holds the envelope construction, drawn as SVG so it can be inspected. */
export const ENVELOPE_PANE = "unbend-envelope";

const polyline = (xy: Float64Array) => {
  const pts: L.LatLng[] = [];
  for (let i = 0; i + 1 < xy.length; i += 2) pts.push(ll(xy[i]!, xy[i + 1]!));
  return pts;
};

/**
 * The planar map: X east, Y north. Shows a grid with the map's scale in km, the controls
 * (draggable), the fitted flight path (t = 0), the control line, each target's projection and
 * its measured position where known, and on request the envelope-of-circles construction.
 */
export class MapPane {
  readonly map: L.Map;
  readonly controls: ControlLayer;
  private readonly fitted = L.layerGroup();
  /** Each target's projection, with the segment from its beam's foot on the flight path. */
  private readonly projected = new PointsLayer({ color: "#b3261e", radius: 4, segmentColor: "#e8a09a" });
  /** Each target's measured position, joined to its projection (the error). */
  private readonly measured = new PointsLayer({ color: "#57606a", radius: 4, ring: true, segmentColor: "#b3261e" });
  private readonly envelopeLayer = L.layerGroup();
  private readonly envelopeRenderer: L.Renderer;
  readonly box: Box;
  private showEnvelope = false;

  constructor(container: HTMLElement, project: Project, onDrop: (id: string, X: number, Y: number) => void, onDrag?: (id: string, X: number, Y: number) => void) {
    this.map = simpleMap(container);
    coordinateReadout(this.map, "X", "Y");
    this.map.createPane(ENVELOPE_PANE);
    this.envelopeRenderer = L.svg({ pane: ENVELOPE_PANE });
    const measured = project.targets.flatMap((p) => (p.measured ? [[p.measured.X, p.measured.Y] as [number, number]] : []));
    this.box = boxAround([...project.controls.map((c) => [c.X, c.Y] as [number, number]), ...measured]);
    const { x0, x1, y0, y1 } = this.box;
    // A view first: the renderers need one before the first layer.
    fitTo(this.map, x0, x1, y0, y1);
    gridLayer(x0, x1, y0, y1, gridStep(Math.max(x1 - x0, y1 - y0)), "X", "Y").addTo(this.map);
    this.scaleBar(project.kmPerUnit).addTo(this.map);
    this.fitted.addTo(this.map);
    this.measured.addTo(this.map);
    this.projected.addTo(this.map);
    this.controls = new ControlLayer(this.map, "map", onDrop, onDrag);
  }

  /** A 20 km bar in the lower right corner, labelled with the map's scale. */
  private scaleBar(kmPerUnit: number): L.LayerGroup {
    const { x1, y0, y1 } = this.box;
    const km = 20, units = km / kmPerUnit, inset = (y1 - y0) * SCALE_INSET;
    const a = ll(x1 - inset - units, y0 + inset), b = ll(x1 - inset, y0 + inset);
    return L.layerGroup([
      L.polyline([a, b], { color: "#1b1f24", weight: 3, interactive: false }),
      label(a, `${km} km = ${units.toFixed(1)} units`, "unbend-scale-label"),
    ]);
  }

  /** The targets with a measured position, by index, for the targets last seen. */
  private truth: { targets: Project["targets"]; index: number[] } | undefined;

  /** Measured positions as rings, each joined to its projection. */
  private drawMeasured(solution: Solution): void {
    const targets = solution.project.targets;
    if (this.truth?.targets !== targets) this.truth = { targets, index: targets.flatMap((p, i) => (p.measured ? [i] : [])) };
    const withTruth = this.truth.index;
    const at = new Float64Array(2 * withTruth.length), from = new Float64Array(2 * withTruth.length);
    withTruth.forEach((i, j) => {
      at[2 * j] = targets[i]!.measured!.X;
      at[2 * j + 1] = targets[i]!.measured!.Y;
      from[2 * j] = solution.targets[2 * i]!;
      from[2 * j + 1] = solution.targets[2 * i + 1]!;
    });
    this.measured.setData(at, from);
  }

  setEnvelope(on: boolean): void {
    this.showEnvelope = on;
    if (on) this.envelopeLayer.addTo(this.map);
    else this.envelopeLayer.remove();
  }

  /** Draw the controls from the project and everything fitted from the solution (the last good one). */
  draw(project: Project, solution: Solution | undefined): void {
    this.controls.sync(project.controls);
    if (!solution) return;
    this.fitted.clearLayers();
    const { fit, envelope } = solution;
    const enabled = solution.project.controls.filter((c) => c.enabled !== false);
    const tLine = enabled.reduce((s, c) => s + c.t, 0) / Math.max(1, enabled.length);
    const nodes = [...new Set([...enabled.map((c) => c.S), ...fit.range])];
    this.fitted.addLayer(L.polyline(polyline(envelope.path), { color: "#0b6bcb", weight: 2, interactive: false }));
    if (Math.abs(tLine) > 0) {
      this.fitted.addLayer(L.polyline(polyline(samplePath(fit, nodes, tLine)), { color: "#6e7781", weight: 1.5, dashArray: "6 4", interactive: false }));
    }
    this.projected.setData(solution.targets, solution.feet);
    this.drawMeasured(solution);
    const targets = solution.project.targets;
    if (targets.length <= LABEL_LIMIT) {
      targets.forEach((p, i) => this.fitted.addLayer(label(ll(solution.targets[2 * i]!, solution.targets[2 * i + 1]!), p.id, "unbend-target-label")));
    }
    this.envelopeLayer.clearLayers();
    const style = { renderer: this.envelopeRenderer, color: "#8250df", weight: 1.5, fill: false, interactive: false, className: "unbend-envelope" };
    this.envelopeLayer.addLayer(L.polyline(polyline(envelope.path), { ...style, weight: 3, opacity: 0.5 }));
    for (const c of envelope.circles) {
      this.envelopeLayer.addLayer(L.circle(ll(c.X, c.Y), { ...style, radius: c.radius }));
    }
    this.setEnvelope(this.showEnvelope);
  }
}
