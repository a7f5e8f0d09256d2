/** The models fetched on demand (models.ts, loadModels): the published method, the similarity, the comparison methods. */
import { compareMethods } from "./compare";
import { fitLing1978 } from "./ling1978";
import { fitSimilarity2 } from "./similarity2";

/** Every model but the default, by its command-line name. */
export const onDemandModels = Object.freeze({
  ling1978: fitLing1978,
  similarity2: fitSimilarity2,
  ...compareMethods,
});
