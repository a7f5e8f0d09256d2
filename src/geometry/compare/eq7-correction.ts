import type { Control, Transform } from "../types";
import { FitError } from "../types";
import type { Affine } from "./affine-map";
import { coincidentBelow, frameOf, spreadOf } from "./frame";
import { controlLabel, prepareCompare, sRange } from "./prepare";
import { smoothTransform } from "./smooth-map";
import { type CheckedSolve, solveChecked } from "./solve";
import type { TermSet } from "./terms";

const WHY = "the controls' map positions do not spread in 2-D enough for the correction polynomial's terms";

/**
 * The paper's comparison construction: the similarity of eqs. (7a)-(7b) through the first and
 * last controls by S (Table 2 column 4), then a polynomial correction dX(X, Y), dY(X, Y)
 * fitted to its residuals at the controls (least squares; square with as many controls as terms).
 *
 * The correction's variables are the controls' *measured* map positions (normalised), and a
 * point is corrected at its eq. (7) position. Fitted at the eq. (7) positions instead, it is
 * exactly singular for controls on one strip line (eq. 7 maps a line to a line), as in Table 1;
 * the measured reading is the one that reproduces Table 2's columns (2) and (3). The price:
 * a control off the eq. (7) pair is corrected at its eq. (7) position, not where the correction
 * was fitted, so the fit misses it (Table 1: by up to 1.1 units, at C).
 */
export function fitEq7Correction(
  method: string,
  controls: readonly Control[],
  termsX: TermSet,
  termsY: TermSet,
): Transform {
  const m = Math.max(termsX.size, termsY.size);
  const c = prepareCompare(method, controls, m, `eq. (7) and ${m} correction terms each in X and Y`);
  const n = c.length;
  // Eq. (7): first and last controls by S (ties: first in input order).
  let i0 = 0,
    i1 = 0;
  for (let i = 1; i < n; i++) {
    if (c.S[i]! < c.S[i0]!) i0 = i;
    if (c.S[i]! > c.S[i1]!) i1 = i;
  }
  if (i0 === i1) throw new FitError(`${method}: all controls share one S, so eq. (7) has no baseline`);
  const w0s = c.S[i0]!,
    w0t = c.t[i0]!,
    z0x = c.X[i0]!,
    z0y = c.Y[i0]!;
  const dws = c.S[i1]! - w0s,
    dwt = c.t[i1]! - w0t,
    dzx = c.X[i1]! - z0x,
    dzy = c.Y[i1]! - z0y;
  // The pair must stand apart, in the strip and on the map, by more than rounding of the set's extent.
  const pair = `${controlLabel(c, i0)} and ${controlLabel(c, i1)}`;
  if (!(Math.hypot(dws, dwt) > coincidentBelow(spreadOf(c.S, c.t)))) {
    throw new FitError(
      `${method}: ${pair}, the first and last by S, coincide in the strip (to rounding): eq. (7) has no baseline`,
    );
  }
  if (!(Math.hypot(dzx, dzy) > coincidentBelow(spreadOf(c.X, c.Y)))) {
    throw new FitError(`${method}: ${pair} coincide on the map (to rounding): eq. (7) is singular`);
  }
  const q = dws * dws + dwt * dwt;
  const A = (dzx * dws + dzy * dwt) / q,
    B = (dzy * dws - dzx * dwt) / q;
  const eq7: Affine = { S0: w0s, t0: w0t, X0: z0x, Y0: z0y, a: A, b: -B, c: B, d: A };

  // Residuals of eq. (7) at the controls, against the measured map positions.
  const f = frameOf(method, "map", c.X, c.Y);
  const inv = 1 / f.scale;
  const rx = new Float64Array(n),
    ry = new Float64Array(n);
  // Differences from the first control before anything else: exact for nearby large coordinates.
  for (let i = 0; i < n; i++) {
    const ds = c.S[i]! - w0s,
      dt = c.t[i]! - w0t;
    rx[i] = c.X[i]! - z0x - (A * ds - B * dt);
    ry[i] = c.Y[i]! - z0y - (B * ds + A * dt);
  }
  // The eq. (7) point relative to the correction's frame, without passing through large X, Y.
  const fx = (z0x - f.cx) * inv,
    fy = (z0y - f.cy) * inv;
  const design = (terms: TermSet) => {
    const d = new Float64Array(n * terms.size);
    for (let i = 0; i < n; i++) terms.row((c.X[i]! - f.cx) * inv, (c.Y[i]! - f.cy) * inv, d, i * terms.size);
    return d;
  };
  let solX: CheckedSolve, solY: CheckedSolve;
  if (termsX === termsY) {
    solX = solY = solveChecked(method, design(termsX), n, termsX.size, [rx, ry], WHY);
  } else {
    solX = solveChecked(method, design(termsX), n, termsX.size, [rx], WHY);
    solY = solveChecked(method, design(termsY), n, termsY.size, [ry], WHY);
  }
  const cx = solX.x[0]!,
    cy = termsX === termsY ? solY.x[1]! : solY.x[0]!;
  const g = new Float64Array(3);
  const forward = (S: number, t: number, w: Float64Array, jac: boolean) => {
    const ds = S - w0s,
      dt = t - w0t;
    const dX = A * ds - B * dt,
      dY = B * ds + A * dt;
    const x = fx + dX * inv,
      y = fy + dY * inv;
    termsX.evaluate(cx, 0, x, y, g, jac);
    w[0] = z0x + (dX + g[0]!);
    const gxx = g[1]! * inv,
      gxy = g[2]! * inv;
    termsY.evaluate(cy, 0, x, y, g, jac);
    w[1] = z0y + (dY + g[0]!);
    const gyx = g[1]! * inv,
      gyy = g[2]! * inv;
    // Chain rule: J = (I + grad d) [[A, -B], [B, A]].
    w[2] = (1 + gxx) * A + gxy * B;
    w[3] = -(1 + gxx) * B + gxy * A;
    w[4] = gyx * A + (1 + gyy) * B;
    w[5] = -gyx * B + (1 + gyy) * A;
  };
  const condition = Math.max(solX.condition, solY.condition);
  // One sentence, from the worse of the two solves.
  const warnings = (solX.condition >= solY.condition ? solX : solY).warnings;
  return smoothTransform({
    model: method,
    forward,
    start: eq7,
    extent: Math.sqrt(q),
    range: sRange(c),
    diagnostics: Object.freeze({
      model: method,
      k: Math.hypot(A, B),
      condition,
      warnings: Object.freeze([...warnings]),
      details: Object.freeze({
        eq7: Object.freeze({
          A,
          B,
          C1: z0x - A * w0s + B * w0t,
          C2: z0y - B * w0s - A * w0t,
          from: c.ids[i0],
          to: c.ids[i1],
        }),
        correctionX: Object.freeze(Array.from(cx)),
        correctionY: Object.freeze(Array.from(cy)),
        conditionX: solX.condition,
        conditionY: solY.condition,
        variables: "measured map positions of the controls (fit); eq. (7) position (evaluation)",
        frame: f,
      }),
    }),
  });
}
