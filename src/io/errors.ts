/** Bad input from a file: names the file and, where there is one, the 1-based line. */
export class InputError extends Error {
  override readonly name = "InputError";
  constructor(
    readonly file: string,
    readonly line: number,
    readonly what: string,
  ) {
    super(`${file}:${line}: ${what}`);
  }
}

/**
 * A problem in a project file, with the JSON path of the field ("project.controls[2].map") and,
 * when the file's text is at hand, the 1-based line the field starts on.
 */
export class ProjectError extends Error {
  override readonly name = "ProjectError";
  constructor(
    readonly path: string,
    readonly what: string,
    readonly line?: number,
  ) {
    super(`${path}: ${what}`);
  }
}
