import type { Solution } from "./system";

/** det(I - H_ii) below which a control's deletion is not computed: the fit follows that control alone. */
const MIN_DELETION_DET = 1e-9;

/** Each control's deletion from a linear fit: its leave-one-out error and the offsets β without it. */
export interface Deletions {
  /** Fitted without control i, minus control i's observation (normalised units); NaN where undefined. */
  readonly ex: Float64Array;
  readonly ey: Float64Array;
  /** β fitted without control i: beta[q * i + k]. */
  readonly beta: Float64Array;
}

/**
 * For a fixed design (knots, smoothing weight and path directions held), deleting control i's two
 * rows from the penalised least squares changes its residual e_i (fitted minus observed) to
 * (I - H_ii)⁻¹ e_i and β by S⁻¹ (g - Zᵀφ) (I - H_ii)⁻¹ e_i, with H_ii its 2 x 2 hat block
 * (Sherman-Morrison-Woodbury on the two rows): exact, and O(n) for all controls together. Not
 * the fit's leave-one-out, which moves the directions and knots too (docs/performance.md: how far
 * it is from the refits); kept for that measurement and as the linear step's own deletion.
 */
export function deletions(sol: Solution, q: number): Deletions {
  const h = sol.hat(),
    n = sol.rx.length;
  const ex = new Float64Array(n),
    ey = new Float64Array(n),
    beta = new Float64Array(q * n);
  for (let i = 0; i < n; i++) {
    const a = 1 - h.hxx[i]!,
      b = -h.hxy[i]!,
      d = 1 - h.hyy[i]!;
    const det = a * d - b * b;
    if (!(det > MIN_DELETION_DET)) {
      ex[i] = ey[i] = NaN;
      for (let k = 0; k < q; k++) beta[q * i + k] = NaN;
      continue;
    }
    const rx = sol.rx[i]!,
      ry = sol.ry[i]!;
    const vx = (d * rx - b * ry) / det,
      vy = (a * ry - b * rx) / det;
    ex[i] = vx;
    ey[i] = vy;
    const o = 2 * q * i;
    for (let k = 0; k < q; k++)
      beta[q * i + k] = sol.u[sol.u.length - q + k]! + h.beta[o + k]! * vx + h.beta[o + q + k]! * vy;
  }
  return { ex, ey, beta };
}
