/// <reference lib="webworker" />
import { loadProjections } from "../../crs";
import { loadsOnDemand, loadModels } from "../../geometry";
import type { Project } from "../../state";
import { fullFit } from "./full-fit";
import { serve } from "./latest-worker";

/**
 * The full flightpath fit, with every leave-one-out refit and the smoothing chosen by
 * cross-validation and restricted likelihood: tens to hundreds of milliseconds, so here, where
 * it cannot hold up a frame. The page refits with the choices it returns in a millisecond.
 */
serve(self, async (project: Project) => {
  if (project.map.kind === "geographic") await loadProjections();
  if (loadsOnDemand(project.model)) await loadModels();
  return fullFit(project);
});
