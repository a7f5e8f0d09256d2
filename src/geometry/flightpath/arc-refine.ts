import { cholesky } from "../spd";
import { roughness } from "../spline";
import { arcSetup, type ArcData, type ArcSetup, type ArcStart } from "./arc-setup";
import { crabAt, evaluate, integrate, newRefinement, thetaAt, type Refinement } from "./arc-residuals";

/**
 * The arc-length refinement of a flight path. The film is driven by ground speed, so S is
 * proportional to the distance flown: P(S) = P0 + λ ∫ (cos θ, sin θ) dS with θ(S) the track
 * heading, a cubic spline on the knots. A target lies at P(S) + κ t n(θ - c): the beam is square
 * to the aircraft's heading θ - c (c the crab angle), κ the cross-track scale. Gauss-Newton with
 * Levenberg damping on θ at the knots, P0, λ, and whichever of κ, c are free.
 */

/** Iteration cap and the relative step at which it stops. */
const MAX_ITERATIONS = 60;
const STEP_TOLERANCE = 1e-13;
/**
 * A step that leaves the cost unchanged within this fraction still counts as a descent: in the
 * flat valleys of a lightly penalised fit round-off (the misfit is ~1e-4 of positions ~100 km
 * across) hides the decrease, and refusing such steps stopped the iteration wherever rounding
 * fell: translated cases differed by up to 9e-9 of the strip (wandering7, seeds 1-60); now 6e-14.
 */
const COST_ROUNDING = 1e-9;

/** A refined path as piecewise cubics (see splineCoefficients' layout) and its offsets. */
export interface ArcFit {
  readonly knots: Float64Array;
  readonly cx: Float64Array;
  readonly cy: Float64Array;
  readonly kappa: number;
  readonly crab: number;
  /** The linear crab's slope (map units per unit t per unit σ), 0 without one. */
  readonly slope: number;
  /**
   * The steady wind (a fraction of the airspeed), where one sets the crab, with the crab it gives at
   * each control (radians); `crab` is then their mean, as the spline path reports it.
   */
  readonly wind: { readonly wx: number; readonly wy: number; readonly crabAt: Float64Array } | undefined;
  readonly rss: number;
  /** The residuals' sum of squares along the track at each control (the part the heading barely moves). */
  readonly alongRss: number;
  readonly iterations: number;
  readonly condition: number;
  /** Effective number of parameters at the solution, tr((JᵀJ + μK)⁻¹ JᵀJ), for cross-validation. */
  readonly edf: number;
  /** log det(JᵀJ + μK) at the solution, and the roughness θᵀKθ, for a marginal-likelihood choice of μ. */
  readonly logDet: number;
  readonly roughness: number;
  /** The solution's parameters, to start another refinement from (a neighbouring roughness weight). */
  readonly theta: Float64Array;
  readonly P0: readonly [number, number];
  readonly lambda: number;
  /** The film's drift e (the ground per unit S is λ (1 + e σ), ArcStart's), 0 where it was not fitted. */
  readonly drift: number;
}

const penalty = (st: Refinement) => st.start.smoothing * roughness(st.setup.kt, st.theta);

/** The damped step's normal equations: N = JᵀJ + μK and g = -(Jᵀr + μKθ). */
function normalEquations(st: Refinement): { N: Float64Array; g: Float64Array } {
  const { np, m, r, J, theta } = st,
    Kt = st.setup.Kt,
    mu = st.start.smoothing;
  const N = new Float64Array(np * np),
    g = new Float64Array(np);
  for (let row = 0; row < 2 * st.n; row++) {
    const o = row * np,
      rv = r[row]!;
    for (let a = 0; a < np; a++) {
      const ja = J[o + a]!;
      if (ja === 0) continue;
      g[a]! -= ja * rv;
      for (let b = 0; b < np; b++) N[a * np + b]! += ja * J[o + b]!;
    }
  }
  for (let a = 0; a < m; a++) {
    for (let b = 0; b < m; b++) {
      N[a * np + b]! += mu * Kt[a * m + b]!;
      g[a]! -= mu * Kt[a * m + b]! * theta[b]!;
    }
  }
  return { N, g };
}

