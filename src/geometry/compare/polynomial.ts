import type { Control, Diagnostics, FitOptions, Transform } from "../types";
import { COLLINEAR_WHY } from "./affine";
import { type Frame, frameOf } from "./frame";
import { centredMap, prepareCompare } from "./prepare";
import { fittedSmooth } from "./smooth-map";
import { solveChecked } from "./solve";
import { fullPolynomial } from "./terms";

/** A polynomial's order. */
type Order = 1 | 2 | 3;

/** The details of a polynomial fit: its order, its terms in each of X and Y, and its strip frame. */
export interface PolynomialDetails<O extends Order = Order> {
  readonly order: O;
  readonly terms: number;
  readonly frame: Frame;
}

/** What a polynomial fit of order O says of itself. */
export type PolynomialDiagnostics<O extends Order = Order> = Diagnostics<`polynomial${O}`, PolynomialDetails<O>>;

/**
 * The full 2-D polynomial of the given order in (S, t), X and Y each, fitted by least squares
 * as `gdaltransform -order N` does (same terms; the fit does not depend on how the inputs are
 * normalised, only the reported condition does). Needs as many controls as terms, spread in 2-D.
 * The inverse is Newton's iteration from the least-squares affine. `k` is ignored.
 */
export function fitPolynomial<O extends Order>(
  order: O,
  controls: readonly Control[],
): Transform<PolynomialDiagnostics<O>> {
  const method = `polynomial${order}` as const;
  const terms = fullPolynomial(order);
  const m = terms.size;
  const c = prepareCompare(method, controls, m, `${m} terms each in X and Y`);
  const n = c.length;
  const f = frameOf(method, "strip", c.S, c.t);
  const design = new Float64Array(n * m);
  // Fit X and Y about their mean, as helmert and affine do: at UTM-size coordinates the constant
  // term would otherwise cost the solve the digits of the offset.
  const { mx, my, dx: bx, dy: by } = centredMap(c);
  for (let i = 0; i < n; i++) terms.row((c.S[i]! - f.cx) / f.scale, (c.t[i]! - f.cy) / f.scale, design, i * m);
  const r = solveChecked(method, design, n, m, [bx, by], `${COLLINEAR_WHY}, or on too few lines for order ${order}`);
  const coef = new Float64Array(2 * m);
  coef.set(r.x[0]!, 0);
  coef.set(r.x[1]!, m);
  const g = new Float64Array(3);
  const inv = 1 / f.scale;
  const forward = (S: number, t: number, w: Float64Array, jac: boolean) => {
    const s = (S - f.cx) * inv,
      u = (t - f.cy) * inv;
    terms.evaluate(coef, 0, s, u, g, jac);
    w[0] = mx + g[0]!;
    w[2] = g[1]! * inv;
    w[3] = g[2]! * inv;
    terms.evaluate(coef, m, s, u, g, jac);
    w[1] = my + g[0]!;
    w[4] = g[1]! * inv;
    w[5] = g[2]! * inv;
  };
  // Rank is fine here, so the affine (a sub-model) is too; its inverse starts Newton.
  // As many controls as terms: the polynomial passes through them all.
  return fittedSmooth(method, forward, c, f, r, { order, terms: m }, r.exact ? "fewest" : undefined);
}

/** The full quadratic (6 terms each for X and Y), as `gdaltransform -order 2`. */
export function fitPolynomial2(
  controls: readonly Control[],
  _options: FitOptions = {},
): Transform<PolynomialDiagnostics<2>> {
  return fitPolynomial(2, controls);
}

/** The full cubic (10 terms each for X and Y), as `gdaltransform -order 3`. */
export function fitPolynomial3(
  controls: readonly Control[],
  _options: FitOptions = {},
): Transform<PolynomialDiagnostics<3>> {
  return fitPolynomial(3, controls);
}
