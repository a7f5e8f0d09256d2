/** The stated uncertainty of k and the crab: from the fit's covariance, or the jackknife over the leave-one-out refits. */
import type { Fitted, SdFrom } from "./types";
import type { ControlFits } from "./leave-one-out";

/** The jackknife needs a refit without each enabled control, and at least this many of them. */
const JACKKNIFE_MIN = 4;

/** Standard deviations of k (map units per strip unit) and the crab (radians); NaN where not known. */
export interface Uncertainty {
  readonly kSd: number;
  readonly crabSd: number;
  readonly sdFrom: SdFrom;
}

/**
 * From the residual variance and the spline system's covariance (the penalised one's, whose noise
 * is the residuals over the effective redundancy, where the smoothing decides), where the fit has
 * redundancy to spare and its k and crab are the system's own unknowns (one crab angle, k or crab free).
 */
export function covarianceSd(f: Fitted): { kSd: number; crabSd: number } {
  const { sol, L, m, n, mode } = f;
  // Where the roughness, not the count, decides (a knot at every control): its effective parameters.
  const counted = 2 * n - 2 * m - f.sys.q,
    dof = counted > 0 ? counted : 2 * n - sol.edf();
  if (mode === "fixed" || mode === "wind" || mode === "linear" || !(dof > 0)) return { kSd: NaN, crabSd: NaN };
  const q = f.sys.q,
    cov = sol.betaCovariance();
  const sigma2 = sol.rss / dof;
  const at = (r: number, c: number) => cov[r * q + c]! * sigma2;
  if (mode === "k") return { kSd: Math.sqrt(at(0, 0)) * L, crabSd: NaN };
  if (mode === "crab") return { kSd: NaN, crabSd: Math.sqrt(at(0, 0)) / (Math.hypot(f.a, f.b) / L) };
  const A = f.a / L,
    B = f.b / L,
    kk = Math.hypot(A, B);
  const vaa = at(0, 0),
    vbb = at(1, 1),
    vab = at(0, 1);
  return {
    kSd: Math.sqrt((A * A * vaa + 2 * A * B * vab + B * B * vbb) / (kk * kk)) * L,
    crabSd: Math.sqrt((B * B * vaa - 2 * A * B * vab + A * A * vbb) / kk ** 4),
  };
}

/**
 * The covariance's figures, or where it does not apply (a wind or linear crab, or the arc path,
 * whose parameters are not the spline system's) the jackknife over the refits of the chosen path:
 * sd² = (n-1)/n Σ (θ_i - mean)², when every enabled control was refitted.
 */
export function uncertainty(f: Fitted, useArc: boolean, jack: ControlFits, enabled: number): Uncertainty {
  const { kSd, crabSd } = covarianceSd(f);
  const sdFrom = Number.isFinite(kSd) || Number.isFinite(crabSd) ? "covariance" : "none";
  const jackknife =
    (useArc || sdFrom === "none") && f.mode !== "fixed" && jack.k.length >= JACKKNIFE_MIN && jack.k.length === enabled;
  if (!jackknife) return { kSd, crabSd, sdFrom };
  return {
    kSd: f.mode === "crab" ? NaN : jackknifeSd(jack.k),
    crabSd: f.mode === "k" ? NaN : jackknifeSd(jack.crab),
    sdFrom: "jackknife",
  };
}

/** The jackknife's standard deviation of an estimate from its leave-one-out values (NaN for none). */
export function jackknifeSd(v: readonly number[]): number {
  const mean = v.reduce((a, b) => a + b, 0) / v.length;
  return Math.sqrt(((v.length - 1) / v.length) * v.reduce((a, x) => a + (x - mean) ** 2, 0));
}