/** Add a step to the parameters. */
function takeStep(st: Refinement, step: Float64Array): void {
  const m = st.m;
  for (let a = 0; a < m; a++) st.theta[a]! += step[a]!;
  st.P0x += step[m]!;
  st.P0y += step[m + 1]!;
  st.lambda += step[m + 2]!;
  let col = m + 3;
  if (st.freeK) st.kappa += step[col++]!;
  if (st.freeC) st.crab += step[col++]!;
  if (st.freeL) st.slope += step[col++]!;
  if (st.freeW) {
    st.wx += step[col]!;
    st.wy += step[col + 1]!;
    col += 2;
  }
  if (st.freeD) st.drift += step[col]!;
}

/** Whether every component of an accepted step is below STEP_TOLERANCE of its own scale. */
function stepIsSmall(st: Refinement, step: Float64Array): boolean {
  const { m, np, freeC, freeL, freeW, freeD, lambda, kappa } = st,
    span = st.setup.knots[m - 1]! - st.setup.knots[0]!;
  // Angles in radians (and the wind and the drift, ratios), P0 against the strip's span, λ and κ against themselves.
  const scaleOf = (a: number) =>
    a < m || (freeC && a === np - 1 - freeL - freeD) || a >= np - freeW - freeD
      ? 1
      : a <= m + 1
        ? span * Math.abs(lambda)
        : a === m + 2
          ? Math.abs(lambda)
          : Math.abs(kappa);
  return step.every((v, a) => Math.abs(v) <= STEP_TOLERANCE * scaleOf(a));
}

/**
 * One iteration: damped steps from N and g until one lowers the cost (at most 12, the damping
 * raised tenfold after each refusal). "converged" when the accepted step was small.
 */
function iterate(st: Refinement, N: Float64Array, g: Float64Array): "accepted" | "converged" | "stuck" {
  const np = st.np;
  for (let tries = 0; tries < 12; tries++) {
    const D = N.slice();
    for (let a = 0; a < np; a++) D[a * np + a]! *= 1 + st.damping;
    const f = cholesky(D, np);
    if (!f) {
      st.damping *= 10;
      continue;
    }
    st.condition = f.condition;
    const step = f.solve(g);
    const saved = { theta: st.theta.slice(), P0x: st.P0x, P0y: st.P0y, lambda: st.lambda };
    const offsets = { kappa: st.kappa, crab: st.crab, slope: st.slope, wx: st.wx, wy: st.wy, drift: st.drift };
    takeStep(st, step);
    // With its Jacobian at once: most steps are taken, and a refused one leaves N and g as they were.
    const newRss = evaluate(st, true),
      newCost = newRss + penalty(st);
    if (newCost <= st.cost * (1 + COST_ROUNDING)) {
      const small = stepIsSmall(st, step);
      st.rss = newRss;
      st.cost = newCost;
      st.damping = Math.max(st.damping / 10, 1e-12);
      return small ? "converged" : "accepted";
    }
    Object.assign(st, saved, offsets);
    st.damping *= 10;
  }
  return "stuck";
}

/**
 * Refine; undefined when a step cannot be solved (the caller keeps its own path). `setup` must be
 * arcSetup(data, start.knots), where the caller has it already.
 */
export function refineArcLength(
  data: ArcData,
  start: ArcStart,
  setup: ArcSetup = arcSetup(data, start.knots),
): ArcFit | undefined {
  const st = newRefinement(data, start, setup);
  st.rss = evaluate(st, true);
  st.cost = st.rss + penalty(st);
  for (; st.iterations < MAX_ITERATIONS; st.iterations++) {
    const { N, g } = normalEquations(st);
    const done = iterate(st, N, g);
    if (done === "converged") return output(st);
    if (done === "stuck") break;
  }
  evaluate(st, false);
  return output(st);
}

/** tr((JᵀJ + μK)⁻¹ JᵀJ) at the solution (np where the system cannot be factored); sets st.logDet. */
function effectiveParameters(st: Refinement): number {
  evaluate(st, true);
  const { np, m, J } = st,
    Kt = st.setup.Kt;
  const G = new Float64Array(np * np);
  for (let row = 0; row < 2 * st.n; row++) {
    const o = row * np;
    for (let a = 0; a < np; a++) for (let b = 0; b < np; b++) G[a * np + b]! += J[o + a]! * J[o + b]!;
  }
  const N = G.slice();
  for (let a = 0; a < m; a++) for (let b = 0; b < m; b++) N[a * np + b]! += st.start.smoothing * Kt[a * m + b]!;
  const f = cholesky(N, np);
  if (!f) return np;
  st.logDet = f.logDet;
  const inv = f.inverse();
  let tr = 0;
  for (let a = 0; a < np; a++) for (let b = 0; b < np; b++) tr += inv[a * np + b]! * G[b * np + a]!;
  return tr;
}

