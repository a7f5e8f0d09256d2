/** A project's fit and everything drawn from it (paths, targets, errors), computed once per change. */
import {
  envelope,
  fitModel,
  givenOptions,
  loadsOnDemand,
  modelsLoaded,
  type Envelope,
  type FlightpathOptions,
  type ModelDiagnostics,
  type ModelTransform,
} from "../../geometry";
import { deriveFrames, targetsST, type Derived, type Project } from "../../state";
import { FAST_POINTS } from "../limits";

/** A project's fit and everything drawn from it, computed once per change. */
export interface Solution {
  readonly project: Project;
  /** The project's frames and its controls in S, t and planar X, Y. */
  readonly derived: Derived;
  readonly fit: ModelTransform;
  /**
   * What the fit says about itself. While the leave-one-out refits run in the fit worker this is
   * the quick fit's own (no leave-one-out figures); then the full fit's.
   */
  readonly diagnostics: ModelDiagnostics;
  /** Whether `diagnostics` are the full fit's (leave-one-out included). */
  readonly checked: boolean;
  /** Each target's planar map position, interleaved X, Y, in project.targets order. */
  readonly targets: Float64Array;
  readonly flags: Uint8Array;
  /** Each target's true position in the planar frame, interleaved (NaN where it has none). */
  readonly truth: Float64Array;
  /** The flight path point (t = 0) at each target's S, interleaved: the foot of its beam. Left out above FAST_POINTS targets, where they are not drawn. */
  readonly feet: Float64Array | undefined;
  /** The fitted flight path (t = 0) and the envelope-of-circles construction. */
  readonly envelope: Envelope;
}

/**
 * What a project shows without a fit: its frames and its points in them (S, t of controls and
 * targets, the targets' true positions), for the tables of a refused fit.
 */
export interface Placed {
  readonly project: Project;
  readonly derived: Derived;
  /** Each target's true position in the planar frame, interleaved (NaN where it has none). */
  readonly truth: Float64Array;
}

/**
 * A fit, or its refusal: the message, and the project's frames where they could be made (a
 * refused fit places no target, but the points' S and t stand).
 */
export type Outcome =
  | { readonly ok: true; readonly solution: Solution }
  | { readonly ok: false; readonly message: string; readonly placed?: Placed };

/**
 * What does not change while a control is dragged, kept per targets array: the targets' S, t
 * and truth. Keyed by the targets and checked against the frames' inputs.
 */
interface Cached {
  readonly line: Project["strip"]["line"];
  readonly map: Project["map"];
  readonly controls: Project["controls"] | undefined;
  readonly derivedTargets: { S: Float64Array; t: Float64Array; zero: Float64Array; truth: Float64Array };
}
const cache = new WeakMap<Project["targets"], Cached>();

function targetsOf(project: Project, derived: Omit<Derived, "targetS" | "targetT">): Cached["derivedTargets"] {
  const c = cache.get(project.targets);
  // A geographic map without a named CRS projects about the controls: truth moves with them.
  const local = project.map.kind === "geographic" && project.map.crs.trim() === "";
  if (c && c.line === project.strip.line && c.map === project.map && (!local || c.controls === project.controls))
    return c.derivedTargets;
  const n = project.targets.length,
    truth = new Float64Array(2 * n).fill(NaN);
  project.targets.forEach((q, i) => {
    if (!q.truth) return;
    const [X, Y] = derived.map.toPlanar(q.truth);
    truth[2 * i] = X;
    truth[2 * i + 1] = Y;
  });
  const { S, t } = targetsST(project.targets, derived.strip);
  const d = { S, t, zero: new Float64Array(n), truth };
  cache.set(project.targets, {
    line: project.strip.line,
    map: project.map,
    controls: project.controls,
    derivedTargets: d,
  });
  return d;
}

/**
 * The choices a full flightpath fit makes by refitting (path model, smoothing weights, the film's
 * drift, crab model). A fit given them and no leave-one-out is the full fit, in about a millisecond.
 */
export interface FitChoices {
  readonly path?: "spline" | "arc";
  readonly smoothing?: number;
  readonly arcSmoothing?: number;
  readonly arcLineNoise?: number;
  /** Whether the arc path taken lets its film's scale drift ("auto" weighs it: arc-choice.ts). */
  readonly arcDrift?: boolean;
  readonly crabModel?: "constant" | "wind" | "linear";
  /** The full fit's k and crab (radians): a quick fit with these choices that strays from them is not taken (strayed). */
  readonly held?: { readonly k: number; readonly crab: number };
}

