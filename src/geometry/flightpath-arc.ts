import { type ArcFit, refineArcLength } from "./arc-refine";
import { segmentIndex } from "./controls";
import { splineAt, splineSecondDerivatives } from "./spline";

/** Heading knots per interval between the knots of the spline path. */
export const ARC_KNOT_SUBDIVISION = 2;
/** Roughness weight on the heading (per unit knot spacing): small, it only steadies free knots. */
export const ARC_SMOOTHING = 1e-3;

/** The spline path a refinement starts from, and what the refinement may change. */
export interface ArcSeed {
  readonly knots: Float64Array;
  readonly px: Float64Array;
  readonly py: Float64Array;
  readonly k: number;
  readonly crab: number;
  readonly freeK: boolean;
  readonly freeCrab: boolean;
  readonly S: Float64Array;
  readonly t: Float64Array;
  readonly X: Float64Array;
  readonly Y: Float64Array;
}

/**
 * The arc-length path seeded from a spline path: heading knots at the spline's knots and between
 * them, headings, start point and speed read off the spline. Undefined when it does not converge.
 */
export function arcFromSpline(seed: ArcSeed): ArcFit | undefined {
  const { knots, px, py } = seed;
  const m = knots.length;
  const hk: number[] = [];
  for (let j = 0; j < m - 1; j++) {
    for (let i = 0; i < ARC_KNOT_SUBDIVISION; i++) hk.push(knots[j]! + ((knots[j + 1]! - knots[j]!) * i) / ARC_KNOT_SUBDIVISION);
  }
  hk.push(knots[m - 1]!);
  const gx = splineSecondDerivatives(knots, px), gy = splineSecondDerivatives(knots, py);
  const out = new Float64Array(2);
  const theta = new Float64Array(hk.length);
  let speed = 0;
  hk.forEach((s, i) => {
    const j = Math.min(segmentIndex(knots, s), m - 2);
    splineAt(knots, px, gx, j, s, out, 0);
    const vx = out[1]!;
    splineAt(knots, py, gy, j, s, out, 0);
    let th = Math.atan2(out[1]!, vx);
    // Unwrapped, so a U-turn's heading runs on through ±π.
    if (i > 0) th += 2 * Math.PI * Math.round((theta[i - 1]! - th) / (2 * Math.PI));
    theta[i] = th;
    speed += Math.hypot(vx, out[1]!) / hk.length;
  });
  return refineArcLength(
    { S: seed.S, t: seed.t, X: seed.X, Y: seed.Y },
    {
      knots: Float64Array.from(hk), theta, P0: [px[0]!, py[0]!], lambda: speed,
      kappa: seed.k, crab: seed.crab, freeKappa: seed.freeK, freeCrab: seed.freeCrab, smoothing: ARC_SMOOTHING,
    },
  );
}
