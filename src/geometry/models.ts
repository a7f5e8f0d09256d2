import type { CompareDiagnostics, CompareMethod, compareMethods } from "./compare";
import { fitFlightpath, type FlightpathDiagnostics } from "./flightpath";
import { fitLing1978, type Ling1978Diagnostics } from "./ling1978";
import { fitSimilarity2, type Similarity2Diagnostics } from "./similarity2";
import { magnitudeError, scaleMagnitudeProblem } from "./magnitudes";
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
 * The comparison methods' names, in compare/index.ts's order. Their code loads on demand, as
 * proj4's does: `loadComparisons()` before the first fit of one (the command line, the workers
 * and the tests load them first; the page when one is chosen), so the page's first load goes
 * without them (docs/performance.md, "First load").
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

let comparisons: typeof compareMethods | undefined;

/** Fetch the comparison methods' code (once). */
export async function loadComparisons(): Promise<void> {
  comparisons ??= (await import("./compare")).compareMethods;
}

/** Whether the comparison methods can be fitted now. */
export const comparisonsLoaded = (): boolean => comparisons !== undefined;

/** Is this model's code loaded on demand (a comparison method)? */
export const isComparison = (name: string): boolean => (COMPARISON_METHODS as readonly string[]).includes(name);

/** A comparison method's fit, through the loaded code: an Error (not a refusal) before loadComparisons. */
const comparison =
  (name: CompareMethod): FitFunction =>
  (controls, options) => {
    if (!comparisons) throw new Error(`the comparison method ${name} is not loaded yet (loadComparisons)`);
    return comparisons[name](controls, options);
  };

/** Every model by its command-line name: the default, the published method, the comparisons. */
export const MODELS: Readonly<Record<string, FitFunction>> = Object.freeze({
  flightpath: fitFlightpath,
  ling1978: fitLing1978,
  similarity2: fitSimilarity2,
  ...Object.fromEntries(COMPARISON_METHODS.map((name) => [name, comparison(name)])),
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
  const kWhy = options.k === undefined ? undefined : scaleMagnitudeProblem(options.k);
  if (kWhy) throw new FitError(`k = ${kWhy}`);
  return fit(controls, options);
}
