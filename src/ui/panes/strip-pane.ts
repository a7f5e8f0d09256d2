/** The strip pane: image pixels, the flight line, the S/t grid and the control line. */
import L from "leaflet";
import { stripFrameOf, type ControlPair, type Project } from "../../state";
import type { StripFrame } from "../../strip";
import { stripContent } from "./content";
import { ControlLayer } from "./control-layer";
import { boxAround } from "./extent";
import { Framing, PLANAR_ZOOM_RANGE } from "./framing";
import { PointsLayer } from "./points-layer";
import { LABEL_LIMIT } from "../limits";
import { coordinateReadout, gridLines, gridStep, label, simpleMap, type Readout } from "./pane";

/** A strip pixel [col, row] on the pane: col to the right, row down (lat = -row). */
export const px = (col: number, row: number): L.LatLng => L.latLng(-row, col);
/** The pixel [col, row] under a pane position. */
export const pixelAt = (at: L.LatLng): [number, number] => [at.lng, 0 - at.lat];

/**
 * The strip in image pixels (L.CRS.Simple; col right, row down): the image when there is one,
 * the S/t grid laid by the apparent flight line, the flight line t = 0 and the control line,
 * the controls (draggable) and the targets.
 */
export class StripPane {
  readonly map: L.Map;
  readonly controls: ControlLayer;
  private readonly targets = new PointsLayer({ color: "#b3261e", radius: 4 });
  private readonly labels = L.layerGroup();
  private readonly frameLayer = L.layerGroup();
  /** Layers a tool draws while it works (the flight line being drawn, a pending control). */
  readonly overlay = L.layerGroup();
  /** The position readout (the pointer's, or the keyboard cursor's). */
  readonly readout: Readout;
  /** What the S/t grid was last drawn for. */
  private gridFor:
    | { line: Project["strip"]["line"]; targets: Project["targets"]; n: number; image: Project["strip"]["image"] }
    | undefined;
  /** The targets last drawn: they change only by command, not while a control is dragged. */
  private drawn: { targets: Project["targets"]; line: Project["strip"]["line"] } | undefined;
  /** Zoom limits, fit to view and views checked against the image and the points. */
  readonly framing: Framing;
  /** What the content was last followed for. */
  private contentFor:
    { strip: Project["strip"]; controls: Project["controls"]; targets: Project["targets"] } | undefined;
  /** The flight line and the control line, as SVG so they can be inspected (the grid stays on the canvas). */
  private readonly lineRenderer = L.svg();

  constructor(
    container: HTMLElement,
    project: Project,
    frameNow: () => StripFrame,
    onDrop: (id: string, at: [number, number]) => void,
    onDrag?: (id: string, at: [number, number]) => void,
    onSelect?: (id: string, additive: boolean) => void,
  ) {
    this.map = simpleMap(container);
    this.framing = new Framing(this.map, PLANAR_ZOOM_RANGE, "strip");
    this.followContent(project);
    this.framing.fit();
    this.readout = coordinateReadout(this.map, (at) => {
      const [col, row] = pixelAt(at);
      const [S, t] = frameNow().toST(col, row);
      return `col ${col.toFixed(1)}, row ${row.toFixed(1)}  ·  S ${S.toFixed(3)}, t ${t.toFixed(3)}`;
    });
    this.frameLayer.addTo(this.map);
    this.targets.addTo(this.map);
    this.labels.addTo(this.map);
    this.overlay.addTo(this.map);
    const place = { where: "strip", at: (c: ControlPair) => px(c.strip[0], c.strip[1]) };
    this.controls = new ControlLayer(
      this.map,
      place,
      (id, at) => onDrop(id, pixelAt(at)),
      onDrag ? (id, at) => onDrag(id, pixelAt(at)) : undefined,
      onSelect,
    );
  }

  /** The box (in pane coordinates x = col, y = -row) around the image, or the points when there is none. */
  private pixelBox(project: Project, frame: StripFrame) {
    const img = project.strip.image;
    if (img) return { x0: 0, x1: img.width, y0: -img.height, y1: 0 };
    const pts = [
      ...project.controls.map((c) => c.strip),
      ...project.targets.map((q) => q.strip),
      frame.line.p0,
      frame.line.p1,
    ];
    return boxAround(pts.map(([c, r]) => [c, -r] as [number, number]));
  }

  /** The zoom limits and the framing follow the image, the controls and the targets (not a drag frame: the app skips those). */
  followContent(project: Project): void {
    const f = this.contentFor;
    if (f?.strip === project.strip && f.controls === project.controls && f.targets === project.targets) return;
    this.contentFor = { strip: project.strip, controls: project.controls, targets: project.targets };
    this.framing.follow(stripContent(project));
  }

