import { prepareControls, segmentIndex } from "../controls";
import { finish, LOO_MAX_CONTROLS } from "./finish";
import { type Solution, type System, solveSystem } from "./system";
import { roughnessMatrix, splineAt, splineSecondDerivatives } from "../spline";
import { type Control, FitError, type Transform } from "../types";
import type { FlightpathOptions, Mode } from "./types";

/** Estimate k and crab only when the controls' t spans this fraction of their S range. */
export const ESTIMATE_T_SPREAD = 0.05;
/** Smoothing weights tried by generalised cross-validation (dimensionless, per unit knot spacing). */
export const SMOOTHING_GRID = [1e-6, 1e-5, 1e-4, 1e-3, 1e-2, 1e-1, 1, 10] as const;
/** Controls within this fraction of the farthest |t| count as on the flight line and carry knots. */
export const LINE_BAND = 0.2;
/** Knots nearer than this fraction of the S span are merged. */
export const KNOT_GAP_REL = 1e-9;
/** The smallest S span between knots that the fit accepts. */
const MIN_SPAN = 1e-100;
/** Cross-validate the smoothing only up to this many knots: the hat trace costs O(knots^3). */
export const GCV_MAX_KNOTS = 100;
/** Fixed-point iterations on the path directions; they converge in a handful. */
const MAX_DIRECTION_ITERATIONS = 30;
const DIRECTION_TOLERANCE = 1e-14;
/** Turn of the flight line (radians) from which a steady wind, not one crab angle, is estimated. */
export const WIND_MIN_TURN = (20 * Math.PI) / 180;
/** ... and the controls off the flight line it then needs. */
const WIND_MIN_OFF_LINE = 3;
/** A crab linear in S needs this many controls off the flight line ... */
export const LINEAR_CRAB_MIN_OFF_LINE = 3;
/** ... spread along track over this fraction of the knots' S span. */
export const LINEAR_CRAB_MIN_SPREAD = 0.5;
/**
 * "auto" takes the crab linear in S only when its leave-one-out RMS is below this fraction of the
 * constant crab's. Measured on the realistic 5 + 4 strip at two headings (development seeds
 * 3001-3060), exact-target RMS, one crab angle / always linear / chosen: crab 1 -> 6 deg over the
 * flight 0.311 / 0.243 / 0.286 km; steady 3.4 deg 0.231 / 0.242 / 0.232 (linear in 3 of 120).
 * At 0.95 the drifting strips gained more (0.264) and the steady ones lost more (0.230 against
 * 0.224 on seeds 3031-3060, 12 false picks in 60): with 9 controls leave-one-out is a noisy judge.
 */
export const LINEAR_CRAB_LOO_ADVANTAGE = 0.8;

/**
 * The default model: a smooth flight path P(S) (natural cubic splines, penalised least squares
 * with the weight chosen by generalised cross-validation), and the beam square to the heading,
 * so that a target lies at P(S) + k t (cos c n + sin c τ) with c the crab angle. k and c are
 * estimated when the controls spread across the swath, else taken as given (k = 1, c = 0).
 * Heading-invariant: any flight direction, U-turns included.
 */