/**
 * A quick fit with the full fit's choices strays when its k moves more than this fraction from the
 * full fit's, or its crab more than STRAY_CRAB (radians): the choices (fixed weights) no longer
 * suit the controls, as when one is dragged kilometres. Dragging the Chukchi sample's C7 by 3 km
 * moved k 6 % at the full fit's weights and 1 % without them; by 6 km the held arc path folded
 * the far range over itself, and without them k stayed within 4 % and nothing folded.
 */
const STRAY_K = 0.05;
const STRAY_CRAB = (2 * Math.PI) / 180;

/** Whether a quick fit's k or crab strayed from the full fit's (`held`). */
export function strayed(d: ModelDiagnostics, held: FitChoices["held"]): boolean {
  if (!held || d.model !== "flightpath") return false;
  const { k, crab } = d.details;
  return !(Math.abs(k.value / held.k - 1) <= STRAY_K && Math.abs(crab.radians - held.crab) <= STRAY_CRAB);
}

/** The choices in a flightpath fit's diagnostics, or undefined for another model. */
export function choicesOf(d: ModelDiagnostics): FitChoices | undefined {
  if (d.model !== "flightpath") return undefined;
  const { path, crabModel } = d.details;
  const num = (v: number | undefined) => (v !== undefined && Number.isFinite(v) ? v : undefined);
  const smoothing = num(d.details.smoothing),
    arcSmoothing = num(d.details.arcSmoothing),
    arcLineNoise = num(d.details.arcLineNoise);
  const { k, crab } = d.details;
  return {
    path,
    ...(smoothing !== undefined ? { smoothing } : {}),
    ...(arcSmoothing !== undefined ? { arcSmoothing } : {}),
    ...(arcLineNoise !== undefined ? { arcLineNoise } : {}),
    ...(d.details.arcDrift !== undefined ? { arcDrift: true } : {}),
    crabModel,
    ...(Number.isFinite(k.value) && Number.isFinite(crab.radians) ? { held: { k: k.value, crab: crab.radians } } : {}),
  };
}

/** The same choices? (Either undefined counts as different.) */
export const sameChoices = (a: FitChoices | undefined, b: FitChoices | undefined): boolean =>
  a !== undefined &&
  b !== undefined &&
  a.path === b.path &&
  a.smoothing === b.smoothing &&
  a.arcSmoothing === b.arcSmoothing &&
  a.arcLineNoise === b.arcLineNoise &&
  a.arcDrift === b.arcDrift &&
  a.crabModel === b.crabModel &&
  // The k and crab a quick fit is judged by (strayed): a strip's own, not the last strip's.
  a.held?.k === b.held?.k &&
  a.held?.crab === b.held?.crab;

/** The options a project's fits take: its fixed k and crab, if any, and a full fit's choices, if given. */
export function fitOptions(project: Project, choices: FitChoices | undefined): FlightpathOptions {
  const { path, smoothing, arcSmoothing, arcLineNoise, arcDrift, crabModel } = choices ?? {};
  return {
    ...(path !== undefined ? { path } : {}),
    ...(smoothing !== undefined ? { smoothing } : {}),
    ...(arcSmoothing !== undefined ? { arcSmoothing } : {}),
    ...(arcLineNoise !== undefined ? { arcLineNoise } : {}),
    ...(arcDrift !== undefined ? { arcDrift } : {}),
    ...(crabModel !== undefined ? { crabModel } : {}),
    ...givenOptions(project),
  };
}

/** Which models refit themselves (leave-one-out, smoothing by cross-validation): the ones worth a worker. */
export const refitsItself = (model: string): boolean => model === "flightpath";

/**
 * Fit the project's model and project its targets; a refused fit is a message, not a throw.
 * `live` (while a control is dragged, or before the fit worker has answered) skips the
 * leave-one-out refits: one fit a frame. With `choices` (from a full fit) the quick fit is the
 * full fit; without them it chooses quickly (a spline path). `onStray` hears when the quick fit
 * with the choices strayed from them (strayed) and was made again without them.
 */
