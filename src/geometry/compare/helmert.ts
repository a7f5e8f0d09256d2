import type { Control, Diagnostics, FitOptions, Transform } from "../types";
import { type Affine, affineK, affineTransform, FLAT_WHY, requireInvertible } from "./affine-map";
import { frameOf } from "./frame";
import { prepareCompare, sRange } from "./prepare";
import { solveChecked } from "./solve";

/** The details of a helmert fit: its scale, its rotation (radians) and the map as an affine. */
export interface HelmertDetails {
  readonly scale: number;
  readonly rotation: number;
  readonly affine: Affine;
}

/** What a helmert fit says of itself. */
export type HelmertDiagnostics = Diagnostics<"helmert", HelmertDetails>;

/**
 * The 4-parameter similarity (Helmert) X = a s - b u + X0, Y = b s + a u + Y0 fitted by least
 * squares to all enabled controls: one scale, one rotation, one shift. Needs two controls at
 * distinct strip points. Closed-form inverse. `k` is ignored: the similarity estimates its scale.
 * On centred, RMS-scaled strip coordinates its design has orthogonal columns of equal length,
 * so `diagnostics.condition` is 1 for every control set: it never warns.
 *
 * @example
 * const fit = fitHelmert(controls);
 * fit.toMap(10, 2); // { X, Y, extrapolated }
 */
export function fitHelmert(controls: readonly Control[], _options: FitOptions = {}): Transform<HelmertDiagnostics> {
  const method = "helmert";
  const c = prepareCompare(method, controls, 2, "its 4 parameters");
  const n = c.length;
  const f = frameOf(method, "strip", c.S, c.t);
  let mx = 0,
    my = 0;
  for (let i = 0; i < n; i++) {
    mx += c.X[i]! / n;
    my += c.Y[i]! / n;
  }
  // Unknowns (a, b, X0, Y0) on normalised strip coordinates; rows X then Y for each control.
  const design = new Float64Array(2 * n * 4),
    rhs = new Float64Array(2 * n);
  for (let i = 0; i < n; i++) {
    const s = (c.S[i]! - f.cx) / f.scale,
      u = (c.t[i]! - f.cy) / f.scale;
    design.set([s, -u, 1, 0, u, s, 0, 1], 8 * i);
    rhs[2 * i] = c.X[i]! - mx;
    rhs[2 * i + 1] = c.Y[i]! - my;
  }
  const r = solveChecked(method, design, 2 * n, 4, [rhs], "the controls do not fix a scale and rotation");
  const [pa, pb, p0, p1] = r.x[0]!;
  const A = pa! / f.scale,
    B = pb! / f.scale;
  const map: Affine = { S0: f.cx, t0: f.cy, X0: mx + p0!, Y0: my + p1!, a: A, b: -B, c: B, d: A };
  requireInvertible(method, map, FLAT_WHY);
  const rotation = Math.atan2(B, A);
  return affineTransform(
    method,
    map,
    sRange(c),
    Object.freeze({
      model: method,
      k: affineK(map),
      condition: r.condition,
      warnings: Object.freeze(r.warnings),
      // Two controls' four coordinates for its four parameters.
      ...(r.exact ? { interpolates: "fewest" as const } : {}),
      details: Object.freeze({ scale: Math.hypot(A, B), rotation, affine: Object.freeze(map) }),
    }),
  );
}
