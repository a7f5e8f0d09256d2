import { envelope, fitModel, type Envelope, type FlightpathOptions, type Transform } from "../geometry";
import { FAST_POINTS } from "./limits";
import type { Project } from "./project";
import type { Target } from "./sample";

/** A project's fit and everything drawn from it, computed once per change. */
export interface Solution {
  readonly project: Project;
  readonly fit: Transform;
  /** Each target's map position, interleaved X, Y, in project.targets order. */
  readonly targets: Float64Array;
  readonly flags: Uint8Array;
  /** The flight path point (t = 0) at each target's S, interleaved: the foot of its beam. Left out above FAST_POINTS targets, where they are not drawn. */
  readonly feet: Float64Array | undefined;
  /** The fitted flight path (t = 0) and the envelope-of-circles construction. */
  readonly envelope: Envelope;
}

export type Outcome = { readonly ok: true; readonly solution: Solution } | { readonly ok: false; readonly message: string };

/** The targets' S and t as flat arrays, built once per targets array (a drag moves controls, not targets). */
const stripArrays = new WeakMap<readonly Target[], { S: Float64Array; t: Float64Array; zero: Float64Array }>();

function targetArrays(targets: readonly Target[]) {
  let a = stripArrays.get(targets);
  if (!a) {
    a = { S: Float64Array.from(targets, (p) => p.S), t: Float64Array.from(targets, (p) => p.t), zero: new Float64Array(targets.length) };
    stripArrays.set(targets, a);
  }
  return a;
}

/**
 * Fit the project's model and project its targets; a refused fit is a message, not a throw.
 * `live` (while a control is dragged) skips the leave-one-out refits: one fit a frame, the
 * leave-one-out figures come with the drop.
 */
export function solve(project: Project, live = false): Outcome {
  try {
    const options: FlightpathOptions = live ? { skipLeaveOneOut: true } : {};
    const fit = fitModel(project.model, project.controls, options);
    const n = project.targets.length;
    const { S, t, zero } = targetArrays(project.targets);
    const X = new Float64Array(n), Y = new Float64Array(n), flags = new Uint8Array(n);
    fit.toMapInto(S, t, X, Y, flags);
    const targets = interleave(X, Y);
    let feet: Float64Array | undefined;
    if (n <= FAST_POINTS) {
      fit.toMapInto(S, zero, X, Y);
      feet = interleave(X, Y);
    }
    return { ok: true, solution: { project, fit, targets, flags, feet, envelope: envelope(fit, project.controls) } };
  } catch (e) {
    return { ok: false, message: e instanceof Error ? e.message : String(e) };
  }
}

function interleave(X: Float64Array, Y: Float64Array): Float64Array {
  const out = new Float64Array(2 * X.length);
  for (let i = 0; i < X.length; i++) {
    out[2 * i] = X[i]!;
    out[2 * i + 1] = Y[i]!;
  }
  return out;
}

/** Per-control residual and leave-one-out error, where the model reports them. */
export interface ControlQuality {
  readonly residual: number;
  readonly leaveOneOut: number;
}

/**
 * The model's own per-control figures (diagnostics.details.controls) where it gives them;
 * otherwise the residual measured through toMap and no leave-one-out (NaN).
 */
export function controlQuality(solution: Solution): Map<string, ControlQuality> {
  const out = new Map<string, ControlQuality>();
  const listed = solution.fit.diagnostics.details.controls;
  if (Array.isArray(listed)) {
    for (const c of listed as { id?: unknown; residual?: unknown; leaveOneOut?: unknown }[]) {
      if (typeof c.id === "string" && typeof c.residual === "number") {
        out.set(c.id, { residual: c.residual, leaveOneOut: typeof c.leaveOneOut === "number" ? c.leaveOneOut : NaN });
      }
    }
  }
  for (const c of solution.project.controls) {
    if (out.has(c.id)) continue;
    const q = solution.fit.toMap(c.S, c.t);
    out.set(c.id, { residual: Math.hypot(q.X - c.X, q.Y - c.Y), leaveOneOut: NaN });
  }
  return out;
}
