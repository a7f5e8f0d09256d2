import { PLANAR_GEOJSON } from "./planar-geojson";
import type { TargetRecord } from "./records";

export { PLANAR_GEOJSON };

/**
 * GeoJSON (RFC 7946): lon/lat on WGS 84, which only a geographic map has. A planar map (a scan
 * in its own units) has no geographic reference, so it is refused with the reason.
 */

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

/** A longitude in [-180, 180] (RFC 7946 positions); one already there is kept as it is. */
export function wrapLongitude(lon: number): number {
  if (lon >= -180 && lon <= 180) return lon;
  return ((((lon + 180) % 360) + 360) % 360) - 180;
}

/**
 * A line of lon, lat positions cut where it crosses the antimeridian (RFC 7946 section 3.1.9):
 * a step whose longitude changes by more than 180 degrees goes the short way round, so the line
 * ends at the meridian (at the latitude interpolated there) and the next piece starts on its other side.
 *
 * @example splitAtAntimeridian([[179, 70], [-179, 72]]) // [[[179, 70], [180, 71]], [[-180, 71], [-179, 72]]]
 */
export function splitAtAntimeridian(line: readonly (readonly [number, number])[]): [number, number][][] {
  const pieces: [number, number][][] = [];
  let piece: [number, number][] = [];
  line.forEach(([lon0, lat], i) => {
    const lon = wrapLongitude(lon0);
    const prev = piece.at(-1);
    if (i > 0 && prev && Math.abs(lon - prev[0]) > 180) {
      // Eastward over the meridian (e.g. 179 -> -179): the next point is at lon + 360 on the way.
      const east = lon < prev[0],
        edge = east ? 180 : -180;
      const unwrapped = east ? lon + 360 : lon - 360;
      const f = (edge - prev[0]) / (unwrapped - prev[0]);
      const latAt = prev[1] + f * (lat - prev[1]);
      piece.push([edge, latAt]);
      pieces.push(piece);
      piece = [[-edge, latAt]];
    }
    piece.push([lon, lat]);
  });
  if (piece.length) pieces.push(piece);
  return pieces;
}

/** A GeoJSON Feature as the writers build it. */
export type Feature = {
  type: "Feature";
  geometry: { type: string; coordinates: unknown };
  properties: Record<string, unknown>;
};

/** A target as a Point (kind "target"), its other properties first and the record's own after them. */
export function targetFeature(r: TargetRecord, model: string, properties?: Readonly<Record<string, unknown>>): Feature {
  if (r.lon === undefined || r.lat === undefined) throw new Error(`target ${r.id} has no lon, lat`);
  const { lon, lat, ...rest } = r;
  return {
    type: "Feature",
    geometry: { type: "Point", coordinates: [wrapLongitude(lon), lat] },
    properties: { ...properties, kind: "target", ...rest, model },
  };
}

/** The features after the targets: the flight path (cut at the antimeridian) and the controls. */
export function pathAndControlFeatures(input: Omit<GeoJsonInput, "targets" | "targetProperties">): Feature[] {
  const features: Feature[] = [];
  if (input.path && input.path.length >= 4) {
    const line: [number, number][] = [];
    for (let i = 0; i + 1 < input.path.length; i += 2) line.push([input.path[i]!, input.path[i + 1]!]);
    const pieces = splitAtAntimeridian(line);
    const geometry =
      pieces.length === 1
        ? { type: "LineString", coordinates: pieces[0] }
        : { type: "MultiLineString", coordinates: pieces };
    features.push({ type: "Feature", geometry, properties: { kind: "flight-path", model: input.model } });
  }
  for (const c of input.controls) {
    const { lon, lat, ...rest } = c;
    features.push({
      type: "Feature",
      geometry: { type: "Point", coordinates: [wrapLongitude(lon), lat] },
      properties: { kind: "control", ...rest },
    });
  }
  return features;
}

/**
 * The FeatureCollection's text in pieces, for a writer that goes a feature at a time: `head`,
 * then `feature(f, i)` for the i-th feature, then `tail`; together the same bytes as writeGeoJson.
 */
export const geoJsonPieces = {
  head: '{\n "type": "FeatureCollection",\n "features": [',
  feature: (f: Feature, i: number): string =>
    `${i > 0 ? "," : ""}\n  ${JSON.stringify(f, null, 1).replace(/\n/g, "\n  ")}`,
  tail: (count: number): string => (count > 0 ? "\n ]\n}\n" : "]\n}\n"),
};

/**
 * A FeatureCollection: targets as Points (kind "target", with every frame's coordinates as
 * properties), the flight path as a LineString (kind "flight-path"; a MultiLineString cut at the
 * antimeridian where it crosses it), the controls as Points (kind "control"); longitudes in
 * [-180, 180]. Throws an Error with PLANAR_GEOJSON when `geographic` is false.
 */
export function writeGeoJson(input: GeoJsonInput, geographic: boolean): string {
  if (!geographic) throw new Error(PLANAR_GEOJSON);
  const features = [
    ...input.targets.map((r, i) => targetFeature(r, input.model, input.targetProperties?.[i])),
    ...pathAndControlFeatures(input),
  ];
  return JSON.stringify({ type: "FeatureCollection", features }, null, 1) + "\n";
}