  /** The S/t grid, the flight line and the control line, for the project's flight line (no fit needed). */
  private drawFrame(project: Project): void {
    const n = project.controls.length;
    if (
      this.gridFor?.line === project.strip.line &&
      this.gridFor.targets === project.targets &&
      this.gridFor.n === n &&
      this.gridFor.image === project.strip.image
    )
      return;
    let frame: StripFrame;
    try {
      frame = stripFrameOf(project);
    } catch {
      return; // a flight line the frame refuses: nothing to lay the grid by
    }
    this.gridFor = { line: project.strip.line, targets: project.targets, n, image: project.strip.image };
    this.frameLayer.clearLayers();
    // The grid covers the image (or the points) in S, t.
    const b = this.pixelBox(project, frame);
    const corners = [
      [b.x0, b.y0],
      [b.x1, b.y0],
      [b.x0, b.y1],
      [b.x1, b.y1],
    ].map(([x, y]) => frame.toST(x!, -y!));
    const S0 = Math.min(...corners.map((c) => c[0])),
      S1 = Math.max(...corners.map((c) => c[0]));
    const t0 = Math.min(...corners.map((c) => c[1])),
      t1 = Math.max(...corners.map((c) => c[1]));
    const step = gridStep(Math.max(S1 - S0, t1 - t0));
    const at = (S: number, t: number) => {
      const [c, r] = frame.toPixel(S, t);
      return px(c, r);
    };
    const style = { color: "#9aa5b1", weight: 0.6, interactive: false } as const;
    const round = (v: number) => String(Number(v.toPrecision(6)));
    for (const S of gridLines(S0, S1, step)) {
      this.frameLayer.addLayer(L.polyline([at(S, t0), at(S, t1)], style));
      this.frameLayer.addLayer(label(at(S, t0), `S ${round(S)}`, "unbend-grid-label unbend-grid-label-x"));
    }
    for (const t of gridLines(t0, t1, step)) {
      this.frameLayer.addLayer(L.polyline([at(S0, t), at(S1, t)], style));
      this.frameLayer.addLayer(label(at(S0, t), `t ${round(t)}`, "unbend-grid-label unbend-grid-label-y"));
    }
    this.frameLayer.addLayer(
      L.polyline([at(S0, 0), at(S1, 0)], {
        renderer: this.lineRenderer,
        color: "#0b6bcb",
        weight: 2,
        interactive: false,
        className: "unbend-flight-line",
      }),
    );
    this.frameLayer.addLayer(label(at(S1, 0), "flight line t = 0 →", "unbend-line-label"));
    const enabled = project.controls.filter((c) => c.enabled !== false);
    const tLine = enabled.reduce((s, c) => s + frame.toST(c.strip[0], c.strip[1])[1], 0) / Math.max(1, enabled.length);
    if (Math.abs(tLine) > 1e-9 * step) {
      this.frameLayer.addLayer(
        L.polyline([at(S0, tLine), at(S1, tLine)], {
          renderer: this.lineRenderer,
          color: "#6e7781",
          weight: 1.5,
          dashArray: "6 4",
          interactive: false,
          className: "unbend-strip-control-line",
        }),
      );
      this.frameLayer.addLayer(label(at(S1, tLine), "control line", "unbend-line-label"));
    }
  }

  /** The target whose marker is nearest a pane position, within `radius` screen pixels; undefined when none is. */
  targetNear(at: L.LatLng, targets: Project["targets"], radius: number): string | undefined {
    const m = this.map,
      p = m.latLngToContainerPoint(at);
    let best: string | undefined,
      bestD = radius;
    for (const q of targets) {
      const s = m.latLngToContainerPoint([-q.strip[1], q.strip[0]]);
      const d = Math.hypot(s.x - p.x, s.y - p.y);
      if (d <= bestD) {
        bestD = d;
        best = q.id;
      }
    }
    return best;
  }

  /** Show or hide the S/t grid, the flight line and the control line. */
  setFrameShown(on: boolean): void {
    if (on) this.frameLayer.addTo(this.map);
    else this.frameLayer.remove();
  }

  /** Draw the project's controls, targets and frame: the strip needs no fit to draw them. */
  draw(project: Project, selected?: ReadonlySet<string>): void {
    this.controls.sync(project.controls, selected);
    this.drawFrame(project);
    if (project.targets === this.drawn?.targets) return;
    this.drawn = { targets: project.targets, line: project.strip.line };
    const xy = new Float64Array(2 * project.targets.length);
    project.targets.forEach((p, i) => {
      xy[2 * i] = p.strip[0];
      xy[2 * i + 1] = -p.strip[1];
    });
    this.targets.setData(xy);
    this.labels.clearLayers();
    if (project.targets.length <= LABEL_LIMIT) {
      for (const p of project.targets)
        this.labels.addLayer(label(px(p.strip[0], p.strip[1]), p.id, "unbend-target-label"));
    }
  }
}
