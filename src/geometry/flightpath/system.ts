/**
 * The linear step of the flightpath fit, for fixed path directions: penalised least squares for
 * the path (x and y) and the offset coefficients β, given per control
 *   X_i = P_x(S_i) + t_i (fixed_i + Σ_q β_q d_q,i)   (and Y likewise)
 * and the roughness penalty μ (∫P_x''² + ∫P_y''²). Everything in normalised units. Two solvers of
 * the same problem: banded (system-banded.ts, a local basis, O(n + m)), the default, and dense
 * (system-dense.ts, the cardinal basis, O(m³)), kept as the reference the banded one is tested by.
 */
import { type BandedSystem, solveBanded } from "./system-banded";
import type { DenseSystem } from "./system-dense";

/** What both solvers' systems hold: the offsets' columns and the observations. */
export interface SystemRows {
  /** Knots. */
  readonly m: number;
  /** Offset coefficients β. */
  readonly q: number;
  readonly t: Float64Array;
  readonly X: Float64Array;
  readonly Y: Float64Array;
  /** Directions of the β columns, per control: dx[q * n + i], dy[q * n + i]. */
  readonly dx: Float64Array;
  readonly dy: Float64Array;
  /** The fixed offset per unit t, per control. */
  readonly fx: Float64Array;
  readonly fy: Float64Array;
}

export type System = BandedSystem | DenseSystem;

/** Per control, its 2 x 2 block of the hat matrix [hxx hxy; hxy hyy], and the β rows of N⁻¹ Aᵢᵀ. */
export interface HatBlocks {
  readonly hxx: Float64Array;
  readonly hxy: Float64Array;
  readonly hyy: Float64Array;
  /** [N⁻¹ a_x]_β then [N⁻¹ a_y]_β for each control: 2q numbers per control. */
  readonly beta: Float64Array;
}

/** A solved system. */
export interface Solution {
  /** [px (the path's knot values, m), py (m), β (q)]. */
  readonly u: Float64Array;
  /** Fitted minus observed, per control. */
  readonly rx: Float64Array;
  readonly ry: Float64Array;
  readonly rss: number;
  /**
   * (max / min pivot)² of the Jacobi-scaled Cholesky factor: a cheap 2-norm condition estimate
   * (the banded solver's scaled by its knots' spacing ratio squared, to mean what the dense one's does).
   */
  readonly condition: number;
  /** The β block of N⁻¹ (q x q, row-major): β's covariance per unit noise variance. */
  betaCovariance(): Float64Array;
  /** The hat matrix's 2 x 2 diagonal blocks. */
  hat(): HatBlocks;
  /** Trace of the hat matrix: the effective number of parameters. */
  edf(): number;
  /**
   * The hat matrix's two columns of control i (its x and y rows), per control j:
   * [H(jx, ix), H(jy, ix), H(jx, iy), H(jy, iy)] from 4j: one solve of the normal equations each.
   */
  hatColumns(i: number): Float64Array;
  /** log det of the penalised normal matrix (up to a constant of the basis), for restricted likelihood. */
  readonly logDet: number;
  /** The path's roughness (∫P_x''² + ∫P_y''², the penalty less its weight) at the solution. */
  readonly roughness: number;
}

/** Solve the system at smoothing weight mu; undefined when it is singular. */
export function solveSystem(sys: System, mu: number): Solution | undefined {
  return sys.kind === "banded" ? solveBanded(sys, mu) : sys.solve(sys, mu);
}
