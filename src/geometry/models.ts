import type { CompareDiagnostics, CompareMethod } from "./compare";
import { fitFlightpath, type FlightpathDiagnostics } from "./flightpath";
import type { Ling1978Diagnostics } from "./ling1978";
import type { onDemandModels } from "./on-demand-models";
import type { Similarity2Diagnostics } from "./similarity2";
import { givenProblem } from "./given";
import { magnitudeError } from "./magnitudes";
import { type Control, type Diagnostics, type FitOptions, FitError, type Transform } from "./types";

/**
 * Every model's diagnostics, told apart by `model`: `d.model === "flightpath"` narrows `d.details`
 * to flightpath's.
 */
export type ModelDiagnostics =
  FlightpathDiagnostics | Ling1978Diagnostics | Similarity2Diagnostics | CompareDiagnostics;

/** The Transform of each member of a union of diagnostics. */
type TransformOf<D> = D extends Diagnostics ? Transform<D> : never;

/** A fitted model, told apart by `model` (or by its diagnostics' `model`). */
export type ModelTransform = TransformOf<ModelDiagnostics>;

/** Fits a model to controls. */
export type FitFunction = (controls: readonly Control[], options?: FitOptions) => ModelTransform;

/**
 * The comparison methods' names, in compare/index.ts's order (tests/geometry/models-loading.test.ts
 * holds them to it).
 */
export const COMPARISON_METHODS: readonly CompareMethod[] = Object.freeze([
  "helmert",
  "affine",
  "polynomial1",
  "polynomial2",
  "polynomial3",
  "derenyi1974",
  "leberl1972",
  "tps",
]);

/**
 * The models whose code loads on demand, as proj4's does: every one but the default (the
 * published method, the similarity, the comparison methods). `loadModels()` fetches them before
 * the first fit of one: the command line, the workers and the tests load them first, the page
 * when one is chosen, so the page's first load goes without them (docs/performance.md, "First load").
 */
export const ON_DEMAND_MODELS: readonly string[] = Object.freeze(["ling1978", "similarity2", ...COMPARISON_METHODS]);

let onDemand: typeof onDemandModels | undefined;

/** Fetch the on-demand models' code (once). */
export async function loadModels(): Promise<void> {
  onDemand ??= (await import("./on-demand-models")).onDemandModels;
}

/** Whether the on-demand models can be fitted now. */
export const modelsLoaded = (): boolean => onDemand !== undefined;

/** Is this model's code loaded on demand (every model but the default)? */
export const loadsOnDemand = (name: string): boolean => ON_DEMAND_MODELS.includes(name);

/** An on-demand model's fit, through the loaded code: an Error (not a refusal) before loadModels. */
const onDemandFit =
  (name: keyof typeof onDemandModels): FitFunction =>
  (controls, options) => {
    if (!onDemand) throw new Error(`the model ${name} is not loaded yet (loadModels)`);
    return onDemand[name](controls, options);
  };

/** Every model by its command-line name: the default, the published method, the comparisons. */
export const MODELS: Readonly<Record<string, FitFunction>> = Object.freeze({
  flightpath: fitFlightpath,
  ...Object.fromEntries(ON_DEMAND_MODELS.map((name) => [name, onDemandFit(name as keyof typeof onDemandModels)])),
});

/** The model used when none is named. */
export const DEFAULT_MODEL = "flightpath";

/**
 * Fit the named model; an unknown name is a FitError listing the known ones, and so are
 * coordinates or a k beyond the magnitudes the arithmetic can carry (magnitudes.ts).
 */
export function fitModel(name: string, controls: readonly Control[], options: FitOptions = {}): ModelTransform {
  const fit = Object.hasOwn(MODELS, name) ? MODELS[name] : undefined;
  if (!fit) throw new FitError(`unknown model '${name}'; choose one of ${Object.keys(MODELS).join(", ")}`);
  const tooBig = magnitudeError(controls);
  if (tooBig) throw tooBig;
  const why = givenProblem(options);
  if (why) throw new FitError(why);
  return fit(controls, options);
}
