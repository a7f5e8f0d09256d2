/**
 * The fit's final form: the spline path, or the arc path where "auto" finds it better, with the
 * diagnostics (k, crab or wind, residual and leave-one-out error per control, warnings).
 */
import type { Control, Diagnostics, Transform } from "../types";
import { arcFromSpline, arcLinear, type ArcSeed } from "./arc";
import { type ControlFits, controlFits, LOO_MAX_CONTROLS, looRms, type Refit, type RefitPlan } from "./leave-one-out";
import { flightpathTransform, piecewiseCubicTransform } from "./map";
import { nearLine } from "./offsets";
import { refitSplineWithout } from "./refit-spline";
import { cautionsOf, detailsOf, residualChecks, warningsOf } from "./report";
import type { FlightpathDiagnostics, FlightpathOptions, Fitted } from "./types";
import { uncertainty } from "./uncertainty";

/**
 * "auto" takes the arc path unless its leave-one-out RMS exceeds the spline's by more than this
 * factor: the guard only catches a flight the arc cannot follow (docs/flightpath-choices.md).
 */
export const ARC_LOO_ADVANTAGE = 1.5;
/** "auto" weighs the arc path only up to this many controls: each costs two leave-one-out sweeps. */
export const ARC_AUTO_MAX_CONTROLS = 30;
/** The arc path needs its crab within this (radians) of the spline's, and its k within this fraction. */
const ARC_MAX_CRAB_SHIFT = (2 * Math.PI) / 180;
const ARC_MAX_K_SHIFT = 0.05;

/** The arc path as arcFromSpline gives it, with its roughness weight and knot subdivision. */
type ArcFitted = NonNullable<ReturnType<typeof arcFromSpline>>;

/** The spline path's knot values in map units. */
function splineValues(f: Fitted) {
  const { sol, L, cx, cy, ux, uy, m } = f;
  return {
    px: Float64Array.from(sol.u.subarray(0, m), (v, j) => L * (ux * v - uy * sol.u[m + j]!) + cx),
    py: Float64Array.from(sol.u.subarray(m, 2 * m), (v, j) => L * (uy * sol.u[j]! + ux * v) + cy),
  };
}

/** The arc path seeded from the spline, where it may be taken. */
function arcCandidate(f: Fitted, options: FlightpathOptions, seed: ArcSeed, loo: boolean): ArcFitted | undefined {
  const want = options.path ?? "auto";
  const tried = want === "arc" || (want === "auto" && loo && f.n <= ARC_AUTO_MAX_CONTROLS);
  if (!tried) return undefined;
  return arcFromSpline(
    options.arcDrift ? { ...seed, drift: true } : seed,
    options.arcSmoothing,
    options.arcKnotSubdivision,
    options.arcLineNoise,
  );
}

/**
 * The arc path keeps its place unless its leave-one-out error is clearly larger, or its k and
 * crab stray from the spline's (where it cannot follow the flight its crab runs off first).
 */
function takesArc(want: FlightpathOptions["path"], arcFit: ArcFitted, k: number, crab: number, rms: RmsPair): boolean {
  if (want === "arc") return true;
  const plausible =
    Math.abs(arcFit.crab - crab) <= ARC_MAX_CRAB_SHIFT && Math.abs(arcFit.kappa / k - 1) <= ARC_MAX_K_SHIFT;
  return plausible && rms.arc <= ARC_LOO_ADVANTAGE * rms.spline;
}

type RmsPair = { spline: number; arc: number };

/** The warm-started spline refits (refit-spline.ts), by the caller's control index. */
function leanRefit(f: Fitted, options: FlightpathOptions) {
  const sorted = new Map(f.c.source.map((src, j) => [src, j]));
  const refitOptions = { ...options, smoothing: f.mu, skipLeaveOneOut: true, path: "spline" as const };
  return (i: number) => {
    const r = sorted.get(i);
    return r === undefined ? undefined : refitSplineWithout(f, r, refitOptions);
  };
}