/** The refined path as Hermite cubics between the bounds, from the exact P and P' = λ (1 + e σ) (cos θ, sin θ) at each. */
function pathCubics(st: Refinement): { cx: Float64Array; cy: Float64Array } {
  integrate(st, false);
  const { m, nb, P0x, P0y, cumX, cumY } = st,
    { bounds, boundB, mid, half } = st.setup;
  // The ground per unit S at a bound (beyond the knots the drift runs on, as in the integral).
  const speedAt = (k: number) => st.lambda * (st.freeD ? 1 + (st.drift * (bounds[k]! - mid)) / half : 1);
  const lambda = st.lambda;
  const cx = new Float64Array(4 * (nb + 1)),
    cy = new Float64Array(4 * (nb + 1));
  const dirAt = (k: number) => thetaAt(st, boundB, k * m);
  const px = (k: number) => P0x + lambda * cumX[k]!,
    py = (k: number) => P0y + lambda * cumY[k]!;
  for (let k = 0; k < nb - 1; k++) {
    const h = bounds[k + 1]! - bounds[k]!;
    const ta = dirAt(k),
      tb = dirAt(k + 1);
    const fill = (c: Float64Array, p0: number, p1: number, d0: number, d1: number) => {
      const slope = (p1 - p0) / h;
      c[4 * (k + 1)] = p0;
      c[4 * (k + 1) + 1] = d0;
      c[4 * (k + 1) + 2] = (3 * slope - 2 * d0 - d1) / h;
      c[4 * (k + 1) + 3] = (d0 + d1 - 2 * slope) / (h * h);
    };
    const va = speedAt(k),
      vb = speedAt(k + 1);
    fill(cx, px(k), px(k + 1), va * Math.cos(ta), vb * Math.cos(tb));
    fill(cy, py(k), py(k + 1), va * Math.sin(ta), vb * Math.sin(tb));
  }
  const t0 = dirAt(0),
    t1 = dirAt(nb - 1),
    v0 = speedAt(0),
    v1 = speedAt(nb - 1);
  cx[0] = px(0);
  cx[1] = v0 * Math.cos(t0);
  cy[0] = py(0);
  cy[1] = v0 * Math.sin(t0);
  cx[4 * nb] = px(nb - 1);
  cx[4 * nb + 1] = v1 * Math.cos(t1);
  cy[4 * nb] = py(nb - 1);
  cy[4 * nb + 1] = v1 * Math.sin(t1);
  return { cx, cy };
}

/** Σ (r_i · τ(θ_i))² over the controls, at the last evaluation. */
function alongSum(st: Refinement): number {
  let sum = 0;
  for (let i = 0; i < st.n; i++) {
    const th = thetaAt(st, st.setup.ctlB, i * st.m);
    sum += (st.r[2 * i]! * Math.cos(th) + st.r[2 * i + 1]! * Math.sin(th)) ** 2;
  }
  return sum;
}

/** A wind's crab at each control. */
function windCrabs(st: Refinement): Float64Array {
  const beam = new Float64Array(4),
    out = new Float64Array(st.n);
  for (let i = 0; i < st.n; i++) {
    crabAt(st, thetaAt(st, st.setup.ctlB, i * st.m), beam);
    out[i] = beam[0]!;
  }
  return out;
}

function output(st: Refinement): ArcFit {
  const { cx, cy } = pathCubics(st);
  const edf = effectiveParameters(st);
  const wind = st.freeW ? { wx: st.wx, wy: st.wy, crabAt: windCrabs(st) } : undefined;
  return {
    knots: st.setup.bounds,
    cx,
    cy,
    kappa: st.kappa,
    crab: wind ? wind.crabAt.reduce((a, b) => a + b, 0) / st.n : st.crab,
    slope: st.slope,
    wind,
    rss: st.rss,
    alongRss: alongSum(st),
    iterations: st.iterations,
    condition: st.condition,
    edf,
    logDet: st.logDet,
    roughness: penalty(st) / st.start.smoothing,
    theta: st.theta.slice(),
    P0: [st.P0x, st.P0y],
    lambda: st.lambda,
    drift: st.drift,
  };
}
