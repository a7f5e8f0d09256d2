/** The arc refinement's inputs and its setup: what it starts from, the controls, and the quadrature on the knots. */
import { roughnessMatrix, runoutSlope, splineSecondDerivatives } from "../spline";
import { segmentIndex } from "../controls";

/** Sub-steps per knot interval for the quadrature and for the output's Hermite pieces. */
export const ARC_SUBSTEPS = 8;
/** Gauss-Legendre, 3 points on [0, 1]: exact for degree 5, and θ is nearly constant on a sub-step. */
const GL_X = [0.5 - Math.sqrt(0.15), 0.5, 0.5 + Math.sqrt(0.15)];
const GL_W = [5 / 18, 8 / 18, 5 / 18];
/** What the refinement starts from and which of κ, c it may change. */
export interface ArcStart {
  /** Knots of the heading spline (strip S), increasing. */
  readonly knots: Float64Array;
  readonly theta: Float64Array;
  readonly P0: readonly [number, number];
  readonly lambda: number;
  readonly kappa: number;
  readonly crab: number;
  readonly freeKappa: boolean;
  readonly freeCrab: boolean;
  /**
   * A crab that changes along track, where given: the beam gains slope σ t τ(θ), σ = (S - ref) / half
   * over the knots' half span (ArcSetup's half; slope in map units per unit t, as the spline path's
   * linear crab). Estimated, from `slope`.
   */
  readonly linear?: { readonly ref: number; readonly slope: number };
  /**
   * A steady wind as a fraction of the airspeed, where given: the crab then turns with the track,
   * sin c = (wx, wy) · n(θ), in place of one angle (`crab` and `freeCrab` unused). Estimated, from here.
   */
  readonly wind?: { readonly wx: number; readonly wy: number };
  /**
   * A film scale that drifts along the strip, where given: the ground per unit S is λ (1 + e σ),
   * σ = (S - mid) / half over the knots (ArcSetup's). Estimated, from this e.
   */
  readonly drift?: number;
  /** Roughness weight on θ (dimensionless, per unit knot spacing). */
  readonly smoothing: number;
}

/** The controls, strip and map. */
export interface ArcData {
  readonly S: Float64Array;
  readonly t: Float64Array;
  readonly X: Float64Array;
  readonly Y: Float64Array;
}

/** The heading's run-out u past an end knot: θ moves by θ'(end) times this, its curvature falling linearly to 0 over d (spline.ts). */
const runout = (u: number, d: number) => (d > 0 ? runoutSlope(u, d) : 0);

/**
 * The cardinal basis of the heading spline at s (m values into out): splineAt's interior form per
 * unit vector; beyond the end knots the run-out over `ends` (the lengths d0, d1 and the basis's
 * derivative at each end, `slopes`), then the heading held: the path runs straight there.
 */
function basisAt(
  knots: Float64Array,
  gammas: Float64Array[],
  ends: ArcEnds,
  s: number,
  out: Float64Array,
  o: number,
): void {
  const m = knots.length;
  const lo = knots[0]!,
    hi = knots[m - 1]!;
  if (s < lo || s > hi) {
    const below = s < lo,
      r = below ? -runout(lo - s, ends.d0) : runout(s - hi, ends.d1),
      d = ends.slopes.subarray(below ? 0 : m, below ? m : 2 * m);
    for (let q = 0; q < m; q++) out[o + q] = (q === (below ? 0 : m - 1) ? 1 : 0) + r * d[q]!;
    return;
  }
  const j = segmentIndex(knots, s);
  const x0 = knots[j]!,
    h = knots[j + 1]! - x0;
  const A = (knots[j + 1]! - s) / h,
    B = 1 - A;
  const cA = ((A * A * A - A) * h * h) / 6,
    cB = ((B * B * B - B) * h * h) / 6;
  for (let r = 0; r < m; r++) {
    const g = gammas[r]!;
    out[o + r] = (r === j ? A : 0) + (r === j + 1 ? B : 0) + (cA * g[j]! + cB * g[j + 1]!);
  }
}

/** The run-out lengths beyond the first and last knot, and the basis's derivative at each (m and m values). */
export interface ArcEnds {
  readonly d0: number;
  readonly d1: number;
  readonly slopes: Float64Array;
}

/** The ends of the heading spline on knots (cardinal second derivatives gammas), with run-outs d0, d1. */
function arcEnds(knots: Float64Array, gammas: Float64Array[], d0: number, d1: number): ArcEnds {
  const m = knots.length;
  const h0 = knots[1]! - knots[0]!,
    h1 = knots[m - 1]! - knots[m - 2]!;
  const slopes = new Float64Array(2 * m);
  for (let r = 0; r < m; r++) {
    const g = gammas[r]!;
    // splineAt's end slopes of the unit vector e_r.
    slopes[r] = ((r === 1 ? 1 : 0) - (r === 0 ? 1 : 0)) / h0 - (h0 * (2 * g[0]! + g[1]!)) / 6;
    slopes[m + r] = ((r === m - 1 ? 1 : 0) - (r === m - 2 ? 1 : 0)) / h1 + (h1 * (g[m - 2]! + 2 * g[m - 1]!)) / 6;
  }
  return { d0, d1, slopes };
}

/**
 * What a refinement on given knots and controls needs whatever the start and the roughness weight:
 * the quadrature nodes with their basis values and the roughness matrix. Built once for a grid
 * of weights (see refineArcLength's `setup`).
 */
