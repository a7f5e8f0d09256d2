/** What a flightpath fit says of itself: its warnings and its details. */
import { farLeaveOneOut, looseEstimates, mirroredFilm, scaleMismatch, sig, type Caution } from "../cautions";
import type { PreparedControls } from "../controls";
import type { Control, Interpolation } from "../types";
import { ARC_SMOOTHING_GRID } from "./arc";
import { SMOOTHING_GRID } from "./smoothing";
import type { LinearCrab } from "./map";
import { studentizedResiduals } from "./outlier";
import type { FlightpathControlFit, FlightpathDetails, FlightpathOptions, Fitted } from "./types";
import type { Uncertainty } from "./uncertainty";

/**
 * A studentized residual above this marks a control that disagrees with the rest: no false alarm
 * in 80 clean 5 + 4 strips, a 5 km blunder found in 71 (docs/flightpath-choices.md).
 */
export const DISAGREEMENT_Z = 4;
/** Condition number above which the fit warns. */
const ILL_CONDITIONED = 1e10;

/** Every control near the line: k and the crab are held, at 1 and 0 or the crab given (which these controls cannot check). */
function notConstrained(options: FlightpathOptions): string {
  if (options.crab === undefined)
    return "k and the crab angle are not constrained: every control lies near one line along the flight. Using k = 1 and no crab; add controls far off the flight line to estimate them, or give the crab from the flight's log.";
  return `k is not constrained: every control lies near one line along the flight. Using k = 1 and the crab as given, ${sig((options.crab * 180) / Math.PI, 3)}°, which these controls cannot check (check its sign: + when the track runs left of the heading); add controls far off the flight line to estimate k.`;
}

/** The control that disagrees most with the rest, where one does (z above DISAGREEMENT_Z). */
function disagreement(c: PreparedControls, z: Float64Array | undefined): string | undefined {
  if (!z) return undefined;
  let worst = -1;
  z.forEach((v, i) => {
    if (v > (worst < 0 ? -Infinity : z[worst]!)) worst = i;
  });
  if (!(worst >= 0 && z[worst]! > DISAGREEMENT_Z)) return undefined;
  return `control ${c.ids[worst]} disagrees with the rest: its residual is ${z[worst]!.toFixed(1)} times the scatter the other controls show`;
}

/** The cautions a front end can act on: k and the crab not constrained, or too loose; a far leave-one-out; k against the units. */
export function cautionsOf(f: Fitted, options: FlightpathOptions, s: Settled, controls: readonly Control[]): Caution[] {
  const out: Caution[] = [];
  const assumed = f.mode === "fixed" && options.k === undefined;
  if (assumed)
    out.push({
      kind: "not-constrained",
      text: notConstrained(options),
      ...(options.crab !== undefined ? { given: ["crab"] as const } : {}),
    });
  const kFree = f.mode === "both" || f.mode === "k" || f.mode === "wind" || f.mode === "linear";
  const crabFree = f.mode === "both" || f.mode === "crab" || f.mode === "wind" || f.mode === "linear";
  out.push(
    ...looseEstimates({
      k: s.k,
      kSd: s.sd.kSd,
      kEstimated: kFree,
      crabDegrees: deg(s.crab),
      crabSdDegrees: deg(s.sd.crabSd),
      crabEstimated: crabFree,
    }),
  );
  const far = farLeaveOneOut(
    controls,
    s.controls.map((c) => c.leaveOneOut),
  );
  if (far) out.push(far);
  const mismatch = assumed ? scaleMismatch(controls, s.k) : undefined;
  if (mismatch) out.push(mismatch);
  // One crab angle turned past a right angle is a mirror the fit took in; a wind's crab cannot turn so far.
  const mirrored = mirroredFilm(controls, crabFree && f.mode !== "wind" ? s.crab : undefined);
  if (mirrored) out.unshift(mirrored);
  return out;
}

/**
 * The warnings, in the order a person needs them: the cautions (k and the crab not constrained
 * or too loose, a far leave-one-out, k against the units), the fit ill-conditioned (the
 * condition of the path given), a control that disagrees.
 */
export function warningsOf(f: Fitted, cautions: readonly Caution[], condition: number, z: Float64Array | undefined) {
  const warnings = cautions.map((c) => c.text);
  if (condition > ILL_CONDITIONED) {
    warnings.push(
      `the fit is ill-conditioned (condition number ${condition.toExponential(1)}): small errors in the controls can move the result far`,
    );
  }
  const disagrees = disagreement(f.c, z);
  if (disagrees) warnings.push(disagrees);
  return warnings;
}

/**
 * A residual below this fraction of the controls' extent is rounding's, not the fit's: 1e-9 of a
 * 130 km strip is 0.1 mm, far below any pick.
 */
const ROUNDING_RESIDUAL = 1e-9;
/**
 * ... and below this one the arc path's, at the lightest weight of its grid (ARC_SMOOTHING_GRID):
 * there its heading knots (three a control interval) outnumber the coordinates and the weight holds
 * them by almost nothing. Measured by a review on 7 noisy controls on three lines (t = -15, 0, 15):
 * residuals 2e-9 to 6e-9 of the extent where the true errors were 0.03-0.11 km.
 */
const ARC_LIGHT_RESIDUAL = 1e-7;

