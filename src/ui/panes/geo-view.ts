/** The geographic map pane's view: tiles, the CRS's frame, and lon/lat <-> Leaflet. */
import L from "leaflet";
import type { MapSetup } from "../../state";
import type { ZoomRange } from "./content";

/** The geographic map's setup. */
export type GeoSetup = Extract<MapSetup, { kind: "geographic" }>;

/** The deepest zoom offered on a geographic map (OpenStreetMap's standard tiles go to 19). */
const GEO_MAX_ZOOM = 19;
/** The shallowest: the whole world 512 px across. */
const GEO_MIN_ZOOM = 1;
/** The zoom levels a geographic map offers; the content narrows them (Framing). */
export const GEO_ZOOM_RANGE: ZoomRange = { min: GEO_MIN_ZOOM, max: GEO_MAX_ZOOM };
/** Earth's equatorial circumference in web Mercator metres (2 pi 6378137), for metres per pixel. */
const MERCATOR_CIRCUMFERENCE_M = 40_075_016.686;
/** Leaflet's tile size in pixels. */
const TILE_PX = 256;

/**
 * A geographic Leaflet map (L.CRS.EPSG3857, lon/lat) with an attribution control for the tile
 * layer's credit and a metric scale. Shown in lon/lat; the geometry runs in the project's
 * projected CRS, and everything drawn goes through its fromPlanar.
 */
export function geoMap(container: HTMLElement): L.Map {
  const map = L.map(container, {
    crs: L.CRS.EPSG3857,
    zoomSnap: 0.25,
    minZoom: GEO_MIN_ZOOM,
    maxZoom: GEO_MAX_ZOOM,
    attributionControl: true,
    renderer: L.canvas(),
    worldCopyJump: false,
  });
  map.attributionControl.setPrefix(false);
  L.control.scale({ imperial: false, position: "bottomright" }).addTo(map);
  return map;
}

/** Ground metres per screen pixel at the centre of a web Mercator map's view. */
export function metresPerPixel(map: L.Map): number {
  const c = map.getCenter();
  return (MERCATOR_CIRCUMFERENCE_M * Math.cos((c.lat * Math.PI) / 180)) / (TILE_PX * 2 ** map.getZoom());
}

/** Text as HTML with its markup characters escaped (Leaflet inserts attributions as HTML). */
export const escapeHtml = (text: string): string =>
  text.replace(/[&<>"']/g, (c) => ({ "&": "&amp;", "<": "&lt;", ">": "&gt;", '"': "&quot;", "'": "&#39;" })[c]!);

/** How the tiles have fared since the backdrop was set: how many loaded, how many failed, and from which hosts. */
export interface TileReport {
  readonly loaded: number;
  readonly failed: number;
  readonly hosts: readonly string[];
}

/** The host (and port) a tile came from, or the URL itself when it cannot be read. */
function hostOf(src: string): string {
  try {
    return new URL(src).host;
  } catch {
    return src;
  }
}

/**
 * The backdrop of a geographic map: an XYZ tile layer (none for an empty URL) with its
 * attribution. A tile URL typed in the map setup is checked by mapSetupProblem; one from a project
 * file only by the file's schema, so MapBackdrop leaves out tiles the page's CSP would block. A
 * raster with known lon/lat bounds is drawn over it through its pyramid (ImageUi.sync, then
 * PyramidLayer, which follows web Mercator's rows; L.imageOverlay would not).
 */
export class GeoBackdrop {
  private tiles: L.TileLayer | undefined;
  private readonly raster: boolean;

  /** `failed` hears of each tile that fails, with the tally so far (offline, a server that refuses). */
  constructor(into: L.Map | L.LayerGroup, setup: GeoSetup, failed?: (report: TileReport) => void) {
    const { url, attribution } = setup.tiles;
    if (url.trim() !== "") {
      this.tiles = L.tileLayer(url.trim(), {
        attribution: escapeHtml(attribution),
        maxZoom: GEO_MAX_ZOOM,
        crossOrigin: false,
        className: "unbend-tiles",
      }).addTo(into);
      let loaded = 0,
        bad = 0;
      const hosts = new Set<string>();
      this.tiles.on("tileload", () => loaded++);
      this.tiles.on("tileerror", (e: L.TileErrorEvent) => {
        bad++;
        hosts.add(hostOf((e.tile as HTMLImageElement).src));
        failed?.({ loaded, failed: bad, hosts: [...hosts] });
      });
    }
    this.raster = setup.raster !== undefined;
  }

  /** Is anything shown behind the drawing (tiles or a raster)? */
  get empty(): boolean {
    return !this.tiles && !this.raster;
  }
}
