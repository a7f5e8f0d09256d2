import L from "leaflet";
import { samplePath } from "../geometry";
import type { MapCoord } from "../crs";
import type { ControlPair, Project } from "../state";
import { ControlLayer } from "./control-layer";
import { boxAround, type Box } from "./extent";
import { controlQuality, type Solution } from "./fitting";
import { LABEL_LIMIT } from "./limits";
import { coordinateReadout, fitTo, gridLayer, gridStep, label, ll, simpleMap } from "./pane";
import { PointsLayer } from "./points-layer";

/** The scale bar's distance from the corner, as a fraction of the box height. */
const SCALE_INSET = 0.06;
/** Residual vectors are drawn this fraction of the view's width long for the largest residual (rounded to a nice scale). */
const RESIDUAL_SHARE = 0.08;

/** The map coordinates of an image's four corners placed by a world file (pixel centres at integer + 0.5). */
export function imageCorners(w: readonly number[], width: number, height: number): [number, number][] {
  const [A, D, B, E, C, F] = w as [number, number, number, number, number, number];
  // The world file's C, F are the centre of pixel (0, 0): its corner is half a pixel up-left.
  return [[0, 0], [width, 0], [0, height], [width, height]].map(([col, row]) => {
    const x = col! - 0.5, y = row! - 0.5;
    return [A * x + B * y + C, D * x + E * y + F] as [number, number];
  });
}

/** The Leaflet pane that holds the envelope construction, drawn as SVG so it can be inspected. */
export const ENVELOPE_PANE = "unbend-envelope";

/** What can be drawn for checking on the map, each toggled. */
export type MapLayerName = "path" | "envelope" | "normals" | "residuals";

/**
 * The map: X east, Y north. On a planar map the pane's coordinates are the map's (L.CRS.Simple,
 * x = X, y = Y). Shows a grid with the map's scale in km, the controls (draggable), the fitted
 * flight path and control line, each target's projection with the normal from the path (Fig.
 * 1b), its true position where known, residual vectors at the controls, and on request the
 * envelope-of-circles construction with each circle's tangency error.
 */
export class MapPane {
  readonly map: L.Map;
  readonly controls: ControlLayer;
  private readonly fitted = L.layerGroup();
  /** Each target's projection, with the segment from its beam's foot on the flight path. */
  private readonly projected = new PointsLayer({ color: "#b3261e", radius: 4, segmentColor: "#e8a09a" });
  private readonly projectedBare = new PointsLayer({ color: "#b3261e", radius: 4 });
  /** Each target's true position, joined to its projection (the error). */
  private readonly measured = new PointsLayer({ color: "#57606a", radius: 4, ring: true, segmentColor: "#b3261e" });
  private readonly envelopeLayer = L.layerGroup();
  private readonly residualLayer = L.layerGroup();
  private readonly envelopeRenderer: L.Renderer;
  /** The few lines drawn for checking (path, control line, residuals) as SVG, so they can be inspected. */
  private readonly checkRenderer = L.svg();
  /** Layers a tool draws while it works (a predicted counterpart, a pending control). */
  readonly overlay = L.layerGroup();
  readonly box: Box;
  private readonly shown: Record<MapLayerName, boolean> = { path: true, envelope: false, normals: true, residuals: true };
  private last: Solution | undefined;

