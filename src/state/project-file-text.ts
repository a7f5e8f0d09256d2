/**
 * A project from a file's text: the byte-order mark, the JSON, the line of a problem's JSON path,
 * and, in the page, waiting for the projection library a proj string's CRS is read through.
 */
import { lineOfPath, parseJsonSafely, ProjectError } from "../io";
import { loadProjections, projectionsLoaded, ProjectionsLoading, resolveCrs } from "../crs";
import type { Project } from "./project";
import { readProjectFileData, type ReadProject } from "./project-file";

const isObj = (x: unknown): x is Record<string, unknown> => typeof x === "object" && x !== null && !Array.isArray(x);

/**
 * A project from a file's text, with the repairs made on opening and the file's version.
 * Refuses, with a ProjectError naming the JSON path and the line: text that is not JSON,
 * nesting too deep, `__proto__`/`constructor` keys, and anything the schema does not accept.
 * Nothing partial is ever returned.
 */
export function readProjectFile(file: string): ReadProject {
  const text = withoutBom(file);
  return located(text, () => readProjectFileData(parseJsonSafely(text)));
}

/**
 * readProjectFile where the projection library loads on demand (the page): a file whose map CRS
 * is a proj string is checked through proj4, so when proj4 is not here yet the reading waits for
 * it (`waiting` is called first, to say so) instead of refusing the file. Rejects as
 * readProjectFile does, or with ProjectionsUnavailable when proj4 could not be loaded.
 */
export async function readProjectFileLoading(file: string, waiting?: () => void): Promise<ReadProject> {
  const text = withoutBom(file);
  const data = located(text, () => parseJsonSafely(text));
  if (waitsForProjections(data)) {
    waiting?.();
    try {
      await loadProjections();
    } catch (e) {
      throw new ProjectionsUnavailable(e);
    }
  }
  return located(text, () => readProjectFileData(data));
}

/** proj4 could not be loaded (offline, the server gone) for a file whose map CRS is a proj string. */
export class ProjectionsUnavailable extends Error {
  override readonly name = "ProjectionsUnavailable";
  constructor(cause: unknown) {
    super(
      `its map's CRS is a proj string, which is read through the projection library, and the library could not be loaded (${cause instanceof Error ? cause.message : String(cause)}); reload the page to try again`,
      { cause },
    );
  }
}

/** Would the schema put off a parsed file's map CRS until proj4 is here? A proj string while proj4 loads (resolveCrs). */
function waitsForProjections(data: unknown): boolean {
  if (projectionsLoaded() || !isObj(data) || !isObj(data.project) || !isObj(data.project.map)) return false;
  const crs = data.project.map.crs;
  return typeof crs === "string" && resolveCrs(crs) instanceof ProjectionsLoading;
}

/** A UTF-8 byte-order mark is not part of the JSON (RFC 8259 section 8.1 lets a reader ignore it). */
const withoutBom = (file: string): string => (file.startsWith("\ufeff") ? file.slice(1) : file);

/** f's answer; a ProjectError it throws without a line gets the line of its JSON path in `text`. */
function located<T>(text: string, f: () => T): T {
  try {
    return f();
  } catch (e) {
    if (!(e instanceof ProjectError) || e.line !== undefined) throw e;
    // A missing member has no line of its own: name its parent's.
    let path = e.path,
      line: number | undefined;
    while ((line = path === "file" ? 1 : lineOfPath(text, path)) === undefined) {
      const parent = path.replace(/(\.[^.[]+|\[[^\]]*\])$/, "");
      path = parent === path || parent === "" ? "file" : parent;
    }
    throw new ProjectError(e.path, e.what, line);
  }
}

/** A project from a file's text (readProjectFile without the repairs). */
export const readProject = (file: string): Project => readProjectFile(file).project;
