import { compareMethods } from "./compare";
import { fitFlightpath } from "./flightpath";
import { fitLing1978 } from "./ling1978";
import { fitSimilarity2 } from "./similarity2";
import { type Control, type FitOptions, FitError, type Transform } from "./types";

/** Fits a model to controls. */
export type FitFunction = (controls: readonly Control[], options?: FitOptions) => Transform;

/** Every model by its command-line name: the default, the published method, the comparisons. */
export const MODELS: Readonly<Record<string, FitFunction>> = Object.freeze({
  flightpath: fitFlightpath,
  ling1978: fitLing1978,
  similarity2: fitSimilarity2,
  ...compareMethods,
});

/** The model used when none is named. */
export const DEFAULT_MODEL = "flightpath";

/** Fit the named model; an unknown name is a FitError listing the known ones. */
export function fitModel(name: string, controls: readonly Control[], options: FitOptions = {}): Transform {
  const fit = Object.hasOwn(MODELS, name) ? MODELS[name] : undefined;
  if (!fit) throw new FitError(`unknown model '${name}'; choose one of ${Object.keys(MODELS).join(", ")}`);
  return fit(controls, options);
}
