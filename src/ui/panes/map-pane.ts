/** The map pane: the map's frame, its image or tiles, and the fit's layers drawn for checking. */
import L from "leaflet";
import { samplePath, sig } from "../../geometry";
import { circleRing, lonLatInto, wrapNear, type MapCoord, type MapFrame } from "../../crs";
import type { ControlPair, Project } from "../../state";
import { insecureTileProblem } from "../../io";
import { ControlLayer } from "./control-layer";
import { el } from "../dom";
import { mapContent } from "./content";
import type { Box } from "./extent";
import { controlQuality, type Solution } from "../fit/fitting";
import { Framing, PLANAR_ZOOM_RANGE } from "./framing";
import { GEO_ZOOM_RANGE, GeoBackdrop, geoMap, metresPerPixel, type TileReport } from "./geo-view";
import { LABEL_LIMIT } from "../limits";
import { coordinateReadout, gridLayer, gridStep, label, ll, simpleMap, type Readout } from "./pane";
import { PointsLayer } from "./points-layer";
import { declutter } from "./declutter";
import { planarUnitName, withUnit } from "../setup/units";
import type { Pyramid } from "../image/messages";
import { footprint, type Outlined } from "../overlay/footprint";
import { Footprints } from "../overlay/footprints";
import { RectifiedLayer, type RectifiedInput } from "../overlay/rectified-layer";
import { STRIP_PALETTE } from "../overlay/strip-colours";
import { stripOutlined, type PaneWorld } from "../overlay/strip-input";
import { KeptLayers } from "./kept-layers";

/** The scale bar's distance from the corner, as a fraction of the box height. */
const SCALE_INSET = 0.06;
/** Points drawn on a geographic map may be this share of a screen pixel off their exact lon/lat (see lonLatInto). */
const DRAW_TOLERANCE_PX = 0.25;
/** Residual vectors are drawn this fraction of the view's width long for the largest residual (rounded to a nice scale). */
const RESIDUAL_SHARE = 0.08;

/** The current strip's footprint before the app gives it a colour (the palette's first). */
const CURRENT_COLOUR = STRIP_PALETTE[0]!;

/** The Leaflet pane of the grid: over the tiles and the map image, under everything fitted. */
const BACKDROP_PANE = "unbend-backdrop";

/** The Leaflet pane of the rectified strip: over the tiles and the map image, under the grid and everything fitted. */
const RECTIFIED_PANE = "unbend-rectified";
/** The other strips rectified: under the current one's. */
const OTHERS_PANE = "unbend-rectified-others";
/** Every strip's footprint: over the rectified strips and the grid, under everything fitted. */
const FOOTPRINTS_PANE = "unbend-footprints";

/** The Leaflet pane that holds the envelope construction, drawn as SVG so it can be inspected. */
export const ENVELOPE_PANE = "unbend-envelope";

/** What can be drawn for checking on the map, each toggled. */
export type MapLayerName = "rectified" | "path" | "envelope" | "normals" | "residuals";

/** A strip drawn on the map: what its outlines take, with its image's pyramid when it has one decoded. */
export type StripOutlined = Outlined & { readonly pyramid?: Pyramid };

/** A strip other than the current one, as the map draws it: its id, colour, and outlines' input. */
export interface OtherStrip {
  readonly id: string;
  readonly colour: string;
  readonly outlined: StripOutlined;
}

/** How the current strip is drawn: its id, its colour, and whether it is shown (the strips' switches). */
export interface CurrentLook {
  readonly id: string;
  readonly colour: string;
  readonly shown: boolean;
  /** The project has other strips: a strip without an image is outlined too, to tell where it lies among them. */
  readonly several: boolean;
}

const hasImage = (o: StripOutlined): o is RectifiedInput => o.pyramid !== undefined;

