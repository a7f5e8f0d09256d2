/** Every model but the default is fetched when a strip of the project is to be fitted by it (geometry/models.ts, loadModels). */
import { loadModels, loadsOnDemand, modelsLoaded } from "../../geometry";
import { stripsOf, type Project } from "../../state";
import { loadFailure, type Say } from "../lazy";

/** Set once the code could not be fetched: the fits are then refused (Diagnostics says why), not waited for again. */
let failed = false;

/** Does a strip of the project use a model fetched on demand (ling1978, tps, ...)? */
export const usesOnDemandModel = (project: Project): boolean => stripsOf(project).some((s) => loadsOnDemand(s.model));

/**
 * Must the project wait for the models' code? Then it is fetched, and `then` runs once it is
 * here; should it fail, that is said and `then` runs all the same (its fits refused).
 */
export function needsModels(project: Project, say: Say, then: () => void): boolean {
  if (failed || modelsLoaded() || !usesOnDemandModel(project)) return false;
  loadModels().then(then, (e: unknown) => {
    failed = true;
    say(loadFailure("models", e), true);
    then();
  });
  return true;
}
