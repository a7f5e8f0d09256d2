/** Each control's residual and leave-one-out error, by refits without it, and their RMS. */
import type { Control, Transform } from "../types";
import type { Prediction } from "./refit-spline";
import type { FlightpathControlFit, FlightpathDiagnostics, FlightpathOptions } from "./types";

/** Leave-one-out refits only up to this many controls. */
export const LOO_MAX_CONTROLS = 200;

/** Fits again, for the leave-one-out errors. */
export type Refit = (controls: readonly Control[], options: FlightpathOptions) => Transform<FlightpathDiagnostics>;

/** The path a candidate fit takes. */
export type PathKind = "spline" | "arc";

/** How the leave-one-out refits are made: with the full fit's choices held. */
export interface RefitPlan {
  readonly controls: readonly Control[];
  readonly options: FlightpathOptions;
  readonly refit: Refit;
  /** Whether to refit at all (else every enabled control's leave-one-out is NaN). */
  readonly enabled: boolean;
  readonly smoothing: number;
  readonly arcSmoothing: number | undefined;
  readonly arcLineNoise: number | undefined;
  readonly arcKnotSubdivision: number | undefined;
  /**
   * The spline path's refit without the caller's control i, warm-started from the full fit
   * (refit-spline.ts); undefined where it cannot be, and then the full refit is made.
   */
  readonly splineRefit?: ((i: number) => Prediction | undefined) | undefined;
}

/** The per-control figures of one candidate path, and each refit's k and crab (the jackknife's). */
export interface ControlFits {
  readonly list: FlightpathControlFit[];
  readonly k: number[];
  readonly crab: number[];
  /** Each arc refit's film drift, where it had one (arcDrift). */
  readonly drift: number[];
}

/** Residual and leave-one-out error of every control under candidate `t` (path `path`). */
export function controlFits(t: Transform, path: PathKind, plan: RefitPlan): ControlFits {
  const k: number[] = [],
    crab: number[] = [],
    drift: number[] = [];
  const list = plan.controls.map((ctl, i) => {
    const p = t.toMap(ctl.S, ctl.t);
    const residual = Math.hypot(p.X - ctl.X, p.Y - ctl.Y);
    let leaveOneOut = NaN;
    if (ctl.enabled === false) leaveOneOut = residual;
    else if (plan.enabled) {
      try {
        const r = (path === "spline" ? plan.splineRefit?.(i) : undefined) ?? refitWithout(plan, i, path, ctl);
        leaveOneOut = Math.hypot(r.X - ctl.X, r.Y - ctl.Y);
        if (Number.isFinite(r.k) && Number.isFinite(r.crab)) {
          k.push(r.k);
          crab.push(r.crab);
        }
        if (r.drift !== undefined) drift.push(r.drift);
      } catch {
        leaveOneOut = NaN;
      }
    }
    return { id: ctl.id, enabled: ctl.enabled !== false, residual, leaveOneOut };
  });
  return { list, k, crab, drift };
}

/** The full refit without control i: its prediction there, and its k and crab. */
function refitWithout(plan: RefitPlan, i: number, path: PathKind, ctl: Control): Prediction {
  const rest = plan.controls.map((d, j) => (j === i ? { ...d, enabled: false } : d));
  const r = plan.refit(rest, {
    ...plan.options,
    smoothing: plan.smoothing,
    arcSmoothing: plan.arcSmoothing,
    arcLineNoise: plan.arcLineNoise,
    arcKnotSubdivision: plan.arcKnotSubdivision,
    skipLeaveOneOut: true,
    path,
  });
  const q = r.toMap(ctl.S, ctl.t);
  const d = r.diagnostics.details;
  return { X: q.X, Y: q.Y, k: r.diagnostics.k, crab: d.crab.radians, drift: d.arcDrift };
}

/**
 * RMS leave-one-out error, judged on the interior controls (strictly inside [sLo, sHi]): left
 * out, an end control measures extrapolation instead. Infinity where any could not be refitted.
 */
export function looRms(
  controls: readonly Control[],
  list: readonly FlightpathControlFit[],
  sLo: number,
  sHi: number,
): number {
  const inner = list.filter((p, i) => p.enabled && controls[i]!.S > sLo && controls[i]!.S < sHi);
  const e = (inner.length >= 2 ? inner : list.filter((p) => p.enabled)).map((p) => p.leaveOneOut);
  return e.some((x) => !Number.isFinite(x)) ? Infinity : Math.sqrt(e.reduce((sum, x) => sum + x * x, 0) / e.length);
}
