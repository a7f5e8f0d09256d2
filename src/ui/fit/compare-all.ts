/** Every model on the controls, the models but the default fetched first (in the worker, or here where no worker starts). */
import { MODELS, ON_DEMAND_MODELS, compareModels, loadModels, loadsOnDemand, type ModelReport } from "../../geometry";
import { loadFailure } from "../lazy";
import type { CompareRequest } from "./compare-worker";

/**
 * Every model compared (compareModels). Should the on-demand models' code fail to load, the
 * default is compared all the same and each other model's row says why it is not.
 */
export async function compareAll({ controls, known, options }: CompareRequest): Promise<ModelReport[]> {
  try {
    await loadModels();
  } catch (e) {
    const refused = loadFailure("models", e);
    const here = Object.keys(MODELS).filter((m) => !loadsOnDemand(m));
    return [
      ...compareModels(controls, known, here, options),
      ...ON_DEMAND_MODELS.map((model) => ({ model, refused, warnings: [], condition: NaN })),
    ];
  }
  return compareModels(controls, known, undefined, options);
}
