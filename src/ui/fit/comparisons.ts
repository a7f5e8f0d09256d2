/** The comparison methods' code, fetched when a strip of the project is to be fitted by one (geometry/models.ts). */
import { comparisonsLoaded, isComparison, loadComparisons } from "../../geometry";
import { stripsOf, type Project } from "../../state";
import { loadFailure, type Say } from "../lazy";

/** Set once the code could not be fetched: the fits are then refused (Diagnostics says why), not waited for again. */
let failed = false;

/** Does a strip of the project use a comparison method (helmert, tps, ...)? */
export const usesComparison = (project: Project): boolean => stripsOf(project).some((s) => isComparison(s.model));

/**
 * Must the project wait for the comparison methods' code? Then it is fetched, and `then` runs once
 * it is here; should it fail, that is said and `then` runs all the same (its fits refused).
 */
export function needsComparisons(project: Project, say: Say, then: () => void): boolean {
  if (failed || comparisonsLoaded() || !usesComparison(project)) return false;
  loadComparisons().then(then, (e: unknown) => {
    failed = true;
    say(loadFailure("comparison methods", e), true);
    then();
  });
  return true;
}
