/** flightpath's options, per-control results and details, shared by the fit's steps. */
import type { Caution } from "../cautions";
import type { PreparedControls } from "../controls";
import type { Diagnostics, FitOptions } from "../types";
import type { LinearCrab } from "./map";
import type { Solution, System } from "./system";
import type { denseSystem } from "./system-dense";

/** A dense reference solver: system-dense.ts's denseSystem. */
export type DenseSolver = typeof denseSystem;

/** flightpath's options. */
export interface FlightpathOptions extends FitOptions {
  /** Fix the smoothing weight instead of choosing it by cross-validation. */
  readonly smoothing?: number;
  /**
   * The path model: "spline" (cubic splines in map X and Y), "arc" (the heading as a spline and
   * S as distance flown), or "auto" (default): the arc unless its leave-one-out error is clearly
   * larger (ARC_LOO_ADVANTAGE) or its k and crab stray from the spline's.
   * Without leave-one-out refits, "auto" means "spline".
   */
  readonly path?: "auto" | "spline" | "arc";
  /**
   * The crab: "constant", "wind" (a steady wind, so the crab turns with the track, where the
   * controls' levers allow: MIN_LEVERS), "linear" (a crab that changes steadily along track, linear
   * in S, where the levers also spread along it: LINEAR_CRAB_MIN_SPREAD), or "auto" (default): a wind
   * where a first fit's path turns by WIND_MIN_TURN; else linear where the controls constrain it and
   * its leave-one-out error beats the constant crab's (LINEAR_CRAB_LOO_ADVANTAGE); else constant.
   * Without leave-one-out refits, "auto" never takes the linear crab.
   */
  readonly crabModel?: "auto" | "constant" | "wind" | "linear";
  /**
   * Let the arc path's film scale drift along the strip (the ground per unit S linear in S): true,
   * always; false, never; unset (the default), "auto" weighs it from DRIFT_MIN_CONTROLS controls and
   * takes it where its leave-one-out error is clearly smaller (DRIFT_LOO_ADVANTAGE), and path "arc"
   * holds one scale. docs/flightpath-choices.md, "Film drift".
   */
  readonly arcDrift?: boolean;
  /** Fix the arc path's heading roughness weight instead of choosing it by restricted likelihood. */
  readonly arcSmoothing?: number;
  /**
   * With arcSmoothing: the picking noise (σ², t's units squared) against which the controls' t are
   * drawn to their mean (the full fit's arcLineNoise, for its refits and quick fits; each works its
   * weight out from its own t). Without it (the default) they are taken as picked.
   */
  readonly arcLineNoise?: number;
  /**
   * Fix the arc path's heading knots per control interval (default ARC_KNOT_SUBDIVISION, or
   * ARC_KNOT_SUBDIVISION_LINEAR_CRAB with a linear crab): the leave-one-out refits take the full fit's.
   */
  readonly arcKnotSubdivision?: number;
  /** Skip the leave-one-out refits (used by the refits themselves). */
  readonly skipLeaveOneOut?: boolean;
  /**
   * The spline path's linear solver: "banded" (default: a local basis, O(controls)) or
   * system-dense.ts's denseSystem (the cardinal basis, O(knots³), with leave-one-out by full
   * refits): the reference the banded one is tested against, passed in by the tests and the bench
   * so that the app's first load does without it.
   */
  readonly solver?: "banded" | DenseSolver;
}

/** Per-control figures of a flightpath fit, in the caller's order. */
export interface FlightpathControlFit {
  readonly id: string;
  readonly enabled: boolean;
  /** Distance from the control's map position to where the fit puts it (map units). */
  readonly residual: number;
  /** The same with the control left out of the fit; NaN where it could not be refitted. */
  readonly leaveOneOut: number;
}

/** Where k or the crab came from: fitted to the controls, given by the caller, or assumed (k = 1, no crab). */
export type EstimateSource = "estimated" | "assumed" | "given";

/** What the standard deviations of k and the crab come from (NaN with "none"). */
export type SdFrom = "covariance" | "jackknife" | "none";

