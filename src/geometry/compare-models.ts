import type { FlightpathOptions } from "./flightpath";
import { MODELS, fitModel, loadsOnDemand, modelsLoaded } from "./models";
import type { Control, Transform } from "./types";

/** Errors summarised: root mean square, largest, and how many went in. */
export interface ErrorSummary {
  readonly rms: number;
  readonly max: number;
  readonly n: number;
}

/** One model's line in a comparison like the paper's Table 2. */
export interface ModelReport {
  readonly model: string;
  /** Why the model refused the controls, when it did. */
  readonly refused?: string;
  readonly warnings: readonly string[];
  readonly condition: number;
  /** Each enabled control predicted by a fit without it. */
  readonly leaveOneOut?: ErrorSummary;
  /** Targets whose map position is known, against it. */
  readonly targets?: ErrorSummary;
}

/** A strip point with its known map position. */
export interface KnownPoint {
  readonly S: number;
  readonly t: number;
  readonly X: number;
  readonly Y: number;
}

function summary(errors: readonly number[]): ErrorSummary | undefined {
  if (errors.length === 0) return undefined;
  return {
    rms: Math.sqrt(errors.reduce((s, e) => s + e * e, 0) / errors.length),
    max: Math.max(...errors),
    n: errors.length,
  };
}

const miss = (f: Transform, p: KnownPoint) => {
  const q = f.toMap(p.S, p.t);
  return Math.hypot(q.X - p.X, q.Y - p.Y);
};

/**
 * Every model on the same controls: refused or fitted, its warnings, its leave-one-out errors
 * over the enabled controls and its errors on the known points. The fits skip their own
 * leave-one-out sweeps. `options` go to every fit: a fixed k, and a full flightpath fit's
 * choices (path, smoothing, crab), so that the comparison's flightpath is the fit the app shows.
 */
export function compareModels(
  controls: readonly Control[],
  known: readonly KnownPoint[],
  models: readonly string[] = Object.keys(MODELS),
  options: FlightpathOptions = {},
): ModelReport[] {
  // Not loaded is the caller's slip, not the controls' fault: said loudly, never reported as a refusal.
  const missing = models.find((m) => loadsOnDemand(m) && !modelsLoaded());
  if (missing) throw new Error(`the model ${missing} is not loaded yet (loadModels)`);
  const QUICK: FlightpathOptions = { ...options, skipLeaveOneOut: true };
  return models.map((model) => {
    let fit: Transform;
    try {
      fit = fitModel(model, controls, QUICK);
    } catch (e) {
      return { model, refused: e instanceof Error ? e.message : String(e), warnings: [], condition: NaN };
    }
    const loo: number[] = [];
    let refusedWithout: string | undefined;
    controls.forEach((c, i) => {
      if (c.enabled === false) return;
      try {
        const rest = controls.map((d, j) => (j === i ? { ...d, enabled: false } : d));
        const e = miss(fitModel(model, rest, QUICK), c);
        if (Number.isFinite(e)) loo.push(e);
      } catch (e) {
        // Refused without this control: it has no leave-one-out error.
        refusedWithout ??= e instanceof Error ? e.message : String(e);
      }
    });
    const onTargets = known.map((p) => miss(fit, p)).filter(Number.isFinite);
    // No leave-one-out at all says why, not only a blank.
    const noLoo =
      loo.length === 0 && refusedWithout !== undefined
        ? [`no leave-one-out error: without any one control the model refuses (${refusedWithout})`]
        : [];
    return {
      model,
      warnings: [...fit.diagnostics.warnings, ...noLoo],
      condition: fit.diagnostics.condition,
      leaveOneOut: summary(loo),
      targets: summary(onTargets),
    };
  });
}