export function fitFlightpath(controls: readonly Control[], options: FlightpathOptions = {}): Transform {
  if (options.k !== undefined && !(Number.isFinite(options.k) && options.k > 0)) {
    throw new FitError(`k must be a positive number, got ${options.k}`);
  }
  const c = prepareControls(controls, 2, false);
  const n = c.length;
  // Knots at the S of the controls near the flight line: controls far across the swath then
  // inform the path in least squares instead of each pinning a noisy knot of its own.
  const tFar = Math.max(...c.t.map(Math.abs));
  const isLine = (i: number) => Math.abs(c.t[i]!) <= LINE_BAND * tFar;
  let knotList = [...new Set(Array.from(c.S).filter((_, i) => isLine(i)))];
  if (knotList.length < 2) knotList = [...new Set(c.S)];
  knotList.sort((x, y) => x - y);
  // Knots closer than this share one: a near-zero interval would make the spline's cubic blow up.
  const minGap = KNOT_GAP_REL * (knotList[knotList.length - 1]! - knotList[0]!);
  knotList = knotList.filter((x, i) => i === 0 || x - knotList[i - 1]! > minGap);
  // A span this small is no strip, and its cubic coefficients (1/h^2) would overflow.
  if (!(knotList[knotList.length - 1]! - knotList[0]! > MIN_SPAN)) knotList = knotList.slice(0, 1);
  const m = knotList.length;
  if (m < 2) throw new FitError(`flightpath needs controls at two or more different S; all ${n} are at S = ${c.S[0]}`);
  const knots = Float64Array.from(knotList);
  const spanS = knots[m - 1]! - knots[0]!;
  const tMin = Math.min(...c.t),
    tMax = Math.max(...c.t);
  const spread = tMax - tMin >= ESTIMATE_T_SPREAD * spanS;
  let mode: Mode = spread
    ? options.k === undefined
      ? options.crab === undefined
        ? "both"
        : "k"
      : options.crab === undefined
        ? "crab"
        : "fixed"
    : "fixed";
  // A turning flight in a steady wind crabs by an angle that turns with it: sin c = (W/V) · n(θ).
  // Estimated as a wind when the line controls turn enough and enough controls lie off the line.
  const crabModel = options.crabModel ?? "auto";
  if (
    mode === "both" &&
    (crabModel === "auto" || crabModel === "wind") &&
    lineTurn(c, isLine) >= WIND_MIN_TURN &&
    n - c.t.filter((_, i) => isLine(i)).length >= WIND_MIN_OFF_LINE
  ) {
    mode = "wind";
  }
  // A crab that changes along track (a crosswind that strengthens or veers): its slope is seen
  // only by controls off the line, and only if they spread along track.
  const offS = Array.from(c.S).filter((_, i) => !isLine(i));
  const linearConstrained =
    offS.length >= LINEAR_CRAB_MIN_OFF_LINE && Math.max(...offS) - Math.min(...offS) >= LINEAR_CRAB_MIN_SPREAD * spanS;
  if (mode === "both" && crabModel === "linear" && linearConstrained) mode = "linear";
  if (
    mode === "both" &&
    crabModel === "auto" &&
    linearConstrained &&
    !options.skipLeaveOneOut &&
    n <= LOO_MAX_CONTROLS
  ) {
    return chooseCrab(controls, options);
  }
  const k0 = options.k ?? 1,
    c0 = options.crab ?? 0;

  // Normalise: map about its centroid in units of its extent; S in units of the mean knot spacing.
  let cx = 0,
    cy = 0;
  for (let i = 0; i < n; i++) {
    cx += c.X[i]!;
    cy += c.Y[i]!;
  }
  cx /= n;
  cy /= n;
  let L = 0;
  for (let i = 0; i < n; i++) L = Math.max(L, Math.hypot(c.X[i]! - cx, c.Y[i]! - cy));
  const hS = spanS / (m - 1);
  const xs = knots.map((s) => (s - knots[0]!) / hS);
  const q = mode === "wind" || mode === "linear" ? 3 : mode === "both" ? 2 : mode === "fixed" ? 0 : 1;
  // The linear crab's along-track coordinate: -1 to 1 over the knots.
  const sMid = 0.5 * (knots[0]! + knots[m - 1]!),
    sHalf = 0.5 * spanS;
  const sigma = Float64Array.from(c.S, (v) => (v - sMid) / sHalf);
  let bSlope = 0;
  // Per control, the crab of the wind model at its current direction.
  const crabAt = new Float64Array(n);
  let wx = 0,
    wy = 0;
  const sys: System = {
    m,
    q,
    W: basisWeights(
      xs,
      Float64Array.from(c.S, (v) => (v - knots[0]!) / hS),
    ),
    t: c.t,
    X: c.X.map((v) => (v - cx) / L),
    Y: c.Y.map((v) => (v - cy) / L),
    dx: new Float64Array(q * n),
    dy: new Float64Array(q * n),
    fx: new Float64Array(n),
    fy: new Float64Array(n),
    K: roughnessMatrix(xs),
  };
  // Offsets in normalised map units per unit t.
  let a = (k0 * Math.cos(c0)) / L,
    b = (k0 * Math.sin(c0)) / L;
  const theta = new Float64Array(n);
  const scratch = new Float64Array(2);
  const sNorm = Float64Array.from(c.S, (v) => (v - knots[0]!) / hS);
  const directionsFrom = (px: Float64Array, py: Float64Array): number => {
    const gx = splineSecondDerivatives(xs, px),
      gy = splineSecondDerivatives(xs, py);
    let change = 0;
    for (let i = 0; i < n; i++) {
      const j = segmentIndex(xs, sNorm[i]!);
      splineAt(xs, px, gx, j, sNorm[i]!, scratch, 0);
      const vx = scratch[1]!;
      splineAt(xs, py, gy, j, sNorm[i]!, scratch, 0);
      const th = Math.atan2(scratch[1]!, vx);
      change = Math.max(change, Math.abs(Math.atan2(Math.sin(th - theta[i]!), Math.cos(th - theta[i]!))));
      theta[i] = th;
    }
    return change;
  };
  /** Starting path values: the mean map position of the controls at each knot, else the nearest. */
  const knotMeans = (v: Float64Array) =>
    knots.map((k) => {
      let best = Infinity,
        sum = 0,
        count = 0;
      for (let i = 0; i < n; i++) best = Math.min(best, Math.abs(c.S[i]! - k));
      for (let i = 0; i < n; i++)
        if (Math.abs(c.S[i]! - k) === best) {
          sum += v[i]!;
          count++;
        }
      return sum / count;
    });
  directionsFrom(knotMeans(sys.X), knotMeans(sys.Y));
  // Prime the directions with k and crab held at their starting values: left free from the
  // raw positions, controls far off the line can pull the iteration to a spurious crab.
  const primed: System = {
    ...sys,
    q: 0,
    dx: new Float64Array(0),
    dy: new Float64Array(0),
    fx: new Float64Array(n),
    fy: new Float64Array(n),
  };
  for (let it = 0; it < MAX_DIRECTION_ITERATIONS; it++) {
    for (let i = 0; i < n; i++) {
      const tx = Math.cos(theta[i]!),
        ty = Math.sin(theta[i]!);
      primed.fx[i] = -a * ty + b * tx;
      primed.fy[i] = a * tx + b * ty;
    }
    const s0 = solveSystem(primed, options.smoothing ?? SMOOTHING_GRID[0], false);
    if (!s0 || directionsFrom(s0.u.subarray(0, m), s0.u.subarray(m, 2 * m)) < DIRECTION_TOLERANCE) break;
  }

  const setDirections = () => {
    for (let i = 0; i < n; i++) {
      const tx = Math.cos(theta[i]!),
        ty = Math.sin(theta[i]!);
      const nx = -ty,
        ny = tx;
      if (mode === "wind") {
        const cc = Math.cos(crabAt[i]!);
        sys.dx[i] = cc * nx;
        sys.dy[i] = cc * ny;
        sys.dx[n + i] = -ty * tx;
        sys.dy[n + i] = -ty * ty;
        sys.dx[2 * n + i] = tx * tx;
        sys.dy[2 * n + i] = tx * ty;
      } else if (mode === "both" || mode === "linear") {
        sys.dx[i] = nx;
        sys.dy[i] = ny;
        sys.dx[n + i] = tx;
        sys.dy[n + i] = ty;
        if (mode === "linear") {
          sys.dx[2 * n + i] = sigma[i]! * tx;
          sys.dy[2 * n + i] = sigma[i]! * ty;
        }
      } else if (mode === "k") {
        sys.dx[i] = Math.cos(c0) * nx + Math.sin(c0) * tx;
        sys.dy[i] = Math.cos(c0) * ny + Math.sin(c0) * ty;
      } else if (mode === "crab") {
        sys.dx[i] = tx;
        sys.dy[i] = ty;
        sys.fx[i] = a * nx;
        sys.fy[i] = a * ny;
      } else {
        sys.fx[i] = a * nx + b * tx;
        sys.fy[i] = a * ny + b * ty;
      }
    }
  };
  const readOffsets = (u: Float64Array) => {
    if (mode === "wind") {
      a = u[2 * m]!;
      b = 0;
      wx = u[2 * m + 1]! / a;
      wy = u[2 * m + 2]! / a;
      for (let i = 0; i < n; i++) {
        const sc = -wx * Math.sin(theta[i]!) + wy * Math.cos(theta[i]!);
        crabAt[i] = Math.asin(Math.min(1, Math.max(-1, sc)));
      }
    } else if (mode === "both") {
      a = u[2 * m]!;
      b = u[2 * m + 1]!;
    } else if (mode === "linear") {
      a = u[2 * m]!;
      b = u[2 * m + 1]!;
      bSlope = u[2 * m + 2]!;
    } else if (mode === "k") {
      a = u[2 * m]! * Math.cos(c0);
      b = u[2 * m]! * Math.sin(c0);
    } else if (mode === "crab") {
      b = u[2 * m]!;
      const kk = k0 / L;
      a = Math.sqrt(Math.max(kk * kk - b * b, 0));
    }
  };
  const iterate = (mu: number): Solution | undefined => {
    let sol: Solution | undefined;
    for (let it = 0; it < MAX_DIRECTION_ITERATIONS; it++) {
      setDirections();
      sol = solveSystem(sys, mu, false);
      if (!sol) return undefined;
      readOffsets(sol.u);
      if (directionsFrom(sol.u.subarray(0, m), sol.u.subarray(m, 2 * m)) < DIRECTION_TOLERANCE) break;
    }
    return sol;
  };

  let mu = options.smoothing ?? SMOOTHING_GRID[0];
  let sol = iterate(mu);
  if (!sol && mode === "wind") return fitFlightpath(controls, { ...options, crabModel: "constant" });
  if (!sol) {
    throw new FitError(
      mode === "fixed"
        ? "flightpath: the controls do not determine a path (singular system)"
        : "flightpath: the controls do not determine k and the crab angle; give k (--k) or spread controls across the swath",
    );
  }
  // Exact interpolation unless the controls over-determine the path (several at one S, or more
  // than the offsets need): then generalised cross-validation picks the smoothing. With fewer than
  // that, GCV and leave-one-out choices were measured to be erratic (docs/accuracy.md).
  const redundancy = 2 * n - 2 * m - q;
  if (options.smoothing === undefined && redundancy > 0 && m <= GCV_MAX_KNOTS) {
    setDirections();
    let best: { mu: number; score: number } | undefined;
    for (const w of SMOOTHING_GRID) {
      const s = solveSystem(sys, w, true);
      const dof = 2 * n - (s?.edf ?? 2 * n);
      if (!s || !(dof > 0)) continue;
      const score = (2 * n * s.rss) / (dof * dof);
      if (best === undefined || score < best.score * (1 - 1e-9)) best = { mu: w, score };
    }
    if (best && best.mu !== mu) {
      mu = best.mu;
      sol = iterate(mu) ?? sol;
    }
  }
  return finish(
    controls,
    { ...options, crabModel: mode === "wind" ? "wind" : mode === "linear" ? "linear" : "constant" },
    {
      c,
      knots,
      sys,
      sol,
      mu,
      a: a * L,
      b: b * L,
      L,
      cx,
      cy,
      mode,
      n,
      m,
      wind: mode === "wind" ? { wx, wy, crabAt } : undefined,
      linear: mode === "linear" ? { ref: sMid, slope: (bSlope * L) / sHalf } : undefined,
    },
    fitFlightpath,
  );
}

