import { FitError } from "../types";
import { ILL_CONDITIONED } from "./constants";
import { type LeastSquares, lstsq } from "./linalg";

/** A checked solve: the solution and the plain sentences a person should read. */
export interface CheckedSolve extends LeastSquares {
  readonly warnings: readonly string[];
  /** As many equations as parameters (and full rank): the solution meets every equation, so the fit passes through every control. */
  readonly exact: boolean;
}

/** Format a condition number for a message. */
export const fmtCond = (c: number) => (Number.isFinite(c) ? c.toPrecision(2) : "infinite");

/**
 * Solve the design (row-major m x n, built on centred and isotropically scaled inputs) for
 * each right-hand side. Refuses, naming the method, when there are fewer equations than
 * parameters or the design is rank-deficient (`why` says what that means for this method);
 * warns when the condition number exceeds `threshold`.
 */
export function solveChecked(
  method: string,
  design: Float64Array,
  m: number,
  n: number,
  rhs: readonly Float64Array[],
  why: string,
  threshold = ILL_CONDITIONED,
): CheckedSolve {
  if (m < n) throw new FitError(`${method}: ${n} parameters but only ${m} equations: the system is singular`);
  const r = lstsq(design, m, n, rhs);
  if (r.rank < n) {
    throw new FitError(
      `${method}: the system is singular (rank ${r.rank} of ${n}, condition ${fmtCond(r.condition)}): ${why}`,
    );
  }
  const warnings =
    r.condition > threshold
      ? [
          `${method}: the fit is ill-conditioned (condition ${fmtCond(r.condition)} > ${fmtCond(threshold)}): ` +
            `small errors in the controls can move the result far, above all away from the controls`,
        ]
      : [];
  return { ...r, warnings, exact: m === n };
}
