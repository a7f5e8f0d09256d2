/**
 * A project file read for the command line, and the strip a command works on: `--strip-id ID`,
 * implied when the project has one strip; its members' JSON paths as the file has them (version 2
 * `project.strips[i]`, earlier versions the one strip at the top).
 */
import { InputError, ProjectError, lineOfPath } from "../io";
import {
  onStrip,
  readProjectFile,
  stripCount,
  stripIdOf,
  stripNameOf,
  stripPath,
  stripsOf,
  type Project,
} from "../state";

/** A project file read: the project, its text and name, and its version (for JSON paths). */
export interface ProjectFile {
  readonly path: string;
  readonly text: string;
  readonly project: Project;
  readonly version: number;
}

/** The project with the strip chosen current, and the JSON path of that strip's members. */
export interface ChosenStrip {
  readonly file: ProjectFile;
  /** The project with the chosen strip current (every strip kept: the map frame is the project's). */
  readonly project: Project;
  readonly index: number;
  readonly id: string;
  /** The JSON path of a member of the chosen strip ("controls[2]", "line", "" for the strip itself). */
  at(member: string): string;
  /** An InputError on the line of a member of the chosen strip. */
  error(member: string, what: string): InputError;
}

/** The InputError for a JSON path of the project file (its line, or its parent's, or 1). */
export function atPath(file: ProjectFile | { path: string; text: string }, jsonPath: string, what: string): InputError {
  let path = jsonPath,
    line: number | undefined;
  while ((line = lineOfPath(file.text, path)) === undefined && path !== "") {
    const parent = path.replace(/(\.[^.[]+|\[[^\]]*\])$/, "");
    path = parent === path ? "" : parent;
  }
  return new InputError(file.path, line ?? 1, what);
}

/** Read a project file; its problems as the contract's one line (file, line, JSON path). */
export function readProjectForCli(path: string, text: string): ProjectFile {
  try {
    const { project, version } = readProjectFile(text);
    return { path, text, project, version };
  } catch (e) {
    if (e instanceof ProjectError) throw new InputError(path, e.line ?? 1, `${e.path}: ${e.what}`);
    throw e;
  }
}

/** The JSON path of member `member` of strip `index` (in stripsOf's order) as the file has it. */
export const memberPath = (file: ProjectFile, index: number, member: string): string =>
  stripPath(file.version, index, member);

/** An InputError on the line of a strip's member (or of its parent, where the member is absent). */
export const memberError = (file: ProjectFile, index: number, member: string, what: string): InputError =>
  atPath(file, memberPath(file, index, member), what);

/** The strips listed for a message: `S1 ("first pass"), S2`. */
export const stripList = (p: Project): string =>
  stripsOf(p)
    .map((s) => (s.strip.name !== undefined ? `${stripIdOf(s)} (${JSON.stringify(stripNameOf(s))})` : stripIdOf(s)))
    .join(", ");

/**
 * The strip `id` names (`--strip-id`), or the project's only strip. Refused on the line of the
 * strips: an id no strip has, or several strips and none named, listing the ids.
 */
export function chooseStripForCli(file: ProjectFile, id: string | undefined): ChosenStrip {
  const p = file.project;
  const n = stripCount(p);
  const stripsLine = (what: string) => atPath(file, file.version >= 2 ? "project.strips" : "project", what);
  if (id === undefined && n > 1)
    throw stripsLine(`the project has ${n} strips: name one with --strip-id (${stripList(p)})`);
  const strips = stripsOf(p);
  const index = id === undefined ? 0 : strips.findIndex((s) => stripIdOf(s) === id);
  if (index < 0) throw stripsLine(`--strip-id ${id}: the project has no such strip (its strips: ${stripList(p)})`);
  const chosenId = stripIdOf(strips[index]!);
  const at = (member: string) => memberPath(file, index, member);
  return {
    file,
    project: onStrip(p, chosenId)!,
    index,
    id: chosenId,
    at,
    error: (member, what) => atPath(file, at(member), what),
  };
}
