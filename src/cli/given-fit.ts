/**
 * A strip's fit with the k and crab it gives, and the command line's warnings about them: a k or
 * crab the controls contradict (fixedContradicts), a crab the model has no use for (crabUnused).
 * transform and inverse (--controls and --project), rectify, geoloc and tracks all fit so.
 */
import {
  crabUnused,
  fitModel,
  fixedContradicts,
  givenOptions,
  type Control,
  type Given,
  type Transform,
} from "../geometry";

export function fitGiven(
  model: string,
  controls: readonly Control[],
  given: Given,
): { fit: Transform; cautions: string[] } {
  const options = givenOptions(given);
  const fit = fitModel(model, controls, options);
  const cautions = [fixedContradicts(model, controls, options, fit)?.text, crabUnused(model, options)].filter(
    (w): w is string => w !== undefined,
  );
  return { fit, cautions };
}
