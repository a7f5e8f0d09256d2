/** Why a Data menu export cannot be written now: the menu shows it beside the item before its actions are fetched. */
import { PLANAR_GEOJSON } from "../../io";
import type { Project } from "../../state";
import type { Solution } from "../fit/fitting";
import type { Pyramid } from "../image/messages";

/** Why a project's targets cannot be GeoJSON (a planar map), or undefined when they can. */
export const geoJsonProblem = (p: Project): string | undefined =>
  p.map.kind === "geographic" ? undefined : PLANAR_GEOJSON;

/** Why the rectified strip cannot be exported now (no fit, a refused fit, no strip image decoded), or undefined. */
export function geoTiffProblem(project: Project, solution: Solution | undefined, pyramid: Pyramid | undefined) {
  if (!project.strip.image) return "the project has no strip image: open one on the strip pane first";
  if (!solution) return "no fit yet: add controls until the model fits";
  if (solution.project !== project) return "the fit was refused (Diagnostics says what the model needs)";
  if (!pyramid?.complete || pyramid.width !== project.strip.image.width)
    return "the strip image is not decoded in this page yet";
  return undefined;
}