/**
 * The map: X east, Y north. On a planar map the pane's coordinates are the map's (L.CRS.Simple,
 * x = X, y = Y). On a geographic map the pane is lon/lat (web Mercator, with tiles or a raster)
 * and everything fitted is drawn through the map frame's fromPlanar. Shows a grid with the map's scale in km, the controls (draggable), the fitted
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
  /** The path and the control line, and the residual vectors with their scale: kept from frame to frame. */
  private readonly lines = new KeptLayers();
  private readonly residuals = new KeptLayers();
  private readonly envelopeRenderer: L.Renderer;
  /** The few lines drawn for checking (path, control line, residuals) as SVG, so they can be inspected. */
  private readonly checkRenderer = L.svg();
  /** Layers a tool draws while it works (a predicted counterpart, a pending control). */
  readonly overlay = L.layerGroup();
  /** The position readout (the pointer's, or the keyboard cursor's). */
  readonly readout: Readout;
  /** The content's extent (controls, true positions, the map image), which the grid covers. */
  box: Box;
  /** What the grid, the scale bar and the tiles are drawn in: redrawn when the map setup changes. */
  private readonly backdrop = L.layerGroup();
  private tileNotice: L.Control | undefined;
  /** Zoom limits, fit to view and views checked against the map image, the raster and the points. */
  readonly framing: Framing;
  /** What the content was last followed for. */
  private contentFor: { map: Project["map"]; controls: Project["controls"]; targets: Project["targets"] } | undefined;
  /** A planar map's unit name, for the coordinate readout. */
  private units = "";
  private readonly shown: Record<MapLayerName, boolean> = {
    rectified: true,
    path: true,
    envelope: false,
    normals: true,
    residuals: true,
  };
  /** What was drawn last: this project's fit, or (the fit refused) the last good one, for reference. */
  private last: { readonly solution: Solution; readonly reference: boolean } | undefined;
  /** A geographic map (lon/lat, EPSG:3857) rather than a planar one (L.CRS.Simple). */
  readonly geographic: boolean;
  /** The frame the fitted layers were last drawn in (planar X, Y -> map coordinates). */
  private frame: MapFrame | undefined;
  /** A drag's frames are drawn (the rectified strip roughly; the drop draws it exact). */
  dragging = false;
  /** The strip drawn through the current fit, and the strip's image (its pyramid) once it is there. */
  readonly rectified = new RectifiedLayer(RECTIFIED_PANE);
  private stripImage: Pyramid | undefined;
  /** The other strips rectified, each through its own fit (set by the app, not in a drag's frames). */
  readonly others = new RectifiedLayer(OTHERS_PANE, { legend: false, className: "unbend-rectified-others" });
  /** Every strip's footprint: the current one's follows each fit, the others' are set with them. */
  readonly footprints: Footprints;
  private otherStrips: readonly OtherStrip[] = [];
  /** The current strip's colour and switch (set by the app before each draw). */
  currentLook: CurrentLook | undefined;

  constructor(
    container: HTMLElement,
    project: Project,
    onDrop: (id: string, at: MapCoord) => void,
    onDrag?: (id: string, at: MapCoord) => void,
    onSelect?: (id: string, additive: boolean) => void,
  ) {
    this.geographic = project.map.kind === "geographic";
    this.map = this.geographic ? geoMap(container) : simpleMap(container);
    // A planar map's labels are kept apart by simpleMap; a geographic one's graticule labels here.
    if (this.geographic) declutter(this.map);
    this.readout = coordinateReadout(this.map, (at) =>
      this.geographic
        ? this.geoReadout(at)
        : `X ${at.lng.toFixed(3)}, Y ${at.lat.toFixed(3)}${this.units ? ` (${this.units})` : ""}`,
    );
    this.map.createPane(ENVELOPE_PANE);
    // The grid under everything drawn for checking, however late it is redrawn.
    this.map.createPane(BACKDROP_PANE).style.zIndex = "350";
    this.map.createPane(RECTIFIED_PANE).style.zIndex = "340";
    this.map.getPane(RECTIFIED_PANE)!.style.pointerEvents = "none";
    this.map.createPane(OTHERS_PANE).style.zIndex = "339";
    this.map.getPane(OTHERS_PANE)!.style.pointerEvents = "none";
    this.map.createPane(FOOTPRINTS_PANE).style.zIndex = "355";
    this.map.getPane(FOOTPRINTS_PANE)!.style.pointerEvents = "none";
    this.footprints = new Footprints(this.map, FOOTPRINTS_PANE);
    this.envelopeRenderer = L.svg({ pane: ENVELOPE_PANE });
    this.box = mapContent(project).box;
    this.framing = new Framing(this.map, this.geographic ? GEO_ZOOM_RANGE : PLANAR_ZOOM_RANGE, "map");
    // A view first: the renderers need one before the first layer.
    this.followContent(project);
    this.framing.fit();
    this.backdrop.addTo(this.map);
    this.setBackdrop(project);
    // Drawing tolerances follow the zoom: redraw at the new scale.
    if (this.geographic) this.map.on("zoomend", () => this.redrawFitted());
    this.others.addTo(this.map);
    this.rectified.addTo(this.map);
    this.fitted.addTo(this.map);
    this.lines.group.addTo(this.map);
    this.measured.addTo(this.map);
    this.residuals.group.addTo(this.map);
    this.overlay.addTo(this.map);
    const place = { where: "map", at: (c: ControlPair) => this.latLngOf(c.map) };
    this.controls = new ControlLayer(
      this.map,
      place,
      (id, at) => onDrop(id, this.coordAt(at)),
      onDrag ? (id, at) => onDrag(id, this.coordAt(at)) : undefined,
      onSelect,
    );
  }

  /**
   * Follow a new map setup of the same kind in place (the view stays): the grid over the content,
   * the scale bar, the tiles and their attribution, the readout's unit. A new kind needs a new
   * pane (Leaflet cannot change a map's CRS).
   */
  setBackdrop(project: Project): void {
    this.backdrop.clearLayers();
    this.tileNotice?.remove();
    this.tileNotice = undefined;
    this.box = mapContent(project).box;
    const { x0, x1, y0, y1 } = this.box,
      step = gridStep(Math.max(x1 - x0, y1 - y0));
    if (project.map.kind === "planar") {
      this.units = project.map.units;
      this.backdrop.addLayer(gridLayer(x0, x1, y0, y1, step, "X", "Y", BACKDROP_PANE));
      this.backdrop.addLayer(this.scaleBar(project.map.kmPerUnit));
      return;
    }
    const graticule = () => gridLayer(x0, x1, y0, y1, step, "lon", "lat", BACKDROP_PANE);
    let standIn: L.LayerGroup | undefined;
    const geo = new GeoBackdrop(this.backdrop, this.tilesShown(project.map), (report) => {
      // Tiles that fail leave the pane blank but for the scale: say so, and a graticule stands in.
      if (!standIn && report.loaded === 0) this.backdrop.addLayer((standIn = graticule()));
      this.sayTiles(report, standIn !== undefined);
    });
    // No tiles and no raster: a lon/lat graticule, so the pane is not blank.
    if (geo.empty) this.backdrop.addLayer(graticule());
  }

  /** The notice on the map that tiles failed: how many of how many, from where. Text through textContent. */
  private sayTiles(report: TileReport, graticule: boolean): void {
    const text =
      `${report.failed} of ${report.failed + report.loaded} map tiles from ${report.hosts.join(", ")} did not load: ` +
      `offline, or the server refused them.${graticule ? " A lon/lat grid stands in." : ""}`;
    if (!this.tileNotice) {
      // Not a live region: the count changes with every tile (the status line is the page's one).
      const notice = el("p", { class: "unbend-tile-notice" });
      const control = (this.tileNotice = new L.Control({ position: "topright" }));
      control.onAdd = () => notice;
      control.addTo(this.map);
    }
    this.tileNotice.getContainer()!.textContent = text;
  }

  /**
   * The geographic setup as drawn: tiles the page's CSP would block (http:// from another
   * computer, from a project file) are left out, and a notice on the map says why.
   */
  private tilesShown(
    setup: Extract<Project["map"], { kind: "geographic" }>,
  ): Extract<Project["map"], { kind: "geographic" }> {
    const why = insecureTileProblem(setup.tiles.url);
    if (!why) return setup;
    const notice = el("p", { class: "unbend-tile-notice" }, `No tiles: ${why}. Change the tile URL below the map.`);
    const control = (this.tileNotice = new L.Control({ position: "topright" }));
    control.onAdd = () => notice;
    control.addTo(this.map);
    return { ...setup, tiles: { url: "", attribution: "" } };
  }

  /** A planar map point as a pane position (through the map frame on a geographic map). */
  toLatLng(X: number, Y: number): L.LatLng {
    if (!this.geographic || !this.frame) return ll(X, Y);
    const [lon, lat] = this.frame.fromPlanar(X, Y);
    return L.latLng(lat, wrapNear(lon, this.map.getCenter().lng));
  }

  /** Interleaved planar X, Y as interleaved pane (lng, lat) positions, for the points layers. */
  private paneXY(xy: Float64Array): Float64Array {
    if (!this.geographic || !this.frame) return xy;
    const tolerance = DRAW_TOLERANCE_PX * metresPerPixel(this.map);
    return lonLatInto(this.frame, xy, new Float64Array(xy.length), this.map.getCenter().lng, tolerance);
  }

  /** The pointer in lon/lat, and in the projected frame once one is drawn. */
  private geoReadout(at: L.LatLng): string {
    const w = at.wrap();
    const text = `lon ${w.lng.toFixed(5)}, lat ${w.lat.toFixed(5)}`;
    if (!this.frame) return text;
    const [X, Y] = this.frame.toPlanar([w.lng, w.lat]);
    return Number.isFinite(X) && Number.isFinite(Y) ? `${text}  ·  X ${X.toFixed(0)}, Y ${Y.toFixed(0)}` : text;
  }

  /** Map coordinates ([X, Y] planar, [lon, lat] geographic) as a pane position. */
  latLngOf(c: MapCoord): L.LatLng {
    return ll(c[0], c[1]);
  }

  /** The map coordinates under a pane position (lon wrapped to [-180, 180] on a geographic map). */
  coordAt(at: L.LatLng): [number, number] {
    if (!this.geographic) return [at.lng, at.lat];
    const w = at.wrap();
    return [w.lng, w.lat];
  }

  /** A 20 km bar in the lower right corner, labelled with the map's scale. */
  private scaleBar(kmPerUnit: number): L.LayerGroup {
    const { x1, y0, y1 } = this.box;
    const km = 20,
      units = km / kmPerUnit,
      inset = (y1 - y0) * SCALE_INSET;
    const a = ll(x1 - inset - units, y0 + inset),
      b = ll(x1 - inset, y0 + inset);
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
    this.measured.setData(this.paneXY(at), this.paneXY(from));
  }

  /** The zoom limits and the framing follow the map image or raster, the controls and the true positions (not a drag frame: the app skips those). */
  followContent(project: Project): void {
    const f = this.contentFor;
    if (f?.map === project.map && f.controls === project.controls && f.targets === project.targets) return;
    this.contentFor = { map: project.map, controls: project.controls, targets: project.targets };
    this.framing.follow(mapContent(project));
  }

  /** Show or hide one of the layers drawn for checking. */
  setLayer(name: MapLayerName, on: boolean): void {
    this.shown[name] = on;
    this.redrawFitted();
    if (name === "rectified") this.drawOthers();
  }

  /** The other strips to draw (each in its colour, the first under the later ones, all under the current one). */
  setOthers(strips: readonly OtherStrip[]): void {
    const was = this.otherStrips;
    const same = (a: OtherStrip, b: OtherStrip | undefined) =>
      a.id === b?.id && a.colour === b.colour && a.outlined === b.outlined;
    if (strips.length === was.length && strips.every((s, i) => same(s, was[i]))) return;
    this.otherStrips = strips;
    this.drawOthers();
  }

  private drawOthers(): void {
    const strips = this.shown.rectified ? this.otherStrips : [];
    this.others.setAll(strips.map((s) => s.outlined).filter(hasImage));
    this.footprints.setOthers(strips.map((s) => ({ id: s.id, colour: s.colour, outline: footprint(s.outlined) })));
  }

  /** Every rectified strip's opacity, 0 to 1 (the slider's). */
  setOpacity(opacity: number): void {
    this.rectified.setOpacity(opacity);
    this.others.setOpacity(opacity);
  }

  /** The pane's world, for the strips' mappings: planar, or web Mercator with longitudes near the view's. */
  paneWorld(): PaneWorld {
    return { geographic: this.geographic, lonRef: this.map.getCenter().lng };
  }

  private redrawFitted(): void {
    if (this.last?.reference) this.drawReference(this.last.solution);
    else if (this.last) this.drawFitted(this.last.solution);
  }

  /** The strip's image, to draw rectified (undefined: none, or not decoded yet). */
  setStripImage(pyramid: Pyramid | undefined): void {
    if (pyramid === this.stripImage) return;
    this.stripImage = pyramid;
    this.redrawFitted();
  }

  /**
   * The current strip through this fit (strip pixels -> S, t -> planar X, Y -> the pane's world
   * pixels at zoom 0), with its image when it is decoded; undefined when it is not drawn.
   */
  private currentOutlined(solution: Solution): StripOutlined | undefined {
    const look = this.currentLook;
    if (!this.shown.rectified || look?.shown === false || (!this.stripImage && !look?.several)) return undefined;
    const { fit, derived } = solution;
    return stripOutlined(
      { fit, strip: derived.strip, map: derived.map, controls: derived.controls, targetT: derived.targetT },
      this.paneWorld(),
      this.stripImage,
    );
  }

  /** The current strip's rectified image and footprint (none: undefined). */
  private drawCurrent(outlined: StripOutlined | undefined): void {
    this.rectified.set(outlined && hasImage(outlined) ? outlined : undefined, this.dragging);
    const look = this.currentLook;
    this.footprints.setCurrent(
      outlined && { id: look?.id ?? "", colour: look?.colour ?? CURRENT_COLOUR, outline: footprint(outlined) },
    );
  }

  isShown(name: MapLayerName): boolean {
    return this.shown[name];
  }

  /**
   * Draw the controls from the project and everything fitted from `solution`, this project's fit.
   * Without one (the fit refused) nothing fitted is drawn: no target, residual or circle, only
   * `reference`'s path (the last good fit), marked as such.
   */
  draw(project: Project, solution: Solution | undefined, selected?: ReadonlySet<string>, reference?: Solution): void {
    this.controls.sync(project.controls, selected);
    // A fit for another map setup (before a switch of kind) is not drawn here.
    const here = (s: Solution | undefined) => (s?.project.map === project.map ? s : undefined);
    const current = here(solution),
      old = current ? undefined : here(reference);
    this.last = current
      ? { solution: current, reference: false }
      : old
        ? { solution: old, reference: true }
        : undefined;
    if (current) this.drawFitted(current);
    else this.drawReference(old);
  }

  /** Planar X, Y pairs as a line of pane positions. */
  private line(xy: Float64Array): L.LatLng[] {
    const pts: L.LatLng[] = [];
    for (let i = 0; i + 1 < xy.length; i += 2) pts.push(this.toLatLng(xy[i]!, xy[i + 1]!));
    return pts;
  }

  /** The fit refused: nothing placed by a fit stays; the last good path, if any, dashed and labelled. */
  private drawReference(old: Solution | undefined): void {
    this.drawCurrent(undefined);
    this.fitted.clearLayers();
    this.lines.clear();
    this.residuals.clear();
    this.envelopeLayer.clearLayers();
    this.envelopeLayer.remove();
    this.projected.remove();
    this.projectedBare.addTo(this.map).setData(new Float64Array(0));
    this.measured.setData(new Float64Array(0));
    if (!old || !this.shown.path) return;
    this.frame = old.derived.map;
    const path = this.line(old.envelope.path);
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

  private drawFitted(solution: Solution): void {
    this.fitted.clearLayers();
    const { fit, envelope, derived } = solution;
    this.frame = derived.map;
    this.drawCurrent(this.currentOutlined(solution));
    const line = (xy: Float64Array) => this.line(xy);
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
      this.projected.addTo(this.map).setData(this.paneXY(solution.targets), this.paneXY(solution.feet!));
    } else {
      this.projected.remove();
      this.projectedBare.addTo(this.map).setData(this.paneXY(solution.targets));
    }
    this.drawTruth(solution);
    const targets = solution.project.targets;
    if (targets.length <= LABEL_LIMIT) {
      targets.forEach((p, i) =>
        this.fitted.addLayer(
          label(this.toLatLng(solution.targets[2 * i]!, solution.targets[2 * i + 1]!), p.id, "unbend-target-label"),
        ),
      );
    }
    this.drawResiduals(solution);
    this.drawEnvelope(solution, line);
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
    const largest = Math.max(...vectors.map((v) => Math.hypot(v.dx, v.dy)), 0);
    if (!(largest > 0) || !quality.size) return;
    const b = this.map.getBounds();
    const km = solution.derived.map.kmPerUnit;
    // The view's width in planar units: on a geographic map its ground width over the unit's length.
    const width = this.geographic
      ? this.map.distance(L.latLng(b.getCenter().lat, b.getWest()), L.latLng(b.getCenter().lat, b.getEast())) /
        (km * 1000)
      : Math.abs(b.getEast() - b.getWest());
    const raw = (RESIDUAL_SHARE * width) / largest;
    const scale = 10 ** Math.floor(Math.log10(raw));
    const style = {
      renderer: this.checkRenderer,
      color: "#cf222e",
      weight: 2,
      interactive: false,
      className: "unbend-residual",
    };
    for (const { c, dx, dy } of vectors)
      this.residuals.line(
        `vector ${c.id}`,
        [this.toLatLng(c.X, c.Y), this.toLatLng(c.X + dx * scale, c.Y + dy * scale)],
        style,
      );
    // The box is in map coordinates (X, Y or lon, lat): placed with latLngOf; top left, as the km scale bar has the bottom right.
    const corner = this.latLngOf([
      this.box.x0 + (this.box.x1 - this.box.x0) * SCALE_INSET,
      this.box.y1 - (this.box.y1 - this.box.y0) * SCALE_INSET,
    ]);
    this.residuals.label(
      "scale",
      corner,
      `residuals drawn ${residualScale(scale)} (largest ${withUnit(sig(largest), planarUnitName(solution.project.map, km))})`,
      "unbend-scale-label unbend-residual-scale",
    );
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
    for (const c of solution.envelope.circles) {
      // On a geographic map the circle is the planar one, drawn as a lon/lat ring (circleRing says why not L.circle).
      this.envelopeLayer.addLayer(
        this.geographic && this.frame
          ? L.polygon(
              circleRing(this.frame, c.X, c.Y, c.radius, this.map.getCenter().lng).map(([lon, lat]) =>
                L.latLng(lat, lon),
              ),
              style,
            )
          : L.circle(this.toLatLng(c.X, c.Y), { ...style, radius: c.radius }),
      );
      const text = `${c.id}: ${c.tangencyError >= 0 ? "+" : ""}${Number(c.tangencyError.toPrecision(2))}`;
      this.envelopeLayer.addLayer(label(this.toLatLng(c.X + c.radius, c.Y), text, "unbend-tangency-label"));
    }
    this.envelopeLayer.addTo(this.map);
  }
}

/** A residual drawing scale (a power of ten) in words: "100× their length", "at 1/1,000 of their length". */
export function residualScale(scale: number): string {
  if (scale >= 1) return `${EN.format(Math.round(scale))}× their length`;
  return `at 1/${EN.format(Math.round(1 / scale))} of their length`;
}

/** Numbers with English thousands separators, the format made once (toLocaleString makes one each call, in each drag frame). */
const EN = new Intl.NumberFormat("en");
