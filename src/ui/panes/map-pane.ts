/** The map pane: its setup (Leaflet panes, view, controls), its layer toggles, and the drawing of each fit through its parts. */
import L from "leaflet";
import type { MapCoord } from "../../crs";
import type { ControlPair, Project } from "../../state";
import { ControlLayer } from "./control-layer";
import { mapContent } from "./content";
import type { Box } from "./extent";
import type { Solution } from "../fit/fitting";
import { Framing, PLANAR_ZOOM_RANGE } from "./framing";
import { GEO_ZOOM_RANGE, geoMap } from "./geo-view";
import { coordinateReadout, simpleMap, type Readout } from "./pane";
import { declutter } from "./declutter";
import type { Pyramid } from "../image/messages";
import type { RectifiedLayer } from "../overlay/rectified-layer";
import type { Footprints } from "../overlay/footprints";
import type { PaneWorld } from "../overlay/strip-input";
import { BACKDROP_PANE, MapBackdrop } from "./map-backdrop";
import { ENVELOPE_PANE, FittedLayers, type MapLayerName } from "./fitted-layers";
import { MapView } from "./map-view";
import {
  FOOTPRINTS_PANE,
  OTHERS_PANE,
  RECTIFIED_PANE,
  StripLayers,
  type CurrentLook,
  type OtherStrip,
} from "./strip-layers";

export { ENVELOPE_PANE, type MapLayerName } from "./fitted-layers";
export { residualScale } from "./residual-scale";
export type { CurrentLook, OtherStrip, StripOutlined } from "./strip-layers";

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
  /** Layers a tool draws while it works (a predicted counterpart, a pending control). */
  readonly overlay = L.layerGroup();
  /** The position readout (the pointer's, or the keyboard cursor's). */
  readonly readout: Readout;
  /** Zoom limits, fit to view and views checked against the map image, the raster and the points. */
  readonly framing: Framing;
  /** What the content was last followed for. */
  private contentFor: { map: Project["map"]; controls: Project["controls"]; targets: Project["targets"] } | undefined;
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
  /** Planar X, Y and map coordinates as pane positions. */
  private readonly view: MapView;
  /** The grid, the scale bar and the tiles. */
  private readonly backdrop: MapBackdrop;
  /** The strips rectified and outlined. */
  private readonly strips: StripLayers;
  /** Everything a fit places on the map. */
  private readonly layers: FittedLayers;
  /** The strip drawn through the current fit (its image once it is there). */
  readonly rectified: RectifiedLayer;
  /** The other strips rectified, each through its own fit (set by the app, not in a drag's frames). */
  readonly others: RectifiedLayer;
  /** Every strip's footprint: the current one's follows each fit, the others' are set with them. */
  readonly footprints: Footprints;

  constructor(
    container: HTMLElement,
    project: Project,
    onDrop: (id: string, at: MapCoord) => void,
    onDrag?: (id: string, at: MapCoord) => void,
    onSelect?: (id: string, additive: boolean) => void,
  ) {
    this.geographic = project.map.kind === "geographic";
    this.map = this.geographic ? geoMap(container) : simpleMap(container);
    this.view = new MapView(this.map, this.geographic);
    // A planar map's labels are kept apart by simpleMap; a geographic one's graticule labels here.
    if (this.geographic) declutter(this.map);
    this.readout = coordinateReadout(this.map, (at) =>
      this.geographic
        ? this.view.geoReadout(at)
        : `X ${at.lng.toFixed(3)}, Y ${at.lat.toFixed(3)}${this.backdrop.units ? ` (${this.backdrop.units})` : ""}`,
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
    this.strips = new StripLayers(this.view, this.shown);
    this.rectified = this.strips.rectified;
    this.others = this.strips.others;
    this.footprints = this.strips.footprints;
    this.layers = new FittedLayers(this.view, this.shown, () => this.backdrop.box);
    this.framing = new Framing(this.map, this.geographic ? GEO_ZOOM_RANGE : PLANAR_ZOOM_RANGE, "map");
    // A view first: the renderers need one before the first layer.
    this.followContent(project);
    this.framing.fit();
    this.backdrop = new MapBackdrop(this.map, project);
    // Drawing tolerances follow the zoom: redraw at the new scale.
    if (this.geographic) this.map.on("zoomend", () => this.redrawFitted());
    this.others.addTo(this.map);
    this.rectified.addTo(this.map);
    this.layers.addTo(this.map);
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

  /** The content's extent (controls, true positions, the map image), which the grid covers. */
  get box(): Box {
    return this.backdrop.box;
  }

  /** A drag's frames are drawn (the rectified strip roughly; the drop draws it exact). */
  get dragging(): boolean {
    return this.strips.dragging;
  }
  set dragging(on: boolean) {
    this.strips.dragging = on;
  }

  /** The current strip's colour and switch (set by the app before each draw). */
  get currentLook(): CurrentLook | undefined {
    return this.strips.currentLook;
  }
  set currentLook(look: CurrentLook | undefined) {
    this.strips.currentLook = look;
  }

  /**
   * Follow a new map setup of the same kind in place (the view stays): the grid over the content,
   * the scale bar, the tiles and their attribution, the readout's unit. A new kind needs a new
   * pane (Leaflet cannot change a map's CRS).
   */
  setBackdrop(project: Project): void {
    this.backdrop.set(project);
  }

  /** A planar map point as a pane position (through the map frame on a geographic map). */
  toLatLng(X: number, Y: number): L.LatLng {
    return this.view.toLatLng(X, Y);
  }

  /** Map coordinates ([X, Y] planar, [lon, lat] geographic) as a pane position. */
  latLngOf(c: MapCoord): L.LatLng {
    return this.view.latLngOf(c);
  }

  /** The map coordinates under a pane position (lon wrapped to [-180, 180] on a geographic map). */
  coordAt(at: L.LatLng): [number, number] {
    return this.view.coordAt(at);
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
    if (name === "rectified") this.strips.drawOthers();
  }

  /** The other strips to draw (each in its colour, the first under the later ones, all under the current one). */
  setOthers(strips: readonly OtherStrip[]): void {
    this.strips.setOthers(strips);
  }

  /** Every rectified strip's opacity, 0 to 1 (the slider's). */
  setOpacity(opacity: number): void {
    this.strips.setOpacity(opacity);
  }

  /** The pane's world, for the strips' mappings: planar, or web Mercator with longitudes near the view's. */
  paneWorld(): PaneWorld {
    return this.view.paneWorld();
  }

  private redrawFitted(): void {
    if (this.last?.reference) this.drawReference(this.last.solution);
    else if (this.last) this.drawFitted(this.last.solution);
  }

  /** The strip's image, to draw rectified (undefined: none, or not decoded yet). */
  setStripImage(pyramid: Pyramid | undefined): void {
    if (pyramid === this.strips.image) return;
    this.strips.image = pyramid;
    this.redrawFitted();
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

  /** The fit refused: no strip drawn through a fit; the last good path, if any, for reference. */
  private drawReference(old: Solution | undefined): void {
    this.strips.drawCurrent(undefined);
    this.layers.drawReference(old);
  }

  /** This project's fit: the current strip through it, then everything it places. */
  private drawFitted(solution: Solution): void {
    this.strips.drawCurrent(this.strips.currentOutlined(solution));
    this.layers.drawFitted(solution);
  }
}
