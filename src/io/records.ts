import type { Transform } from "../geometry";
import type { MapFrame } from "../crs";
import type { StripFrame } from "../strip";
import { wrapLongitude } from "./geojson";

/** A target as the UI and the command line hold it: image pixels, and optional words. */
export interface TargetInput {
  readonly id: string;
  readonly label?: string;
  /** The floe it is (the same floe on other strips makes a track). */
  readonly floe?: string;
  readonly time?: string;
  readonly strip: readonly [number, number];
}

/** A target carried through the fit: every frame's coordinates, ready to write. */
export interface TargetRecord {
  readonly id: string;
  readonly label?: string;
  readonly floe?: string;
  readonly time?: string;
  readonly col: number;
  readonly row: number;
  readonly S: number;
  readonly t: number;
  /** The planar (projected, on a geographic map) frame the geometry runs in. */
  readonly X: number;
  readonly Y: number;
  /** Present on geographic maps; the longitude in [-180, 180]. */
  readonly lon?: number;
  readonly lat?: number;
  /** Outside the controls' S range. */
  readonly extrapolated: boolean;
}

/**
 * Targets through the strip frame, the fit and the map frame. `geographic`: add lon, lat from
 * the map frame's inverse (a planar map has none), the longitude wrapped into [-180, 180].
 */
export function projectTargets(
  targets: readonly TargetInput[],
  strip: StripFrame,
  fit: Transform,
  map: MapFrame,
  geographic: boolean,
): TargetRecord[] {
  const n = targets.length;
  const S = new Float64Array(n),
    t = new Float64Array(n),
    X = new Float64Array(n),
    Y = new Float64Array(n),
    flags = new Uint8Array(n);
  targets.forEach((q, i) => {
    [S[i], t[i]] = strip.toST(q.strip[0], q.strip[1]);
  });
  fit.toMapInto(S, t, X, Y, flags);
  return targets.map((q, i): TargetRecord => {
    const base = {
      id: q.id,
      ...(q.label !== undefined ? { label: q.label } : {}),
      ...(q.floe !== undefined ? { floe: q.floe } : {}),
      ...(q.time !== undefined ? { time: q.time } : {}),
      col: q.strip[0],
      row: q.strip[1],
      S: S[i]!,
      t: t[i]!,
      X: X[i]!,
      Y: Y[i]!,
      extrapolated: flags[i] === 1,
    };
    if (!geographic) return base;
    const [lon, lat] = map.fromPlanar(X[i]!, Y[i]!);
    // proj4 may answer 181.07 for -178.93: every writer takes the longitude from here, in [-180, 180].
    return { ...base, lon: wrapLongitude(lon), lat };
  });
}
