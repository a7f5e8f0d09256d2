import { arcFromSpline, arcLinear } from "./arc";
import { flightpathTransform, type LinearCrab, piecewiseCubicTransform } from "./map";
import type { FlightpathControlFit, FlightpathOptions, Mode } from "./types";
import { studentizedResiduals } from "./outlier";
import type { Solution, System } from "./system";
import type { prepareControls } from "../controls";
import type { Control, Transform } from "../types";

/** Leave-one-out refits only up to this many controls. */
export const LOO_MAX_CONTROLS = 200;
/**
 * "auto" takes the arc path unless its leave-one-out RMS exceeds the spline's by more than this
 * factor. With its heading roughness chosen by restricted likelihood the arc path was measured
 * better than the spline on every simulated family (seeds 2011-2030; realistic 5 + 4 strip:
 * exact-target RMS 0.218 vs 0.272 km): the guard only catches a flight the arc cannot follow.
 * (With a fixed small roughness weight it fitted the noise, and this was 0.6 the other way.)
 */
export const ARC_LOO_ADVANTAGE = 1.5;
/** "auto" weighs the arc path only up to this many controls: each costs two leave-one-out sweeps. */
export const ARC_AUTO_MAX_CONTROLS = 30;
/** The jackknife needs a refit without each enabled control, and at least this many of them. */
const JACKKNIFE_MIN = 4;
/** ... and its crab within this (radians) of the spline's, and its k within this fraction. */
const ARC_MAX_CRAB_SHIFT = (2 * Math.PI) / 180;
const ARC_MAX_K_SHIFT = 0.05;
/**
 * A studentized residual above this marks a control that disagrees with the rest (measured on
 * seeds 1000-1079 of the realistic 5 + 4 strip: 2 false alarms in 80; a 5 km blunder found 70
 * times in 80, a 2 km one 36; at 4 the alarms doubled).
 */
export const DISAGREEMENT_Z = 5;
/** Condition number above which the fit warns. */
const ILL_CONDITIONED = 1e10;

/** Fits again, for the leave-one-out errors. */
export type Refit = (controls: readonly Control[], options: FlightpathOptions) => Transform;

/** A solved spline-path fit, in normalised units, handed to finish. */
export interface Fitted {
  c: ReturnType<typeof prepareControls>;
  knots: Float64Array;
  sys: System;
  sol: Solution;
  mu: number;
  a: number;
  b: number;
  L: number;
  cx: number;
  cy: number;
  mode: Mode;
  n: number;
  m: number;
  wind: { wx: number; wy: number; crabAt: Float64Array } | undefined;
  /** The crab linear in S, as the beam's b: b + slope (S - ref) (map units). */
  linear?: LinearCrab | undefined;
}

/**
 * The fit's final form: the spline path, or the arc path where "auto" finds it better, with the
 * diagnostics (k, crab or wind, residual and leave-one-out error per control, warnings).
 * `refit` fits again for the leave-one-out errors.
 */
