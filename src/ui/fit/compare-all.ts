/** Every model on the controls, the comparison methods fetched first (in the worker, or here where no worker starts). */
import {
  COMPARISON_METHODS,
  MODELS,
  compareModels,
  isComparison,
  loadComparisons,
  type ModelReport,
} from "../../geometry";
import { loadFailure } from "../lazy";
import type { CompareRequest } from "./compare-worker";

/**
 * Every model compared (compareModels). Should the comparison methods' code fail to load, the
 * other models are compared all the same and each comparison method's row says why it is not.
 */
export async function compareAll({ controls, known, options }: CompareRequest): Promise<ModelReport[]> {
  try {
    await loadComparisons();
  } catch (e) {
    const refused = loadFailure("comparison methods", e);
    const others = Object.keys(MODELS).filter((m) => !isComparison(m));
    return [
      ...compareModels(controls, known, others, options),
      ...COMPARISON_METHODS.map((model) => ({ model, refused, warnings: [], condition: NaN })),
    ];
  }
  return compareModels(controls, known, undefined, options);
}