/**
 * Whether the fit passes through every control by construction (Diagnostics.interpolates), with as
 * many free parameters as the controls have coordinates (2n): the spline path with a knot at every
 * control, k and the crab held and the lightest smoothing weight, where chooseSmoothing leaves it
 * ("exact interpolation": 2n unknowns for 2n coordinates); or a path whose parameters its roughness
 * leaves free (`unpenalised`: the spline's lines and offsets, the arc's) number 2n or more, where the
 * residuals bear it out (two of those parameters can move the path alike, as a steady wind's along a
 * straight track does its speed). Residuals that are merely small, from a smoothed fit, are not this.
 */
export function interpolationOf(
  f: Fitted,
  arcSmoothing: number | undefined,
  unpenalised: number,
  controls: readonly FlightpathControlFit[],
): Interpolation | undefined {
  const n = f.n,
    useArc = arcSmoothing !== undefined;
  const exact = !useArc && f.sys.q === 0 && f.m === n && f.mu <= SMOOTHING_GRID[0];
  const span = (v: Float64Array) => Math.max(...v) - Math.min(...v);
  const extent = Math.max(span(f.c.X), span(f.c.Y));
  const within = (r: number) => controls.every((c) => !c.enabled || c.residual <= r * extent);
  const reached = unpenalised >= 2 * n && within(ROUNDING_RESIDUAL);
  const lightArc = useArc && arcSmoothing <= ARC_SMOOTHING_GRID[0]! && within(ARC_LIGHT_RESIDUAL);
  if (!exact && !reached && !lightArc) return undefined;
  return n === 2 ? "fewest" : "every";
}

/** The studentized residuals of the spline system (undefined where it has no redundancy to check). */
export const residualChecks = (f: Fitted) => studentizedResiduals(f.sys, f.sol);

/** What finish settled on, for the details. */
export interface Settled {
  readonly useArc: boolean;
  readonly k: number;
  readonly crab: number;
  readonly linear: LinearCrab | undefined;
  /** The steady wind of the path taken (map axes) and the crab it gives at each control, where one sets the crab. */
  readonly wind: { readonly wx: number; readonly wy: number; readonly crabAt: Float64Array } | undefined;
  readonly looRms: { readonly spline: number; readonly arc: number };
  readonly arcDrift: number | undefined;
  readonly driftChoice: FlightpathDetails["driftChoice"];
  readonly arcSmoothing: number | undefined;
  readonly arcLineWeight: number | undefined;
  readonly arcLineNoise: number | undefined;
  readonly sd: Uncertainty;
  readonly checked: boolean;
  readonly controls: readonly FlightpathControlFit[];
}

const deg = (x: number) => (x * 180) / Math.PI;

/** The details of a flightpath fit: path, k and crab with their uncertainty and source, the crab's form, per control figures. */
export function detailsOf(
  f: Fitted,
  options: FlightpathOptions,
  s: Settled,
  cautions: readonly Caution[],
): FlightpathDetails {
  const { mode, knots, m, n } = f;
  const estimated = mode === "both" || mode === "k" || mode === "wind" || mode === "linear";
  const crabEstimated = mode === "both" || mode === "crab" || mode === "wind" || mode === "linear";
  const lin = s.linear;
  const crabAtS = (S: number) =>
    Math.atan2(s.k * Math.sin(s.crab) + lin!.slope * (S - lin!.ref), s.k * Math.cos(s.crab));
  return Object.freeze<FlightpathDetails>({
    path: s.useArc ? "arc" : "spline",
    looRms: s.looRms,
    arcDrift: s.arcDrift,
    ...(s.driftChoice ? { driftChoice: s.driftChoice } : {}),
    k: {
      value: s.k,
      sd: s.sd.kSd,
      sdFrom: s.sd.sdFrom,
      source: estimated ? "estimated" : options.k === undefined ? "assumed" : "given",
    },
    crab: {
      radians: s.crab,
      degrees: deg(s.crab),
      sdDegrees: deg(s.sd.crabSd),
      source: crabEstimated ? "estimated" : options.crab === undefined ? "assumed" : "given",
    },
    /** How the crab varies: one angle, a steady wind's (turning with the track), or linear in S. */
    crabModel: s.wind ? "wind" : lin ? "linear" : "constant",
    /** The linear crab at the first and last knot (degrees). */
    linearCrab: lin ? { degreesAtEnds: [crabAtS(knots[0]!), crabAtS(knots[m - 1]!)].map(deg) } : undefined,
    wind: s.wind
      ? {
          ratio: Math.hypot(s.wind.wx, s.wind.wy),
          towardDegrees: deg(Math.atan2(s.wind.wy, s.wind.wx)),
          crabDegrees: [Math.min(...s.wind.crabAt), Math.max(...s.wind.crabAt)].map(deg),
        }
      : undefined,
    /** Whether the controls had the redundancy to check each against the others. */
    checked: s.checked,
    smoothing: f.mu,
    arcSmoothing: s.arcSmoothing,
    arcLineWeight: s.arcLineWeight,
    arcLineNoise: s.arcLineNoise,
    knots: m,
    redundancy: 2 * n - 2 * m - f.sys.q,
    controls: s.controls,
    /** The warnings a front end can act on, by kind (see cautions.ts). */
    cautions,
  });
}