export function finish(controls: readonly Control[], options: FlightpathOptions, f: Fitted, refit: Refit): Transform {
  const { knots, sol, L, cx, cy, m, n, mode } = f;
  const px = Float64Array.from(sol.u.subarray(0, m), (v) => v * L + cx);
  const py = Float64Array.from(sol.u.subarray(m, 2 * m), (v) => v * L + cy);
  const k = Math.hypot(f.a, f.b),
    crab = Math.atan2(f.b, f.a);
  const dof = 2 * n - 2 * m - f.sys.q;
  const warnings: string[] = [];
  if (mode === "fixed" && options.k === undefined) {
    warnings.push(
      "k and the crab angle are not constrained: every control lies near one line along the flight. Using k = 1 and no crab; add controls far off the flight line to estimate them.",
    );
  }
  const placeholder = { model: "flightpath", k, condition: sol.factor.condition, warnings: [], details: {} };
  const windOut = f.wind && { wx: f.wind.wx, wy: f.wind.wy };
  const spline = flightpathTransform(knots, px, py, f.a, f.b, placeholder, windOut, f.linear);
  const want = options.path ?? "auto";
  const loo = !options.skipLeaveOneOut && n <= LOO_MAX_CONTROLS;
  // The arc path knows one crab angle, or one linear in S; a wind's keeps the spline path.
  const free = mode === "both" || mode === "linear";
  const seed = {
    knots,
    px,
    py,
    k,
    crab,
    freeK: free || mode === "k",
    freeCrab: free || mode === "crab",
    linear: f.linear,
    S: f.c.S,
    t: f.c.t,
    X: f.c.X,
    Y: f.c.Y,
  };
  const arcFit =
    !f.wind && (want === "arc" || (want === "auto" && loo && n <= ARC_AUTO_MAX_CONTROLS))
      ? arcFromSpline(seed, options.arcSmoothing, options.arcKnotSubdivision)
      : undefined;
  const arcLin = arcFit && arcLinear(seed, arcFit);
  const arc =
    arcFit &&
    piecewiseCubicTransform(
      arcFit.knots,
      arcFit.cx,
      arcFit.cy,
      arcFit.kappa * Math.cos(arcFit.crab),
      arcFit.kappa * Math.sin(arcFit.crab),
      placeholder,
      undefined,
      arcLin,
    );
  // Each leave-one-out refit's k and crab, by path: their spread is the jackknife's uncertainty.
  const looEstimates: Record<"spline" | "arc", { k: number[]; crab: number[] }> = {
    spline: { k: [], crab: [] },
    arc: { k: [], crab: [] },
  };
  const perControlOf = (t: Transform, path: "spline" | "arc"): FlightpathControlFit[] =>
    controls.map((ctl, i) => {
      const p = t.toMap(ctl.S, ctl.t);
      const residual = Math.hypot(p.X - ctl.X, p.Y - ctl.Y);
      let leaveOneOut = NaN;
      if (ctl.enabled === false) leaveOneOut = residual;
      else if (loo) {
        try {
          const rest = controls.map((d, j) => (j === i ? { ...d, enabled: false } : d));
          const r = refit(rest, {
            ...options,
            smoothing: f.mu,
            arcSmoothing: arcFit?.smoothing,
            arcKnotSubdivision: arcFit?.subdivision,
            skipLeaveOneOut: true,
            path,
          });
          const q = r.toMap(ctl.S, ctl.t);
          leaveOneOut = Math.hypot(q.X - ctl.X, q.Y - ctl.Y);
          const rc = (r.diagnostics.details.crab as { radians?: unknown } | undefined)?.radians;
          if (Number.isFinite(r.diagnostics.k) && typeof rc === "number" && Number.isFinite(rc)) {
            looEstimates[path].k.push(r.diagnostics.k);
            looEstimates[path].crab.push(rc);
          }
        } catch {
          leaveOneOut = NaN;
        }
      }
      return { id: ctl.id, enabled: ctl.enabled !== false, residual, leaveOneOut };
    });
  // Judged on the interior controls: left out, an end control measures extrapolation instead.
  const sLo = f.c.S[0]!,
    sHi = f.c.S[n - 1]!;
  const rmsOf = (list: FlightpathControlFit[]) => {
    const inner = list.filter((p, i) => p.enabled && controls[i]!.S > sLo && controls[i]!.S < sHi);
    const e = (inner.length >= 2 ? inner : list.filter((p) => p.enabled)).map((p) => p.leaveOneOut);
    return e.some((x) => !Number.isFinite(x)) ? Infinity : Math.sqrt(e.reduce((sum, x) => sum + x * x, 0) / e.length);
  };
  const splineControls = perControlOf(spline, "spline");
  const arcControls = arc ? perControlOf(arc, "arc") : undefined;
  // The arc path keeps its place unless its leave-one-out error is clearly larger, or its k and
  // crab stray from the spline's (where it cannot follow the flight its crab runs off first).
  const plausible =
    arcFit !== undefined &&
    Math.abs(arcFit.crab - crab) <= ARC_MAX_CRAB_SHIFT &&
    Math.abs(arcFit.kappa / k - 1) <= ARC_MAX_K_SHIFT;
  const useArc =
    arc !== undefined &&
    arcControls !== undefined &&
    (want === "arc" || (plausible && rmsOf(arcControls) <= ARC_LOO_ADVANTAGE * rmsOf(splineControls)));
  const perControl = useArc ? arcControls : splineControls;
  const looRms = { spline: rmsOf(splineControls), arc: arcControls ? rmsOf(arcControls) : NaN };
  const z = studentizedResiduals(f.sys, sol);
  if (z) {
    let worst = -1;
    z.forEach((v, i) => {
      if (v > (worst < 0 ? -Infinity : z[worst]!)) worst = i;
    });
    if (worst >= 0 && z[worst]! > DISAGREEMENT_Z) {
      warnings.push(
        `control ${f.c.ids[worst]} disagrees with the rest: its residual is ${z[worst]!.toFixed(1)} times the scatter the other controls show`,
      );
    }
  }
  // Uncertainty of k and crab from the residual variance, where the fit has redundancy to spare.
  let kSd = NaN,
    crabSd = NaN;
  if (mode !== "fixed" && mode !== "wind" && mode !== "linear" && dof > 0) {
    const d = 2 * m + f.sys.q;
    const inv = sol.factor.inverse();
    const sigma2 = sol.rss / dof;
    if (mode === "both") {
      const A = f.a / L,
        B = f.b / L,
        kk = Math.hypot(A, B);
      const vaa = inv[2 * m * d + 2 * m]! * sigma2,
        vbb = inv[(2 * m + 1) * d + 2 * m + 1]! * sigma2,
        vab = inv[2 * m * d + 2 * m + 1]! * sigma2;
      kSd = Math.sqrt((A * A * vaa + 2 * A * B * vab + B * B * vbb) / (kk * kk)) * L;
      crabSd = Math.sqrt((B * B * vaa - 2 * A * B * vab + A * A * vbb) / kk ** 4);
    } else if (mode === "k") kSd = Math.sqrt(inv[2 * m * d + 2 * m]! * sigma2) * L;
    else crabSd = Math.sqrt(inv[2 * m * d + 2 * m]! * sigma2) / (k / L);
  }
  // Where the covariance does not apply (a wind or linear crab, or the arc path, whose parameters
  // are not the spline system's), the jackknife over the leave-one-out refits: sd^2 = (n-1)/n
  // sum (theta_i - mean)^2.
  let sdFrom: "covariance" | "jackknife" | "none" =
    Number.isFinite(kSd) || Number.isFinite(crabSd) ? "covariance" : "none";
  const jack = looEstimates[useArc ? "arc" : "spline"];
  if (
    (useArc || sdFrom === "none") &&
    mode !== "fixed" &&
    jack.k.length >= JACKKNIFE_MIN &&
    jack.k.length === controls.filter((c) => c.enabled !== false).length
  ) {
    const sd = (v: number[]) => {
      const mean = v.reduce((a, b) => a + b, 0) / v.length;
      return Math.sqrt(((v.length - 1) / v.length) * v.reduce((a, x) => a + (x - mean) ** 2, 0));
    };
    kSd = mode === "crab" ? NaN : sd(jack.k);
    crabSd = mode === "k" ? NaN : sd(jack.crab);
    sdFrom = "jackknife";
  }
  const kOut = useArc ? arcFit!.kappa : k;
  const crabOut = useArc ? arcFit!.crab : f.wind ? f.wind.crabAt.reduce((x, y) => x + y, 0) / n : crab;
  const estimated = mode === "both" || mode === "k" || mode === "wind" || mode === "linear";
  const lin = useArc ? arcLin : f.linear;
  const crabAtS = (S: number) =>
    Math.atan2(kOut * Math.sin(crabOut) + lin!.slope * (S - lin!.ref), kOut * Math.cos(crabOut));
  // The condition of the path the fit gives (the arc's own system where it is the arc), said after
  // "not constrained" and before any control that disagrees.
  const condition = useArc ? arcFit!.condition : sol.factor.condition;
  if (condition > ILL_CONDITIONED) {
    warnings.splice(
      warnings[0]?.startsWith("k and the crab") ? 1 : 0,
      0,
      `the fit is ill-conditioned (condition number ${condition.toExponential(1)}): small errors in the controls can move the result far`,
    );
  }
  const diagnostics = Object.freeze({
    model: "flightpath",
    k: kOut,
    condition,
    warnings: Object.freeze(warnings),
    details: Object.freeze({
      path: useArc ? "arc" : "spline",
      looRms,
      k: {
        value: kOut,
        sd: kSd,
        sdFrom,
        source: estimated ? "estimated" : options.k === undefined ? "assumed" : "given",
      },
      crab: {
        radians: crabOut,
        degrees: (crabOut * 180) / Math.PI,
        sdDegrees: (crabSd * 180) / Math.PI,
        source:
          mode === "both" || mode === "crab" || mode === "wind" || mode === "linear"
            ? "estimated"
            : options.crab === undefined
              ? "assumed"
              : "given",
      },
      /** How the crab varies: one angle, a steady wind's (turning with the track), or linear in S. */
      crabModel: f.wind ? "wind" : lin ? "linear" : "constant",
      /** The linear crab at the first and last knot (degrees). */
      linearCrab: lin
        ? { degreesAtEnds: [crabAtS(knots[0]!), crabAtS(knots[m - 1]!)].map((x) => (x * 180) / Math.PI) }
        : undefined,
      wind: f.wind
        ? {
            ratio: Math.hypot(f.wind.wx, f.wind.wy),
            towardDegrees: (Math.atan2(f.wind.wy, f.wind.wx) * 180) / Math.PI,
            crabDegrees: [Math.min(...f.wind.crabAt), Math.max(...f.wind.crabAt)].map((x) => (x * 180) / Math.PI),
          }
        : undefined,
      /** Whether the controls had the redundancy to check each against the others. */
      checked: z !== undefined,
      smoothing: f.mu,
      arcSmoothing: useArc ? arcFit!.smoothing : undefined,
      knots: m,
      redundancy: dof,
      controls: perControl,
    }),
  });
  if (useArc) {
    return piecewiseCubicTransform(
      arcFit!.knots,
      arcFit!.cx,
      arcFit!.cy,
      kOut * Math.cos(crabOut),
      kOut * Math.sin(crabOut),
      diagnostics,
      undefined,
      arcLin,
    );
  }
  return flightpathTransform(knots, px, py, f.a, f.b, diagnostics, windOut, f.linear);
}
