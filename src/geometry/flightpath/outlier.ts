import type { Solution, System } from "./system";

/** Leverage above which a control cannot be checked: the fit follows it whatever it says. */
const MAX_LEVERAGE = 1 - 1e-6;
/**
 * The least noise the others may show, as a fraction of the controls' extent on the map: below it
 * the residuals are rounding (exact controls), and a control's rounding is no blunder. Without it
 * exact crabbed straight flights raised "Infinity times the scatter" in 6 of 25 headings.
 */
const ROUNDING_SCATTER = 1e-9;
/**
 * Up to this many controls the others' residual sum without a control is computed exactly for the
 * smoother (two solves a control); above it as for a projection, rss less the control's deleted share,
 * which a smoother that nearly follows a control can take below zero (docs/flightpath-choices.md).
 */
const EXACT_DELETION_MAX = 200;

/**
 * Externally studentized residuals of the controls in a solved spline-path system: each
 * control's residual scaled by its leverage h and by the noise the other controls show without it,
 * z² = (r_x² / (1 - h_x) + r_y² / (1 - h_y)) / (2 σ²_(i)), σ²_(i) their residual sum over the
 * effective redundancy less 2. NaN where the control cannot be checked (leverage near 1);
 * undefined where the fit has too little redundancy to say.
 */
export function studentizedResiduals(sys: System, sol: Solution): Float64Array | undefined {
  const { X, Y } = sys;
  const n = X.length,
    { hxx, hyy } = sol.hat(),
    { rx, ry, rss } = sol;
  const scaled = new Float64Array(n);
  let trace = 0;
  for (let i = 0; i < n; i++) {
    const hx = hxx[i]!,
      hy = hyy[i]!;
    trace += hx + hy;
    scaled[i] = Math.max(hx, hy) < MAX_LEVERAGE ? rx[i]! ** 2 / (1 - hx) + ry[i]! ** 2 / (1 - hy) : NaN;
  }
  const dof = 2 * n - trace;
  if (!(dof > 3)) return undefined;
  const extent = Math.hypot(Math.max(...X) - Math.min(...X), Math.max(...Y) - Math.min(...Y));
  const floor = (ROUNDING_SCATTER * extent) ** 2;
  const exact = n <= EXACT_DELETION_MAX;
  return scaled.map((e, i) => {
    if (Number.isNaN(e)) return NaN;
    // The noise seen by the others once this control is left out.
    const others = exact ? deletedRss(sol, i) : rss - e;
    const s2 = Math.max(Math.max(others, 0) / (dof - 2), floor);
    return s2 > 0 ? Math.sqrt(e / (2 * s2)) : Infinity;
  });
}

/**
 * The residual sum of the other controls once control i is left out, exactly for a linear smoother at
 * its weight: its leave-one-out residual d = (I - H_ii)⁻¹ r_i moves each other residual by H_ji d.
 */
function deletedRss(sol: Solution, i: number): number {
  const { rx, ry } = sol,
    { hxx, hxy, hyy } = sol.hat();
  const cols = sol.hatColumns(i),
    n = rx.length;
  // (I - H_ii) = [1 - hxx, -hxy; -hxy, 1 - hyy], inverted.
  const a = 1 - hxx[i]!,
    b = -hxy[i]!,
    c = 1 - hyy[i]!,
    det = a * c - b * b;
  const dx = (c * rx[i]! - b * ry[i]!) / det,
    dy = (a * ry[i]! - b * rx[i]!) / det;
  let sum = 0;
  for (let j = 0; j < n; j++) {
    if (j === i) continue;
    const ex = rx[j]! + cols[4 * j]! * dx + cols[4 * j + 2]! * dy,
      ey = ry[j]! + cols[4 * j + 1]! * dx + cols[4 * j + 3]! * dy;
    sum += ex * ex + ey * ey;
  }
  return sum;
}