  constructor(container: HTMLElement, project: Project,
    onDrop: (id: string, at: MapCoord) => void, onDrag?: (id: string, at: MapCoord) => void,
    onSelect?: (id: string, additive: boolean) => void) {
    this.map = simpleMap(container);
    const units = project.map.kind === "planar" ? project.map.units : "";
    coordinateReadout(this.map, (at) => `X ${at.lng.toFixed(3)}, Y ${at.lat.toFixed(3)}${units ? ` (${units})` : ""}`);
    this.map.createPane(ENVELOPE_PANE);
    this.envelopeRenderer = L.svg({ pane: ENVELOPE_PANE });
    const truth = project.targets.flatMap((p) => (p.truth ? [p.truth] : []));
    const img = project.map.kind === "planar" ? project.map.image : undefined;
    const corners = img ? imageCorners(img.world, img.width, img.height) : [];
    this.box = boxAround([...project.controls.map((c) => c.map), ...truth, ...corners]);
    const { x0, x1, y0, y1 } = this.box;
    // A view first: the renderers need one before the first layer.
    fitTo(this.map, x0, x1, y0, y1);
    gridLayer(x0, x1, y0, y1, gridStep(Math.max(x1 - x0, y1 - y0)), "X", "Y").addTo(this.map);
    if (project.map.kind === "planar") this.scaleBar(project.map.kmPerUnit).addTo(this.map);
    this.fitted.addTo(this.map);
    this.measured.addTo(this.map);
    this.residualLayer.addTo(this.map);
    this.overlay.addTo(this.map);
    const place = { where: "map", at: (c: ControlPair) => this.latLngOf(c.map) };
    this.controls = new ControlLayer(this.map, place, (id, at) => onDrop(id, this.coordAt(at)), onDrag ? (id, at) => onDrag(id, this.coordAt(at)) : undefined, onSelect);
  }

  /** A planar map point as a pane position. */
  toLatLng(X: number, Y: number): L.LatLng {
    return ll(X, Y);
  }

  /** Map coordinates ([X, Y] planar, [lon, lat] geographic) as a pane position. */
  latLngOf(c: MapCoord): L.LatLng {
    return ll(c[0], c[1]);
  }

  /** The map coordinates under a pane position. */
  coordAt(at: L.LatLng): [number, number] {
    return [at.lng, at.lat];
  }

  /** A 20 km bar in the lower right corner, labelled with the map's scale. */
  private scaleBar(kmPerUnit: number): L.LayerGroup {
    const { x1, y0, y1 } = this.box;
    const km = 20, units = km / kmPerUnit, inset = (y1 - y0) * SCALE_INSET;
    const a = ll(x1 - inset - units, y0 + inset), b = ll(x1 - inset, y0 + inset);
    return L.layerGroup([
      L.polyline([a, b], { color: "#1b1f24", weight: 3, interactive: false }),
      label(a, `${km} km = ${Number(units.toPrecision(3))} units`, "unbend-scale-label"),
    ]);
  }

  /** The targets with a true position, by index, for the targets last seen. */
  private truthIndex: { targets: Project["targets"]; index: number[] } | undefined;

  /** True positions as rings, each joined to its projection. */
  private drawTruth(solution: Solution): void {
    const targets = solution.project.targets;
    if (this.truthIndex?.targets !== targets) this.truthIndex = { targets, index: targets.flatMap((p, i) => (p.truth ? [i] : [])) };
    const withTruth = this.truthIndex.index;
    const at = new Float64Array(2 * withTruth.length), from = new Float64Array(2 * withTruth.length);
    withTruth.forEach((i, j) => {
      at[2 * j] = solution.truth[2 * i]!;
      at[2 * j + 1] = solution.truth[2 * i + 1]!;
      from[2 * j] = solution.targets[2 * i]!;
      from[2 * j + 1] = solution.targets[2 * i + 1]!;
    });
    this.measured.setData(at, from);
  }

  /** Show or hide one of the layers drawn for checking. */
  setLayer(name: MapLayerName, on: boolean): void {
    this.shown[name] = on;
    if (this.last) this.drawFitted(this.last);
  }

  isShown(name: MapLayerName): boolean {
    return this.shown[name];
  }

  /** Draw the controls from the project and everything fitted from the solution (the last good one). */
  draw(project: Project, solution: Solution | undefined, selected?: ReadonlySet<string>): void {
    this.controls.sync(project.controls, selected);
    if (!solution) return;
    this.last = solution;
    this.drawFitted(solution);
  }