/** `refit` fits again, for the leave-one-out errors. */
export function finish(
  controls: readonly Control[],
  options: FlightpathOptions,
  f: Fitted,
  refit: Refit,
): Transform<FlightpathDiagnostics> {
  const { knots, sol, n, mode } = f;
  const range = [knots[0]!, knots[knots.length - 1]!] as const;
  const { px, py } = splineValues(f);
  const k = Math.hypot(f.a, f.b),
    crab = f.wind ? meanOf(f.wind.crabAt) : Math.atan2(f.b, f.a);
  // The candidates' diagnostics: only their toMap is asked for, by the leave-one-out.
  const candidate: Diagnostics<"flightpath"> = {
    model: "flightpath",
    k,
    condition: sol.condition,
    warnings: [],
    details: {},
  };
  const windOut = f.wind && { wx: f.wind.wx, wy: f.wind.wy };
  const spline = flightpathTransform(knots, px, py, f.a, f.b, candidate, windOut, f.linear);
  const loo = !options.skipLeaveOneOut && n <= LOO_MAX_CONTROLS;
  const free = mode === "both" || mode === "linear";
  const { S, t, X, Y } = f.c;
  const arcSeed: ArcSeed = {
    knots,
    px,
    py,
    k,
    crab,
    freeK: free || mode === "k" || mode === "wind",
    freeCrab: free || mode === "crab",
    linear: f.linear,
    nearLine: nearLine(f.c, knots),
    wind: windOut,
    S,
    t,
    X,
    Y,
  };
  const arcFit = arcCandidate(f, options, arcSeed, loo);
  const arcLin = arcFit && arcLinear(arcSeed, arcFit);
  const arc = arcFit && arcTransform(arcFit, arcFit.kappa, arcFit.crab, candidate, arcLin, range);
  const plan: RefitPlan = {
    controls,
    options,
    refit,
    enabled: loo,
    smoothing: f.mu,
    arcSmoothing: arcFit?.smoothing,
    arcLineNoise: arcFit?.lineNoise,
    arcKnotSubdivision: arcFit?.subdivision,
    splineRefit: f.sys.kind === "banded" ? leanRefit(f, options) : undefined,
  };
  const splineFits = controlFits(spline, "spline", plan);
  const arcFits = arc ? controlFits(arc, "arc", plan) : undefined;
  const rmsOf = (fits: ControlFits) => looRms(controls, fits.list, f.c.S[0]!, f.c.S[n - 1]!);
  const rms = { spline: rmsOf(splineFits), arc: arcFits ? rmsOf(arcFits) : NaN };
  const useArc = arcFit !== undefined && arcFits !== undefined && takesArc(options.path, arcFit, k, crab, rms);
  const chosen = useArc ? arcFits : splineFits;
  const sd = uncertainty(f, useArc, chosen, controls.filter((c) => c.enabled !== false).length);
  const kOut = useArc ? arcFit.kappa : k;
  const crabOut = useArc ? arcFit.crab : crab;
  const condition = useArc ? arcFit.condition : sol.condition;
  const z = residualChecks(f);
  const settled = {
    useArc,
    k: kOut,
    crab: crabOut,
    linear: useArc ? arcLin : f.linear,
    wind: useArc ? arcFit.wind : f.wind,
    looRms: rms,
    arcDrift: useArc && options.arcDrift ? arcFit.drift : undefined,
    arcSmoothing: useArc ? arcFit.smoothing : undefined,
    arcLineWeight: useArc ? arcFit.lineWeight : undefined,
    arcLineNoise: useArc ? arcFit.lineNoise : undefined,
    sd,
    checked: z !== undefined,
    controls: chosen.list,
  };
  const cautions = Object.freeze(cautionsOf(f, options, settled, controls));
  const details = detailsOf(f, options, settled, cautions);
  const warnings = Object.freeze(warningsOf(f, cautions, condition, z));
  const diagnostics: FlightpathDiagnostics = Object.freeze({
    model: "flightpath",
    k: kOut,
    condition,
    warnings,
    details,
  });
  if (!useArc) return flightpathTransform(knots, px, py, f.a, f.b, diagnostics, windOut, f.linear);
  return arcTransform(arcFit, kOut, crabOut, diagnostics, arcLin, range);
}

const meanOf = (v: Float64Array) => v.reduce((x, y) => x + y, 0) / v.length;

/** The arc path's transform: its beam k at one crab angle, or k with its wind's crab (which turns with the track). */
function arcTransform<D extends Diagnostics<"flightpath">>(
  arcFit: ArcFitted,
  k: number,
  crab: number,
  diagnostics: D,
  linear: ReturnType<typeof arcLinear>,
  range: readonly [number, number],
) {
  const w = arcFit.wind;
  const a = w ? k : k * Math.cos(crab),
    b = w ? 0 : k * Math.sin(crab);
  return piecewiseCubicTransform(arcFit.knots, arcFit.cx, arcFit.cy, a, b, diagnostics, w, linear, range);
}
