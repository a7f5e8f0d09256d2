/**
 * The fit's final form: the spline path, or the arc path where "auto" finds it better, with the
 * diagnostics (k, crab or wind, residual and leave-one-out error per control, warnings).
 */
import type { Control, Diagnostics, Transform } from "../types";
import { arcUnpenalised, type ArcSeed } from "./arc";
import { type ArcFitted, type ArcInputs, arcTransform, bestArc, rmsOver } from "./arc-choice";
import { controlFits, LOO_MAX_CONTROLS, type Refit, type RefitPlan } from "./leave-one-out";
import { flightpathTransform } from "./map";
import { nearLine } from "./offsets";
import { refitSplineWithout } from "./refit-spline";
import { cautionsOf, detailsOf, interpolationOf, residualChecks, warningsOf } from "./report";
import { UNPENALISED_PATH } from "./smoothing";
import type { FlightpathDiagnostics, FlightpathOptions, Fitted } from "./types";
import { uncertainty } from "./uncertainty";

/**
 * "auto" takes the arc path unless its leave-one-out RMS exceeds the spline's by more than this
 * factor: the guard only catches a flight the arc cannot follow (docs/flightpath-choices.md).
 */
export const ARC_LOO_ADVANTAGE = 1.5;
/** The arc path needs its crab within this (radians) of the spline's, and its k within this fraction. */
const ARC_MAX_CRAB_SHIFT = (2 * Math.PI) / 180;
const ARC_MAX_K_SHIFT = 0.05;

/** The spline path's knot values in map units. */
function splineValues(f: Fitted) {
  const { sol, L, cx, cy, ux, uy, m } = f;
  return {
    px: Float64Array.from(sol.u.subarray(0, m), (v, j) => L * (ux * v - uy * sol.u[m + j]!) + cx),
    py: Float64Array.from(sol.u.subarray(m, 2 * m), (v, j) => L * (uy * sol.u[j]! + ux * v) + cy),
  };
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

/** The arc path's start: the spline path's knots and values, k and the crab, what of them is free, the controls. */
function arcSeedOf(
  f: Fitted,
  px: Float64Array,
  py: Float64Array,
  k: number,
  crab: number,
  wind: ArcSeed["wind"],
): ArcSeed {
  const { mode, knots } = f;
  const free = mode === "both" || mode === "linear";
  const { S, t, X, Y } = f.c;
  return {
    knots,
    px,
    py,
    k,
    crab,
    freeK: free || mode === "k" || mode === "wind",
    freeCrab: free || mode === "crab",
    linear: f.linear,
    nearLine: nearLine(f.c, knots),
    wind,
    S,
    t,
    X,
    Y,
  };
}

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
  const { knots, sol, n } = f;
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
  const arcSeed = arcSeedOf(f, px, py, k, crab, windOut);
  const plan: RefitPlan = {
    controls,
    options,
    refit,
    enabled: loo,
    smoothing: f.mu,
    arcSmoothing: undefined,
    arcLineNoise: undefined,
    arcKnotSubdivision: undefined,
    splineRefit: f.sys.kind === "banded" ? leanRefit(f, options) : undefined,
  };
  const arcs: ArcInputs = { f, controls, options, seed: arcSeed, plan, candidate, range };
  const splineFits = controlFits(spline, "spline", plan);
  const { best, driftChoice } = bestArc(arcs);
  const arcFit = best?.fit,
    arcLin = best?.lin,
    arcFits = best?.fits;
  const rms = { spline: rmsOver(arcs, splineFits), arc: best ? best.rms : NaN };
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
    arcDrift: useArc && best!.drift ? arcFit.drift : undefined,
    driftChoice,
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
  const unpenalised = useArc
    ? arcUnpenalised(best!.drift ? { ...arcSeed, drift: true } : arcSeed)
    : UNPENALISED_PATH + f.sys.q;
  const interpolates = interpolationOf(f, useArc ? arcFit.smoothing : undefined, unpenalised, chosen.list);
  const diagnostics: FlightpathDiagnostics = Object.freeze({
    model: "flightpath",
    k: kOut,
    condition,
    warnings,
    ...(interpolates ? { interpolates } : {}),
    details,
  });
  if (!useArc) return flightpathTransform(knots, px, py, f.a, f.b, diagnostics, windOut, f.linear);
  return arcTransform(arcFit, kOut, crabOut, diagnostics, arcLin, range);
}

const meanOf = (v: Float64Array) => v.reduce((x, y) => x + y, 0) / v.length;
