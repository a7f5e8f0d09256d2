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
  const { m, q, W, t, X, Y, dx, dy, fx, fy } = sys;
  const n = t.length,
    d = sol.factor.n;
  const inv = sol.factor.inverse();
  const rows = new Float64Array(2 * d);
  const quad = (o: number) => {
    let v = 0;
    for (let a = 0; a < d; a++) {
      const ra = rows[o + a]!;
      if (ra === 0) continue;
      for (let b = 0; b < d; b++) v += ra * inv[a * d + b]! * rows[o + b]!;
    }
    return v;
  };
  const scaled = new Float64Array(n),
    lev = new Float64Array(n);
  let rss = 0,
    trace = 0;
  for (let i = 0; i < n; i++) {
    rows.fill(0);
    let px = 0,
      py = 0,
      ox = t[i]! * fx[i]!,
      oy = t[i]! * fy[i]!;
    for (let r = 0; r < m; r++) {
      const w = W[i * m + r]!;
      rows[r] = w;
      rows[d + m + r] = w;
      px += w * sol.u[r]!;
      py += w * sol.u[m + r]!;
    }
    for (let a = 0; a < q; a++) {
      rows[2 * m + a] = t[i]! * dx[a * n + i]!;
      rows[d + 2 * m + a] = t[i]! * dy[a * n + i]!;
      ox += sol.u[2 * m + a]! * rows[2 * m + a]!;
      oy += sol.u[2 * m + a]! * rows[d + 2 * m + a]!;
    }
    const hx = quad(0),
      hy = quad(d);
    const rx = px + ox - X[i]!,
      ry = py + oy - Y[i]!;
    rss += rx * rx + ry * ry;
    trace += hx + hy;
    lev[i] = Math.max(hx, hy);
    scaled[i] = lev[i]! < MAX_LEVERAGE ? (rx * rx) / (1 - hx) + (ry * ry) / (1 - hy) : NaN;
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
