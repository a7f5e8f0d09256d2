/**
 * The arc path's candidates for "auto": held to one film scale, or with the film's scale drifting
 * (arcDrift), each scored by its own leave-one-out refits, and which of the two is kept.
 */
import type { Control, Diagnostics } from "../types";
import { arcFromSpline, arcLinear, type ArcSeed } from "./arc";
import { type ControlFits, controlFits, looRms, type RefitPlan } from "./leave-one-out";
import { piecewiseCubicTransform } from "./map";
import type { FlightpathDetails, FlightpathOptions, Fitted } from "./types";
import { jackknifeSd } from "./uncertainty";

/** "auto" weighs the arc path only up to this many controls: each costs two leave-one-out sweeps. */
export const ARC_AUTO_MAX_CONTROLS = 30;
/**
 * "auto" lets the arc path's film scale drift (arcDrift) only where that takes the arc's
 * leave-one-out RMS below this fraction of the arc's held to one scale: the linear crab's rule
 * (LINEAR_CRAB_LOO_ADVANTAGE), one more parameter weighed the same way (docs/flightpath-choices.md).
 */
export const DRIFT_LOO_ADVANTAGE = 0.8;
/** ... and only from this many enabled controls: with fewer, the leave-one-out of one more parameter tells nothing. */
export const DRIFT_MIN_CONTROLS = 6;
/**
 * ... and only where the drift e is at least this many of its jackknife standard deviations (over
 * the same refits) from 0: the leave-one-out RMS alone took a drift on a sixth of the wandering
 * flights and on noisy strips, where e is 1e-5 or noise (docs/flightpath-choices.md, "Film drift").
 */
export const DRIFT_MIN_Z = 4;

/** The arc path as arcFromSpline gives it, with its roughness weight and knot subdivision. */
export type ArcFitted = NonNullable<ReturnType<typeof arcFromSpline>>;

/** An arc candidate with its linear crab and per-control figures (leave-one-out by refits held to its choices). */
export interface ScoredArc {
  readonly fit: ArcFitted;
  readonly lin: ReturnType<typeof arcLinear>;
  readonly fits: ControlFits;
  readonly rms: number;
  /** Whether its film's scale drifts. */
  readonly drift: boolean;
}

/** What finish hands the choice: the spline fit, its seed for the arc, and how to refit. */
export interface ArcInputs {
  readonly f: Fitted;
  readonly controls: readonly Control[];
  readonly options: FlightpathOptions;
  readonly seed: ArcSeed;
  readonly plan: RefitPlan;
  /** The candidates' diagnostics: only their toMap is asked for, by the leave-one-out. */
  readonly candidate: Diagnostics<"flightpath">;
  readonly range: readonly [number, number];
}

/** The arc path seeded from the spline, where it may be taken; its film's scale drifting with `drift`. */
function arcCandidate(a: ArcInputs, drift: boolean): ArcFitted | undefined {
  const { f, options, seed, plan } = a;
  const want = options.path ?? "auto";
  const tried = want === "arc" || (want === "auto" && plan.enabled && f.n <= ARC_AUTO_MAX_CONTROLS);
  if (!tried) return undefined;
  return arcFromSpline(
    drift ? { ...seed, drift: true } : seed,
    options.arcSmoothing,
    options.arcKnotSubdivision,
    options.arcLineNoise,
  );
}

/** The leave-one-out RMS of a candidate's figures (looRms over the controls' S span). */
export const rmsOver = (a: ArcInputs, fits: ControlFits) =>
  looRms(a.controls, fits.list, a.f.c.S[0]!, a.f.c.S[a.f.n - 1]!);

/** An arc candidate fitted and scored, its refits held to its weight, subdivision and drift. */
function scored(a: ArcInputs, drift: boolean): ScoredArc | undefined {
  const fit = arcCandidate(a, drift);
  if (!fit) return undefined;
  const lin = arcLinear(a.seed, fit);
  const plan: RefitPlan = {
    ...a.plan,
    options: drift && !a.options.arcDrift ? { ...a.options, arcDrift: true } : a.options,
    arcSmoothing: fit.smoothing,
    arcLineNoise: fit.lineNoise,
    arcKnotSubdivision: fit.subdivision,
  };
  const fits = controlFits(arcTransform(fit, fit.kappa, fit.crab, a.candidate, lin, a.range), "arc", plan);
  return { fit, lin, fits, rms: rmsOver(a, fits), drift };
}

const enabledCount = (a: ArcInputs) => a.controls.filter((c) => c.enabled !== false).length;

/** Whether "auto" weighs a drifting film: neither asked for nor refused, and enough controls to tell. */
function weighsDrift(a: ArcInputs): boolean {
  const path = a.options.path ?? "auto";
  return a.options.arcDrift === undefined && path === "auto" && a.plan.enabled && enabledCount(a) >= DRIFT_MIN_CONTROLS;
}

/**
 * The drift's size in jackknife standard deviations over the drifting arc's refits; NaN unless every
 * enabled control's refit gave one (a refit that failed, or fell back to the spline, gives none).
 */
function driftZ(a: ArcInputs, drifting: ScoredArc): number {
  const e = drifting.fits.drift;
  if (e.length !== enabledCount(a)) return NaN;
  return Math.abs(drifting.fit.drift) / jackknifeSd(e);
}

/**
 * The arc candidate "auto" weighs against the spline: held to one scale (or drifting, where asked),
 * or, where it weighs the drift, the drifting arc if its leave-one-out RMS is clearly smaller and
 * its e clearly not 0; with what was weighed. Undefined where no arc path is tried or it fails.
 */
export function bestArc(a: ArcInputs): { best: ScoredArc | undefined; driftChoice: FlightpathDetails["driftChoice"] } {
  const held = scored(a, a.options.arcDrift === true);
  const drifting = held && weighsDrift(a) ? scored(a, true) : undefined;
  if (!held || !drifting) return { best: held, driftChoice: undefined };
  const z = driftZ(a, drifting);
  const useDrift = drifting.rms < DRIFT_LOO_ADVANTAGE * held.rms && z >= DRIFT_MIN_Z;
  const driftChoice = Object.freeze({
    chosen: useDrift ? ("drift" as const) : ("held" as const),
    looRms: Object.freeze({ held: held.rms, drift: drifting.rms }),
    drift: drifting.fit.drift,
    z,
  });
  return { best: useDrift ? drifting : held, driftChoice };
}

/** The arc path's transform: its beam k at one crab angle, or k with its wind's crab (which turns with the track). */
export function arcTransform<D extends Diagnostics<"flightpath">>(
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
