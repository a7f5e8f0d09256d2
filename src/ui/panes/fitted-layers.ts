/** The fit's layers on the map pane, drawn for checking: path, control line, projections, true positions, residuals, envelope. */
import L from "leaflet";
import { samplePath } from "../../geometry";
import { circleRing } from "../../crs";
import type { Project } from "../../state";
import type { Box } from "./extent";
import { controlQuality, roundingFloor, type Solution } from "../fit/fitting";
import { LABEL_LIMIT } from "../limits";
import { label } from "./pane";
import { PointsLayer } from "./points-layer";
import { planarUnitName } from "../setup/units";
import { residualDrawing } from "./residual-scale";
import { KeptLayers } from "./kept-layers";
import { SCALE_INSET } from "./map-backdrop";
import type { MapView } from "./map-view";

/** The Leaflet pane that holds the envelope construction, drawn as SVG so it can be inspected. */
export const ENVELOPE_PANE = "unbend-envelope";

/** What can be drawn for checking on the map, each toggled. */
export type MapLayerName = "rectified" | "path" | "envelope" | "normals" | "residuals";

/**
 * Everything a fit places on the map: the fitted flight path and control line, each target's
 * projection with the normal from the path (Fig. 1b), its true position where known, residual
 * vectors at the controls, and on request the envelope-of-circles construction with each circle's
 * tangency error; or, the fit refused, the last good path for reference.
 */
export class FittedLayers {
  private readonly fitted = L.layerGroup();
  /** Each target's projection, with the segment from its beam's foot on the flight path. */
  private readonly projected = new PointsLayer({ color: "#b3261e", radius: 4, segmentColor: "#e8a09a" });
  private readonly projectedBare = new PointsLayer({ color: "#b3261e", radius: 4 });
  /** Each target's true position, joined to its projection (the error). */
  private readonly measured = new PointsLayer({ color: "#57606a", radius: 4, ring: true, segmentColor: "#b3261e" });
  private readonly envelopeLayer = L.layerGroup();
  /** The path and the control line, and the residual vectors with their scale: kept from frame to frame. */
  private readonly lines = new KeptLayers();
  private readonly residuals = new KeptLayers();
  private readonly envelopeRenderer = L.svg({ pane: ENVELOPE_PANE });
  /** The few lines drawn for checking (path, control line, residuals) as SVG, so they can be inspected. */
  private readonly checkRenderer = L.svg();
  /** The targets with a true position, by index, for the targets last seen. */
  private truthIndex: { targets: Project["targets"]; index: number[] } | undefined;

  /** The layers drawn through `view`, as `shown` toggles them, the residuals' scale written in a corner of `box`'s. */
  constructor(
    private readonly view: MapView,
    private readonly shown: Readonly<Record<MapLayerName, boolean>>,
    private readonly box: () => Box,
  ) {}

  /** Put the layers that are always there on the map (the others come and go with their toggles). */
  addTo(map: L.Map): void {
    this.fitted.addTo(map);
    this.lines.group.addTo(map);
    this.measured.addTo(map);
    this.residuals.group.addTo(map);
  }

  /** The fit refused: nothing placed by a fit stays; the last good path, if any, dashed and labelled. */
  drawReference(old: Solution | undefined): void {
    this.fitted.clearLayers();
    this.lines.clear();
    this.residuals.clear();
    this.envelopeLayer.clearLayers();
    this.envelopeLayer.remove();
    this.projected.remove();
    this.projectedBare.addTo(this.view.map).setData(new Float64Array(0));
    this.measured.setData(new Float64Array(0));
    if (!old || !this.shown.path) return;
    this.view.frame = old.derived.map;
    const path = this.view.line(old.envelope.path);
    this.fitted.addLayer(
      L.polyline(path, {
        renderer: this.checkRenderer,
        color: "#6e7781",
        weight: 2,
        dashArray: "2 6",
        interactive: false,
        className: "unbend-path-reference",
      }),
    );
    const end = path[path.length - 1];
    if (end)
      this.fitted.addLayer(
        label(end, `last good fit (${old.project.model}), for reference only`, "unbend-reference-label"),
      );
  }

  /** Everything `solution`, this project's fit, places on the map. */
  drawFitted(solution: Solution): void {
    this.fitted.clearLayers();
    const { fit, envelope, derived } = solution;
    this.view.frame = derived.map;
    const line = (xy: Float64Array) => this.view.line(xy);
    const enabled = derived.controls.filter((c) => c.enabled !== false);
    this.lines.begin();
    if (this.shown.path) {
      const tLine = enabled.reduce((s, c) => s + c.t, 0) / Math.max(1, enabled.length);
      const nodes = [...new Set([...enabled.map((c) => c.S), ...fit.range])];
      this.lines.line("path", line(envelope.path), {
        renderer: this.checkRenderer,
        color: "#0b6bcb",
        weight: 2,
        interactive: false,
        className: "unbend-path",
      });
      if (Math.abs(tLine) > 0) {
        this.lines.line("control line", line(samplePath(fit, nodes, tLine)), {
          renderer: this.checkRenderer,
          color: "#6e7781",
          weight: 1.5,
          dashArray: "6 4",
          interactive: false,
          className: "unbend-control-line",
        });
      }
    }
    this.lines.done();
    const showNormals = this.shown.normals && solution.feet !== undefined;
    if (showNormals) {
      this.projectedBare.remove();
      this.projected.addTo(this.view.map).setData(this.view.paneXY(solution.targets), this.view.paneXY(solution.feet!));
    } else {
      this.projected.remove();
      this.projectedBare.addTo(this.view.map).setData(this.view.paneXY(solution.targets));
    }
    this.drawTruth(solution);
    const targets = solution.project.targets;
    if (targets.length <= LABEL_LIMIT) {
      targets.forEach((p, i) =>
        this.fitted.addLayer(
          label(
            this.view.toLatLng(solution.targets[2 * i]!, solution.targets[2 * i + 1]!),
            p.id,
            "unbend-target-label",
          ),
        ),
      );
    }
    this.drawResiduals(solution);
    this.drawEnvelope(solution, line);
  }