/**
 * "auto" where a crab linear in S is constrained: both fits, each with its leave-one-out errors,
 * and the linear crab only where those are clearly smaller. The diagnostics say which, and why.
 */
function chooseCrab(controls: readonly Control[], options: FlightpathOptions): Transform {
  const constant = fitFlightpath(controls, { ...options, crabModel: "constant" });
  let linear: Transform | undefined;
  try {
    linear = fitFlightpath(controls, { ...options, crabModel: "linear" });
  } catch {
    linear = undefined;
  }
  const looOf = (f: Transform | undefined) => {
    const d = f?.diagnostics.details as { path: "spline" | "arc"; looRms: { spline: number; arc: number } } | undefined;
    return d ? d.looRms[d.path] : NaN;
  };
  const looRms = { constant: looOf(constant), linear: looOf(linear) };
  const useLinear = linear !== undefined && looRms.linear < LINEAR_CRAB_LOO_ADVANTAGE * looRms.constant;
  const f = useLinear ? linear! : constant;
  const details = Object.freeze({
    ...f.diagnostics.details,
    crabChoice: Object.freeze({ chosen: useLinear ? "linear" : "constant", looRms }),
  });
  return Object.freeze({ ...f, diagnostics: Object.freeze({ ...f.diagnostics, details }) });
}

