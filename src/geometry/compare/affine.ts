import type { PreparedControls } from "../controls";
import type { Control, Diagnostics, FitOptions, Transform } from "../types";
import { type Affine, affineK, affineTransform, FLAT_WHY, requireInvertible } from "./affine-map";
import { frameOf } from "./frame";
import { prepareCompare, sRange } from "./prepare";
import { type CheckedSolve, solveChecked } from "./solve";

/** The details of an affine fit: the fitted map, about the controls' strip centroid. */
export interface AffineDetails {
  readonly affine: Affine;
}

/** What an affine fit says of itself (under either of its names). */
export type AffineDiagnostics = Diagnostics<"affine" | "polynomial1", AffineDetails>;

/** Why an affine (or any 2-D polynomial) design goes singular. */
export const COLLINEAR_WHY = "the controls lie on one line in the strip (or nearly), so the fit cannot see across it";

/**
 * The least-squares affine of prepared controls, about their strip centroid: the full
 * 6-parameter fit, and the start of Newton's iteration for the smoother methods (the caller
 * checks that it has an inverse, `requireInvertible`). Refuses a singular design.
 */
export function affineLeastSquares(method: string, c: PreparedControls): { map: Affine; solve: CheckedSolve } {
  const n = c.length;
  const f = frameOf(method, "strip", c.S, c.t);
  const design = new Float64Array(3 * n),
    bx = new Float64Array(n),
    by = new Float64Array(n);
  let mx = 0,
    my = 0;
  for (let i = 0; i < n; i++) {
    mx += c.X[i]! / n;
    my += c.Y[i]! / n;
  }
  for (let i = 0; i < n; i++) {
    design.set([1, (c.S[i]! - f.cx) / f.scale, (c.t[i]! - f.cy) / f.scale], 3 * i);
    bx[i] = c.X[i]! - mx;
    by[i] = c.Y[i]! - my;
  }
  const solve = solveChecked(method, design, n, 3, [bx, by], COLLINEAR_WHY);
  const [x0, xs, xt] = solve.x[0]!,
    [y0, ys, yt] = solve.x[1]!;
  const map: Affine = {
    S0: f.cx,
    t0: f.cy,
    X0: mx + x0!,
    Y0: my + y0!,
    a: xs! / f.scale,
    b: xt! / f.scale,
    c: ys! / f.scale,
    d: yt! / f.scale,
  };
  return { map, solve };
}

function fitAffineNamed(
  method: AffineDiagnostics["model"],
  controls: readonly Control[],
): Transform<AffineDiagnostics> {
  const c = prepareCompare(method, controls, 3, "its 6 parameters");
  const { map, solve } = affineLeastSquares(method, c);
  requireInvertible(method, map, FLAT_WHY);
  return affineTransform(
    method,
    map,
    sRange(c),
    Object.freeze({
      model: method,
      k: affineK(map),
      condition: solve.condition,
      warnings: Object.freeze(solve.warnings),
      // Three controls for its three parameters in each of X and Y.
      ...(solve.exact ? { interpolates: "fewest" as const } : {}),
      details: Object.freeze({ affine: Object.freeze(map) }),
    }),
  );
}

/**
 * The 6-parameter affine X = X0 + a s + b u, Y = Y0 + c s + d u fitted by least squares.
 * Needs three controls not on one line in the strip. Closed-form inverse. `k` is ignored.
 */
export function fitAffine(controls: readonly Control[], _options: FitOptions = {}): Transform<AffineDiagnostics> {
  return fitAffineNamed("affine", controls);
}

/** The affine under GDAL's name for it (`gdaltransform -order 1`). Same fit as `fitAffine`. */
export function fitPolynomial1(controls: readonly Control[], _options: FitOptions = {}): Transform<AffineDiagnostics> {
  return fitAffineNamed("polynomial1", controls);
}

/** The least-squares affine as the start of a smooth method's Newton inverse, checked invertible. */
export function newtonStart(method: string, c: PreparedControls): Affine {
  const { map } = affineLeastSquares(method, c);
  requireInvertible(
    method,
    map,
    "the least-squares affine of the controls has no inverse to start the inverse from: their map positions lie on one line, or the fit folds the strip over itself",
  );
  return map;
}
