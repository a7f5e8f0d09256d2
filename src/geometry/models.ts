import { fitLing1978 } from "./ling1978";
import { fitSimilarity2 } from "./similarity2";
import { type Control, type FitOptions, FitError, type Transform } from "./types";

/** Fits a model to controls. */
export type FitFunction = (controls: readonly Control[], options?: FitOptions) => Transform;

/** Every model by its command-line name. */
export const MODELS: Readonly<Record<string, FitFunction>> = Object.freeze({
  ling1978: fitLing1978,
  similarity2: fitSimilarity2,
});

/** The model used when none is named. */
export const DEFAULT_MODEL = "ling1978";

/** Fit the named model; an unknown name is a FitError listing the known ones. */
export function fitModel(name: string, controls: readonly Control[], options: FitOptions = {}): Transform {
  const fit = Object.hasOwn(MODELS, name) ? MODELS[name] : undefined;
  if (!fit) throw new FitError(`unknown model '${name}'; choose one of ${Object.keys(MODELS).join(", ")}`);
  return fit(controls, options);
}
