/** Where images lie on their panes: the strip's placement, a map image's by its world file, a raster's bounds, and framing them. */
import type L from "leaflet";
import { imageCorners, type World } from "../../crs";
import { MERCATOR_MAX_LAT, RASTER_MAX_LON, type RasterBounds } from "../../state";
import type { Affine } from "./pyramid";
import { fitTo } from "../panes/pane";

/** The strip pane: lng = col, lat = -row. */
export const STRIP_PLACE: Affine = [1, 0, 0, 0, -1, 0];

/** A planar map's image placement as pane coordinates (lng = X, lat = Y) of image positions. */
export function worldPlace(w: World): Affine {
  const [A, D, B, E, C, F] = w;
  return [A, B, C - 0.5 * (A + B), D, E, F - 0.5 * (D + E)];
}

/** A north-up, east-right world file in degrees as raster bounds (its C, F are pixel (0, 0)'s centre). */
export function worldBounds(w: World, width: number, height: number): [number, number, number, number] {
  const [A, , , E, C, F] = w;
  const west = C - A / 2,
    north = F - E / 2;
  return [west, north + E * height, west + A * width, north];
}

/** Fit a map image placed by `world` to the view. */
export function fitImage(map: L.Map, world: World, width: number, height: number): void {
  const c = imageCorners(world, width, height);
  const xs = c.map((q) => q[0]),
    ys = c.map((q) => q[1]);
  fitTo(map, Math.min(...xs), Math.max(...xs), Math.min(...ys), Math.max(...ys));
}

/** The view's bounds, kept within one world copy and web Mercator's latitudes. */
export function viewBounds(map: L.Map): RasterBounds {
  const b = map.getBounds();
  const lon = (x: number) => Math.max(-RASTER_MAX_LON, Math.min(RASTER_MAX_LON, x));
  const lat = (y: number) => Math.max(-MERCATOR_MAX_LAT, Math.min(MERCATOR_MAX_LAT, y));
  return [lon(b.getWest()), lat(b.getSouth()), lon(b.getEast()), lat(b.getNorth())];
}
