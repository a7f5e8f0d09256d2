/** A new project of a person's own: empty, its map planar in km unless asked otherwise. */
import { DEFAULT_MODEL } from "../geometry";
import { IDENTITY_LINE } from "../strip";
import { OSM_TILES, type MapSetup, type Project } from "./project";
import { stripsOf } from "./strips";

/** A new project's map when nothing else is asked: planar, one unit a kilometre (the page says so). */
export const KM_MAP: MapSetup = { kind: "planar", kmPerUnit: 1, units: "km" };

/** A geographic map as a new project starts it: a local projection about the controls, OpenStreetMap's tiles. */
export const GEOGRAPHIC_MAP: MapSetup = { kind: "geographic", crs: "", tiles: OSM_TILES };

/**
 * An empty project: no strip image, no controls, no targets, the default model, and a
 * placeholder flight line that the first strip image replaces (see keepsLine).
 */
export function emptyProject(name: string, map: MapSetup = KM_MAP): Project {
  return { name, model: DEFAULT_MODEL, strip: { line: IDENTITY_LINE }, map, controls: [], targets: [] };
}

/** Still as emptyProject made it, whatever its map: no strip image, no controls, no targets, on any strip. */
export const isEmptyProject = (p: Project): boolean =>
  stripsOf(p).every((s) => s.strip.image === undefined && s.controls.length === 0 && s.targets.length === 0);
