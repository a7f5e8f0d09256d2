import type { MapSetup } from "./project";

/** A geographic map's raster: an image with known lon/lat bounds. */
export type GeoRaster = NonNullable<Extract<MapSetup, { kind: "geographic" }>["raster"]>;

/** The bounds of a raster, in the project's order: west, south, east, north (degrees). */
export type RasterBounds = GeoRaster["bounds"];

/** The names of the four bounds, in the order they are stored. */
export const BOUND_NAMES = ["west", "south", "east", "north"] as const;
export type BoundName = (typeof BOUND_NAMES)[number];

/** Web Mercator's last latitude, rounded in: Leaflet clamps at 85.0511287798 (atan(sinh(pi))). */
export const MERCATOR_MAX_LAT = 85.05;
/** Longitudes of a raster stay on one copy of the world (no raster across the antimeridian yet). */
export const RASTER_MAX_LON = 180;

/**
 * Why these bounds cannot place a raster, naming the bound at fault, or undefined when they can:
 * each finite, west < east within +-180, south < north within web Mercator's +-85.05.
 *
 * @example rasterBoundsProblem([-170, 69, -160, 71]) // undefined
 */
export function rasterBoundsProblem(b: readonly number[]): { bound: BoundName; message: string } | undefined {
  for (const [i, name] of BOUND_NAMES.entries()) {
    const v = b[i];
    if (v === undefined || !Number.isFinite(v))
      return { bound: name, message: `the ${name} bound must be a finite number of degrees` };
    const lat = i % 2 === 1,
      max = lat ? MERCATOR_MAX_LAT : RASTER_MAX_LON;
    if (Math.abs(v) > max)
      return {
        bound: name,
        message: `the ${name} bound must lie within ±${max}° (${lat ? "web Mercator stops there" : "one copy of the world"}), not ${v}`,
      };
  }
  const [w, s, e, n] = b as [number, number, number, number];
  if (!(w < e)) return { bound: "east", message: `the east bound (${e}) must be east of the west bound (${w})` };
  if (!(s < n)) return { bound: "north", message: `the north bound (${n}) must be north of the south bound (${s})` };
  return undefined;
}

/**
 * Set one bound of a geographic map's raster, checked: the new map setup, or the problem (and
 * nothing changes). The caller runs the setup as a command (setMap), so it is undoable.
 */
export function withBound(
  map: MapSetup,
  bound: BoundName,
  value: number,
): Extract<MapSetup, { kind: "geographic" }> | { bound: BoundName; message: string } {
  if (map.kind !== "geographic" || !map.raster)
    return { bound, message: "there is no map raster to place: open a map image first" };
  const bounds = [...map.raster.bounds] as [number, number, number, number];
  bounds[BOUND_NAMES.indexOf(bound)] = value;
  const why = rasterBoundsProblem(bounds);
  return why ?? { ...map, raster: { ...map.raster, bounds } };
}
