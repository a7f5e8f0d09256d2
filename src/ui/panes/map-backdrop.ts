/** The map pane's backdrop: the grid over the content, the km scale bar, the tiles, and a notice when tiles fail. */
import L from "leaflet";
import type { Project } from "../../state";
import { insecureTileProblem } from "../../io";
import { el } from "../dom";
import { mapContent } from "./content";
import type { Box } from "./extent";
import { GeoBackdrop, type TileReport } from "./geo-view";
import { gridLayer, gridStep, label, ll } from "./pane";

/** The scale bar's distance from the corner, as a fraction of the box height. */
export const SCALE_INSET = 0.06;

/** The Leaflet pane of the grid: over the tiles and the map image, under everything fitted. */
export const BACKDROP_PANE = "unbend-backdrop";

/** What the grid, the scale bar and the tiles are drawn in: redrawn when the map setup changes. */
export class MapBackdrop {
  private readonly backdrop = L.layerGroup();
  private tileNotice: L.Control | undefined;
  /** The content's extent (controls, true positions, the map image), which the grid covers. */
  box: Box;
  /** A planar map's unit name, for the coordinate readout. */
  units = "";

  /** The backdrop for `project`'s map setup, on `map` (which has a view already: the renderers need one before the first layer). */
  constructor(
    private readonly map: L.Map,
    project: Project,
  ) {
    this.box = mapContent(project).box;
    this.backdrop.addTo(this.map);
    this.set(project);
  }

  /**
   * Follow a new map setup of the same kind in place (the view stays): the grid over the content,
   * the scale bar, the tiles and their attribution, the readout's unit.
   */
  set(project: Project): void {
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
}
