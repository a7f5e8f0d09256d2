/** A sample shipped as a project file (the Chukchi strip): part of the first load, unlike the Ling table's CSV reader. */
import { readProject } from "../state";
import type { Sample } from "./sample";

/** A sample shipped as a project file (the Chukchi strip). */
export function readSampleProject(text: string): Sample {
  const project = readProject(text);
  return { name: project.name, project };
}
