/**
 * A project file read and fitted for the raster commands (rectify, geoloc): its problems as the
 * contract's one-line errors on the project's file and line, as transform --project reports them
 * (project-mode.ts; kept apart so the two commands can change on their own).
 */
import { FitError, givenOver, type Given, type Transform } from "../geometry";
import { InputError, lineOfPath } from "../io";
import { deriveFrames, givenOf, type Project } from "../state";
import { chooseStripForCli, readProjectForCli, type ChosenStrip } from "./strip-choice";
import { fitGiven } from "./given-fit";

export interface FittedProject {
  readonly path: string;
  readonly text: string;
  /** The project with the chosen strip current. */
  readonly project: Project;
  /** The strip chosen (--strip-id, or the only one), with its members' JSON paths. */
  readonly strip: ChosenStrip;
  readonly frames: ReturnType<typeof deriveFrames>;
  readonly model: string;
  readonly fit: Transform;
  /** The command line's warnings about what was given: a k or crab the controls contradict, a crab the model has no use for. */
  readonly cautions: readonly string[];
}

/** The InputError for a JSON path of the project file (its line where it can be found). */
export const atPath = (path: string, text: string, jsonPath: string, what: string): InputError =>
  new InputError(path, lineOfPath(text, jsonPath) ?? 1, what);

export function fitProjectFile(
  path: string,
  text: string,
  model?: string,
  given: Given = {},
  stripId?: string,
): FittedProject {
  const strip = chooseStripForCli(readProjectForCli(path, text), stripId);
  const project = strip.project;
  let frames: ReturnType<typeof deriveFrames>;
  try {
    frames = deriveFrames(project);
  } catch (e) {
    throw atPath(path, text, "project.map", `project.map: ${e instanceof Error ? e.message : String(e)}`);
  }
  const name = model ?? project.model;
  try {
    const { fit, cautions } = fitGiven(name, frames.controls, givenOver(givenOf(project), given));
    return { path, text, project, strip, frames, model: name, fit, cautions };
  } catch (e) {
    if (e instanceof FitError)
      throw strip.error(e.index === undefined ? "controls" : `controls[${e.index}]`, e.message);
    throw e;
  }
}
