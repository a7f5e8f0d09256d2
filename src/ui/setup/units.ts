/** Map units by name and km per unit, for the tables' km columns. */
import type { MapSetup } from "../../state";

/** The linear units a projected CRS can have (see kmPerUnitOf in src/crs/frame.ts), by km per unit. */
const PROJECTED_UNITS: readonly (readonly [number, string])[] = [
  [0.001, "m"],
  [1, "km"],
  [0.0003048, "ft"],
  [1.2 / 3937, "US ft"],
];
/** km per unit computed two ways (a proj string's +units or +to_meter) agree to this relative error. */
const SAME_UNIT = 1e-9;

/**
 * What one planar unit of the geometry is called: the planar map's declared units, or on a
 * geographic map the projected CRS's linear unit (metres, unless the CRS says otherwise), from
 * the map frame's km per unit.
 *
 * @example planarUnitName({ kind: "geographic", crs: "", tiles: { url: "", attribution: "" } }, 0.001) // "m"
 */
export function planarUnitName(map: MapSetup, kmPerUnit: number): string {
  if (map.kind === "planar") return map.units.trim() || "map units";
  const known = PROJECTED_UNITS.find(([k]) => Math.abs(kmPerUnit - k) <= SAME_UNIT * k);
  return known ? known[1] : `units of ${Number(kmPerUnit.toPrecision(4))} km`;
}

/**
 * A length and its unit, as text: "0.0021 m". A unit that starts with a number (the paper's
 * "1/4 inch") reads as "0.0021 units of 1/4 inch", not "0.0021 1/4 inch".
 */
export function withUnit(value: string, unit: string): string {
  return /^[0-9.]/.test(unit) ? `${value} units of ${unit}` : `${value} ${unit}`;
}