/** The details of a flightpath fit (report.ts builds them; fit.ts adds `crabChoice`). */
export interface FlightpathDetails {
  /** The path model taken. */
  readonly path: "spline" | "arc";
  /** Leave-one-out RMS of each path model (NaN for one not tried, Infinity where a refit failed). */
  readonly looRms: { readonly spline: number; readonly arc: number };
  /**
   * Where the arc path was taken with its film's scale drifting (arcDrift, or "auto" weighing it):
   * the drift e (the ground per unit S is λ (1 + e σ), σ from -1 to 1 over the knots).
   */
  readonly arcDrift: number | undefined;
  /**
   * Where "auto" weighed a drifting film against one scale (DRIFT_LOO_ADVANTAGE, DRIFT_MIN_Z): which
   * arc it took, the two arcs' leave-one-out RMS (looRms.arc is the one taken), and the drifting
   * arc's e with its size in jackknife standard deviations over the same refits.
   */
  readonly driftChoice?: {
    readonly chosen: "drift" | "held";
    readonly looRms: { readonly held: number; readonly drift: number };
    readonly drift: number;
    readonly z: number;
  };
  /** k (map units per strip unit) with its standard deviation. */
  readonly k: { readonly value: number; readonly sd: number; readonly sdFrom: SdFrom; readonly source: EstimateSource };
  /** The crab angle (track minus heading; the mean along the strip with a wind) with its standard deviation. */
  readonly crab: {
    readonly radians: number;
    readonly degrees: number;
    readonly sdDegrees: number;
    readonly source: EstimateSource;
  };
  /** How the crab varies: one angle, a steady wind's (turning with the track), or linear in S. */
  readonly crabModel: "constant" | "wind" | "linear";
  /** The linear crab at the first and last knot (degrees). */
  readonly linearCrab: { readonly degreesAtEnds: readonly number[] } | undefined;
  /** The steady wind: its speed as a fraction of the airspeed, where it blows toward, and the crab's range (degrees). */
  readonly wind:
    { readonly ratio: number; readonly towardDegrees: number; readonly crabDegrees: readonly number[] } | undefined;
  /** Whether the controls had the redundancy to check each against the others. */
  readonly checked: boolean;
  /** The spline path's smoothing weight. */
  readonly smoothing: number;
  /** The arc path's heading roughness weight, where the arc path was taken. */
  readonly arcSmoothing: number | undefined;
  /**
   * Where the arc path was taken, the fraction of their offset from their mean the controls' t kept
   * in its fit: under 1 where they all lie near the line and show picking noise (arc.ts, lineWeightOf).
   */
  readonly arcLineWeight: number | undefined;
  /** The picking noise (σ², t's units squared) the t were drawn to their mean against, where they were. */
  readonly arcLineNoise: number | undefined;
  /** How many knots the spline path has. */
  readonly knots: number;
  /** Observations less unknowns of the spline system. */
  readonly redundancy: number;
  readonly controls: readonly FlightpathControlFit[];
  /** The warnings a front end can act on, by kind (see cautions.ts). */
  readonly cautions: readonly Caution[];
  /** Where "auto" weighed a crab linear in S against a constant one: which it took, and their leave-one-out RMS. */
  readonly crabChoice?: {
    readonly chosen: "linear" | "constant";
    readonly looRms: { readonly constant: number; readonly linear: number };
  };
}

/** What a flightpath fit says of itself. */
export type FlightpathDiagnostics = Diagnostics<"flightpath", FlightpathDetails>;

/** How the beam offset is parameterised: which of k and the crab are free, and the crab's form. */
export type Mode = "both" | "k" | "crab" | "fixed" | "wind" | "linear";

/** A solved spline-path fit, in normalised units, handed to finish. */
export interface Fitted {
  c: PreparedControls;
  knots: Float64Array;
  sys: System;
  sol: Solution;
  mu: number;
  a: number;
  b: number;
  L: number;
  cx: number;
  cy: number;
  /** The normalised frame's x axis on the map. */
  ux: number;
  uy: number;
  mode: Mode;
  n: number;
  m: number;
  wind: { wx: number; wy: number; crabAt: Float64Array } | undefined;
  /** The track direction at each control (radians), where the directions settled. */
  theta: Float64Array;
  /** The crab linear in S, as the beam's b: b + slope (S - ref) (map units). */
  linear?: LinearCrab | undefined;
}