/** The n x m cardinal basis of the spline on knots xs, evaluated at each s. */
function basisWeights(xs: Float64Array, s: Float64Array): Float64Array {
  const m = xs.length,
    n = s.length;
  const W = new Float64Array(n * m),
    e = new Float64Array(m),
    out = new Float64Array(2);
  for (let j = 0; j < m; j++) {
    e.fill(0);
    e[j] = 1;
    const g = splineSecondDerivatives(xs, e);
    for (let i = 0; i < n; i++) {
      splineAt(xs, e, g, segmentIndex(xs, s[i]!), s[i]!, out, 0);
      W[i * m + j] = out[0]!;
    }
  }
  return W;
}

/** The turn of the flight line seen by the line controls: the range of their chords' directions. */
function lineTurn(c: ReturnType<typeof prepareControls>, isLine: (i: number) => boolean): number {
  const idx = Array.from({ length: c.length }, (_, i) => i).filter(isLine);
  let prev = NaN,
    lo = Infinity,
    hi = -Infinity;
  for (let j = 1; j < idx.length; j++) {
    const a = idx[j - 1]!,
      b = idx[j]!;
    if (c.S[b] === c.S[a]) continue;
    let th = Math.atan2(c.Y[b]! - c.Y[a]!, c.X[b]! - c.X[a]!);
    if (!Number.isNaN(prev)) th += 2 * Math.PI * Math.round((prev - th) / (2 * Math.PI));
    prev = th;
    lo = Math.min(lo, th);
    hi = Math.max(hi, th);
  }
  return hi > lo ? hi - lo : 0;
}
