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
 * Externally studentized residuals of the controls in a solved spline-path system: each
 * control's residual scaled by its leverage h and by the noise the other controls show,
 * z² = (r_x² / (1 - h_x) + r_y² / (1 - h_y)) / (2 σ²_(i)). NaN where the control cannot be
 * checked (leverage near 1); undefined where the fit has too little redundancy to say.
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
  return scaled.map((e) => {
    if (Number.isNaN(e)) return NaN;
    // The noise seen by the others: the residual sum less this control's deleted share.
    const s2 = Math.max(Math.max(rss - e, 0) / (dof - 2), floor);
    return s2 > 0 ? Math.sqrt(e / (2 * s2)) : Infinity;
  });
}