  private drawFitted(solution: Solution): void {
    this.fitted.clearLayers();
    const { fit, envelope, derived } = solution;
    const line = (xy: Float64Array) => {
      const pts: L.LatLng[] = [];
      for (let i = 0; i + 1 < xy.length; i += 2) pts.push(this.toLatLng(xy[i]!, xy[i + 1]!));
      return pts;
    };
    const enabled = derived.controls.filter((c) => c.enabled !== false);
    if (this.shown.path) {
      const tLine = enabled.reduce((s, c) => s + c.t, 0) / Math.max(1, enabled.length);
      const nodes = [...new Set([...enabled.map((c) => c.S), ...fit.range])];
      this.fitted.addLayer(L.polyline(line(envelope.path), { renderer: this.checkRenderer, color: "#0b6bcb", weight: 2, interactive: false, className: "unbend-path" }));
      if (Math.abs(tLine) > 0) {
        this.fitted.addLayer(L.polyline(line(samplePath(fit, nodes, tLine)), { renderer: this.checkRenderer, color: "#6e7781", weight: 1.5, dashArray: "6 4", interactive: false, className: "unbend-control-line" }));
      }
    }
    const showNormals = this.shown.normals && solution.feet !== undefined;
    if (showNormals) {
      this.projectedBare.remove();
      this.projected.addTo(this.map).setData(solution.targets, solution.feet);
    } else {
      this.projected.remove();
      this.projectedBare.addTo(this.map).setData(solution.targets);
    }
    this.drawTruth(solution);
    const targets = solution.project.targets;
    if (targets.length <= LABEL_LIMIT) {
      targets.forEach((p, i) => this.fitted.addLayer(label(this.toLatLng(solution.targets[2 * i]!, solution.targets[2 * i + 1]!), p.id, "unbend-target-label")));
    }
    this.drawResiduals(solution);
    this.drawEnvelope(solution, line);
  }

  /** Residual vectors (fitted minus given) at the enabled controls, scaled to be seen, with the scale written. */
  private drawResiduals(solution: Solution): void {
    this.residualLayer.clearLayers();
    if (!this.shown.residuals) return;
    const quality = controlQuality(solution);
    const enabled = solution.derived.controls.filter((c) => c.enabled !== false);
    const vectors = enabled.map((c) => {
      const q = solution.fit.toMap(c.S, c.t);
      return { c, dx: q.X - c.X, dy: q.Y - c.Y };
    });
    const largest = Math.max(...vectors.map((v) => Math.hypot(v.dx, v.dy)), 0);
    if (!(largest > 0) || !quality.size) return;
    const b = this.map.getBounds();
    const width = Math.abs(b.getEast() - b.getWest());
    const raw = (RESIDUAL_SHARE * width) / largest;
    const scale = 10 ** Math.floor(Math.log10(raw));
    const style = { renderer: this.checkRenderer, color: "#cf222e", weight: 2, interactive: false, className: "unbend-residual" };
    for (const { c, dx, dy } of vectors) {
      this.residualLayer.addLayer(L.polyline([this.toLatLng(c.X, c.Y), this.toLatLng(c.X + dx * scale, c.Y + dy * scale)], style));
    }
    // Top left: the km scale bar has the bottom right.
    const corner = this.toLatLng(this.box.x0 + (this.box.x1 - this.box.x0) * SCALE_INSET, this.box.y1 - (this.box.y1 - this.box.y0) * SCALE_INSET);
    this.residualLayer.addLayer(label(corner, `residuals drawn ${scale.toLocaleString("en")}× (largest ${Number(largest.toPrecision(2))} units)`, "unbend-scale-label unbend-residual-scale"));
  }

  /** The envelope of circles (Fig. 1b): each control's circle of radius k l_i and its tangency error. */
  private drawEnvelope(solution: Solution, line: (xy: Float64Array) => L.LatLng[]): void {
    this.envelopeLayer.clearLayers();
    if (!this.shown.envelope) {
      this.envelopeLayer.remove();
      return;
    }
    const style = { renderer: this.envelopeRenderer, color: "#8250df", weight: 1.5, fill: false, interactive: false, className: "unbend-envelope" };
    this.envelopeLayer.addLayer(L.polyline(line(solution.envelope.path), { ...style, weight: 3, opacity: 0.5 }));
    for (const c of solution.envelope.circles) {
      this.envelopeLayer.addLayer(L.circle(this.toLatLng(c.X, c.Y), { ...style, radius: c.radius }));
      const text = `${c.id}: ${c.tangencyError >= 0 ? "+" : ""}${Number(c.tangencyError.toPrecision(2))}`;
      this.envelopeLayer.addLayer(label(this.toLatLng(c.X + c.radius, c.Y), text, "unbend-tangency-label"));
    }
    this.envelopeLayer.addTo(this.map);
  }
}