export function solve(project: Project, live = false, choices?: FitChoices, onStray?: () => void): Outcome {
  let placed: Placed | undefined;
  try {
    const frames = deriveFrames(project);
    const { S, t, zero, truth } = targetsOf(project, frames);
    const derived: Derived = { ...frames, targetS: S, targetT: t };
    placed = { project, derived, truth };
    const options: FlightpathOptions = live
      ? { skipLeaveOneOut: true, ...fitOptions(project, choices) }
      : fitOptions(project, undefined);
    let fit = fitModel(project.model, frames.controls, options);
    // The held choices no longer suit the controls (one dragged far): the quick fit that chooses afresh.
    if (live && choices && strayed(fit.diagnostics, choices.held)) {
      fit = fitModel(project.model, frames.controls, { skipLeaveOneOut: true, ...fitOptions(project, undefined) });
      onStray?.();
    }
    const n = project.targets.length;
    const X = new Float64Array(n),
      Y = new Float64Array(n),
      flags = new Uint8Array(n);
    fit.toMapInto(S, t, X, Y, flags);
    const targets = interleave(X, Y);
    let feet: Float64Array | undefined;
    if (n <= FAST_POINTS) {
      fit.toMapInto(S, zero, X, Y);
      feet = interleave(X, Y);
    }
    return {
      ok: true,
      solution: {
        project,
        derived,
        fit,
        diagnostics: fit.diagnostics,
        checked: !live || !refitsItself(project.model),
        targets,
        flags,
        truth,
        feet,
        envelope: envelope(fit, derived.controls),
      },
    };
  } catch (e) {
    // A model fetched on demand whose code did not come (models-on-demand.ts said so): what to do, not the code's message.
    const message =
      loadsOnDemand(project.model) && !modelsLoaded()
        ? `${project.model}'s code could not be fetched: reload the page to try again, or choose flightpath`
        : e instanceof Error
          ? e.message
          : String(e);
    return { ok: false, message, ...(placed ? { placed } : {}) };
  }
}

/** A refusal of `project`'s fit (the full fit's, say), with its frames where they can be made. */
export function refused(project: Project, message: string): Outcome {
  try {
    const frames = deriveFrames(project);
    const { S, t, truth } = targetsOf(project, frames);
    return { ok: false, message, placed: { project, derived: { ...frames, targetS: S, targetT: t }, truth } };
  } catch {
    return { ok: false, message };
  }
}

/** What an outcome places: the fit's project and frames, or a refusal's. */
export const placedOf = (outcome: Outcome): Placed | undefined => (outcome.ok ? outcome.solution : outcome.placed);

function interleave(X: Float64Array, Y: Float64Array): Float64Array {
  const out = new Float64Array(2 * X.length);
  for (let i = 0; i < X.length; i++) {
    out[2 * i] = X[i]!;
    out[2 * i + 1] = Y[i]!;
  }
  return out;
}

/**
 * A residual or tangency error under this share of the controls' extent is zero to rounding. A
 * fit that passes through its controls leaves the doubles' 1e-16 times its solve's condition:
 * measured 1.7e-15 of the extent (ling1978 on the Ling sample); the default model's smoothing
 * spline leaves a real 3.3e-8 there, and a map is read to 1e-5 of its width at best.
 */
const ROUNDING_SHARE = 1e-9;

/** The length (planar map units) under which `solution`'s residuals are zero to rounding: ROUNDING_SHARE of its enabled controls' extent, their box's diagonal. */
export function roundingFloor(solution: Solution): number {
  let x0 = Infinity,
    x1 = -Infinity,
    y0 = Infinity,
    y1 = -Infinity;
  for (const c of solution.derived.controls) {
    if (c.enabled === false) continue;
    x0 = Math.min(x0, c.X);
    x1 = Math.max(x1, c.X);
    y0 = Math.min(y0, c.Y);
    y1 = Math.max(y1, c.Y);
  }
  return x1 >= x0 ? ROUNDING_SHARE * Math.hypot(x1 - x0, y1 - y0) : 0;
}

/** Per-control residual and leave-one-out error (planar map units), where the model reports them. */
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
  const d = solution.diagnostics;
  if (d.model === "flightpath") {
    for (const c of d.details.controls) out.set(c.id, { residual: c.residual, leaveOneOut: c.leaveOneOut });
  }
  for (const c of solution.derived.controls) {
    if (out.has(c.id)) continue;
    const q = solution.fit.toMap(c.S, c.t);
    out.set(c.id, { residual: Math.hypot(q.X - c.X, q.Y - c.Y), leaveOneOut: NaN });
  }
  return out;
}
