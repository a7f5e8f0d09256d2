import type { TargetRecord } from "./records";

/**
 * GeoJSON (RFC 7946): lon/lat on WGS 84, which only a geographic map has. A planar map (a scan
 * in its own units) has no geographic reference, so it is refused with the reason.
 */

/** Why a planar map cannot be written as GeoJSON (also the command line's message). */
export const PLANAR_GEOJSON =
  "GeoJSON needs longitude and latitude (RFC 7946), and a planar map has no geographic reference: export CSV instead";

/** A control as written: its id, whether it took part, and where it is on the map. */
export interface ControlRecord {
  readonly id: string;
  readonly enabled: boolean;
  readonly col: number;
  readonly row: number;
  readonly lon: number;
  readonly lat: number;
  /** Distance from the fitted position in map units, where known. */
  readonly residual?: number;
}

export interface GeoJsonInput {
  readonly model: string;
  readonly targets: readonly TargetRecord[];
  readonly controls: readonly ControlRecord[];
  /** The fitted flight path as interleaved lon, lat (geometry's `samplePath`, then the map frame's inverse). */
  readonly path?: ArrayLike<number>;
  /** More properties per target (e.g. a CSV's other columns), in target order; the record's own win. */
  readonly targetProperties?: readonly Readonly<Record<string, unknown>>[];
}

type Feature = { type: "Feature"; geometry: { type: string; coordinates: unknown }; properties: Record<string, unknown> };

/**
 * A FeatureCollection: targets as Points (kind "target", with every frame's coordinates as
 * properties), the flight path as a LineString (kind "flight-path"), the controls as Points
 * (kind "control"). Throws an Error with PLANAR_GEOJSON when `geographic` is false.
 */
export function writeGeoJson(input: GeoJsonInput, geographic: boolean): string {
  if (!geographic) throw new Error(PLANAR_GEOJSON);
  const features: Feature[] = [];
  input.targets.forEach((r, i) => {
    if (r.lon === undefined || r.lat === undefined) throw new Error(`target ${r.id} has no lon, lat`);
    const { lon, lat, ...rest } = r;
    features.push({ type: "Feature", geometry: { type: "Point", coordinates: [lon, lat] }, properties: { ...input.targetProperties?.[i], kind: "target", ...rest, model: input.model } });
  });
  if (input.path && input.path.length >= 4) {
    const coordinates: [number, number][] = [];
    for (let i = 0; i + 1 < input.path.length; i += 2) coordinates.push([input.path[i]!, input.path[i + 1]!]);
    features.push({ type: "Feature", geometry: { type: "LineString", coordinates }, properties: { kind: "flight-path", model: input.model } });
  }
  for (const c of input.controls) {
    const { lon, lat, ...rest } = c;
    features.push({ type: "Feature", geometry: { type: "Point", coordinates: [lon, lat] }, properties: { kind: "control", ...rest } });
  }
  return JSON.stringify({ type: "FeatureCollection", features }, null, 1) + "\n";
}