  /** True positions as rings, each joined to its projection. */
  private drawTruth(solution: Solution): void {
    const targets = solution.project.targets;
    if (this.truthIndex?.targets !== targets)
      this.truthIndex = { targets, index: targets.flatMap((p, i) => (p.truth ? [i] : [])) };
    const withTruth = this.truthIndex.index;
    const at = new Float64Array(2 * withTruth.length),
      from = new Float64Array(2 * withTruth.length);
    withTruth.forEach((i, j) => {
      at[2 * j] = solution.truth[2 * i]!;
      at[2 * j + 1] = solution.truth[2 * i + 1]!;
      from[2 * j] = solution.targets[2 * i]!;
      from[2 * j + 1] = solution.targets[2 * i + 1]!;
    });
    this.measured.setData(this.view.paneXY(at), this.view.paneXY(from));
  }

  /** Residual vectors (fitted minus given) at the enabled controls, scaled to be seen, with the scale written. */
  private drawResiduals(solution: Solution): void {
    this.residuals.begin();
    if (this.shown.residuals) this.residualVectors(solution);
    this.residuals.done();
  }

  private residualVectors(solution: Solution): void {
    const quality = controlQuality(solution);
    const enabled = solution.derived.controls.filter((c) => c.enabled !== false);
    const vectors = enabled.map((c) => {
      const q = solution.fit.toMap(c.S, c.t);
      return { c, dx: q.X - c.X, dy: q.Y - c.Y };
    });
    if (!vectors.length || !quality.size) return;
    const largest = Math.max(...vectors.map((v) => Math.hypot(v.dx, v.dy)));
    const map = this.view.map;
    const b = map.getBounds();
    const km = solution.derived.map.kmPerUnit;
    // The view's width in planar units: on a geographic map its ground width over the unit's length.
    const width = this.view.geographic
      ? map.distance(L.latLng(b.getCenter().lat, b.getWest()), L.latLng(b.getCenter().lat, b.getEast())) / (km * 1000)
      : Math.abs(b.getEast() - b.getWest());
    const unit = planarUnitName(solution.project.map, km);
    const { scale, caption } = residualDrawing(largest, roundingFloor(solution), width, unit);
    const style = {
      renderer: this.checkRenderer,
      color: "#cf222e",
      weight: 2,
      interactive: false,
      className: "unbend-residual",
    };
    if (scale !== undefined)
      for (const { c, dx, dy } of vectors)
        this.residuals.line(
          `vector ${c.id}`,
          [this.view.toLatLng(c.X, c.Y), this.view.toLatLng(c.X + dx * scale, c.Y + dy * scale)],
          style,
        );
    // The box is in map coordinates (X, Y or lon, lat): placed with latLngOf; top left, as the km scale bar has the bottom right.
    const box = this.box();
    const corner = this.view.latLngOf([
      box.x0 + (box.x1 - box.x0) * SCALE_INSET,
      box.y1 - (box.y1 - box.y0) * SCALE_INSET,
    ]);
    this.residuals.label("scale", corner, caption, "unbend-scale-label unbend-residual-scale");
  }

  /** The envelope of circles (Fig. 1b): each control's circle of radius k l_i and its tangency error. */
  private drawEnvelope(solution: Solution, line: (xy: Float64Array) => L.LatLng[]): void {
    this.envelopeLayer.clearLayers();
    if (!this.shown.envelope) {
      this.envelopeLayer.remove();
      return;
    }
    const style = {
      renderer: this.envelopeRenderer,
      color: "#8250df",
      weight: 1.5,
      fill: false,
      interactive: false,
      className: "unbend-envelope",
    };
    this.envelopeLayer.addLayer(L.polyline(line(solution.envelope.path), { ...style, weight: 3, opacity: 0.5 }));
    const { map, frame } = this.view;
    for (const c of solution.envelope.circles) {
      // On a geographic map the circle is the planar one, drawn as a lon/lat ring (circleRing says why not L.circle).
      this.envelopeLayer.addLayer(
        this.view.geographic && frame
          ? L.polygon(
              circleRing(frame, c.X, c.Y, c.radius, map.getCenter().lng).map(([lon, lat]) => L.latLng(lat, lon)),
              style,
            )
          : L.circle(this.view.toLatLng(c.X, c.Y), { ...style, radius: c.radius }),
      );
      const text = `${c.id}: ${c.tangencyError >= 0 ? "+" : ""}${Number(c.tangencyError.toPrecision(2))}`;
      this.envelopeLayer.addLayer(label(this.view.toLatLng(c.X + c.radius, c.Y), text, "unbend-tangency-label"));
    }
    this.envelopeLayer.addTo(map);
  }
}