export interface ArcSetup {
  readonly knots: Float64Array;
  readonly gammas: Float64Array[];
  readonly ends: ArcEnds;
  /** Sub-step boundaries: over the run-out before the first knot, the knot intervals, the run-out after the last. */
  readonly bounds: Float64Array;
  /** The index in bounds of the first knot, where the path's integral starts. */
  readonly first: number;
  readonly nodeB: Float64Array;
  readonly nodeW: Float64Array;
  /** σ = (s - mid) / half at each quadrature node, for a drifting film scale (ArcStart's drift). */
  readonly nodeSig: Float64Array;
  /** The knots' mid-point and half span: σ's origin and scale for the film drift; the linear crab's scale. */
  readonly mid: number;
  readonly half: number;
  readonly ctlStep: Int32Array;
  readonly ctlB: Float64Array;
  readonly partB: Float64Array;
  readonly partW: Float64Array;
  readonly partSig: Float64Array;
  /** The basis at each sub-step boundary (nb x m), for the output's Hermite pieces. */
  readonly boundB: Float64Array;
  /** The knots per unit mean spacing, and the roughness matrix on them. */
  readonly kt: Float64Array;
  readonly Kt: Float64Array;
}

/** Sub-step boundaries: ARC_SUBSTEPS a knot interval, and as many over each run-out (none where it is 0). */
function subStepBounds(knots: Float64Array, d0: number, d1: number): Float64Array {
  const m = knots.length,
    Q = ARC_SUBSTEPS;
  const out: number[] = [];
  if (d0 > 0) for (let q = 0; q < Q; q++) out.push(knots[0]! - d0 + (d0 * q) / Q);
  for (let j = 0; j < m - 1; j++)
    for (let q = 0; q < Q; q++) out.push(knots[j]! + ((knots[j + 1]! - knots[j]!) * q) / Q);
  out.push(knots[m - 1]!);
  if (d1 > 0) for (let q = 1; q <= Q; q++) out.push(knots[m - 1]! + (d1 * q) / Q);
  return Float64Array.from(out);
}

/**
 * The setup of refineArcLength for the controls `data` on heading knots `knots`, the heading's
 * run-outs `runout` long beyond the first and last knot.
 */
export function arcSetup(data: ArcData, knots: Float64Array, runout: readonly [number, number] = [0, 0]): ArcSetup {
  const m = knots.length,
    n = data.S.length;
  const K0 = knots[0]!,
    K1 = knots[m - 1]!;
  const gammas = Array.from({ length: m }, (_, r) => {
    const e = new Float64Array(m);
    e[r] = 1;
    return splineSecondDerivatives(knots, e);
  });
  const ends = arcEnds(knots, gammas, runout[0], runout[1]);
  const basis = (s: number, out: Float64Array, o: number) => basisAt(knots, gammas, ends, s, out, o);
  // Sub-step boundaries and quadrature nodes with their basis values.
  const bounds = subStepBounds(knots, runout[0], runout[1]),
    nb = bounds.length;
  const nodeB = new Float64Array((nb - 1) * 3 * m),
    nodeW = new Float64Array((nb - 1) * 3),
    nodeSig = new Float64Array((nb - 1) * 3);
  const mid = 0.5 * (K0 + K1),
    half = 0.5 * (K1 - K0);
  for (let k = 0; k < nb - 1; k++) {
    const h = bounds[k + 1]! - bounds[k]!;
    for (let g = 0; g < 3; g++) {
      const s = bounds[k]! + GL_X[g]! * h;
      basis(s, nodeB, (3 * k + g) * m);
      nodeW[3 * k + g] = GL_W[g]! * h;
      nodeSig[3 * k + g] = (s - mid) / half;
    }
  }
  // Per control: the sub-step it ends in, its partial-step nodes, and the basis at its S.
  const ctlStep = new Int32Array(n),
    ctlB = new Float64Array(n * m),
    partB = new Float64Array(n * 3 * m),
    partW = new Float64Array(n * 3),
    partSig = new Float64Array(n * 3);
  for (let i = 0; i < n; i++) {
    const S = Math.min(Math.max(data.S[i]!, bounds[0]!), bounds[nb - 1]!);
    const k = Math.min(segmentIndex(bounds, S), nb - 2);
    ctlStep[i] = k;
    basis(data.S[i]!, ctlB, i * m);
    const h = S - bounds[k]!;
    for (let g = 0; g < 3; g++) {
      const s = bounds[k]! + GL_X[g]! * h;
      basis(s, partB, (3 * i + g) * m);
      partW[3 * i + g] = GL_W[g]! * h;
      partSig[3 * i + g] = (s - mid) / half;
    }
  }
  const boundB = new Float64Array(nb * m);
  for (let k = 0; k < nb; k++) basis(bounds[k]!, boundB, k * m);
  const hMean = (K1 - K0) / (m - 1);
  const kt = Float64Array.from(knots, (x) => (x - K0) / hMean);
  const Kt = roughnessMatrix(kt);
  const first = runout[0] > 0 ? ARC_SUBSTEPS : 0;
  return {
    knots,
    gammas,
    ends,
    bounds,
    first,
    nodeB,
    nodeW,
    nodeSig,
    mid,
    half,
    ctlStep,
    ctlB,
    partB,
    partW,
    partSig,
    boundB,
    kt,
    Kt,
  };
}
