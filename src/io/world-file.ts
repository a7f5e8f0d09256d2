import { InputError } from "./errors";

/** A world file's six numbers in file order: A, D, B, E, C, F (see crs/placement). */
export type WorldNumbers = readonly [number, number, number, number, number, number];

/** What each of the six lines is, for messages. */
const WORLD_LINES = [
  "A (X per column)",
  "D (Y per column)",
  "B (X per row)",
  "E (Y per row)",
  "C (X of pixel 0,0's centre)",
  "F (Y of pixel 0,0's centre)",
] as const;

/** A plain decimal or exponent number, as world files write them (no thousands separators, no units). */
const NUMBER = /^[+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?$/;

/**
 * Parse a world file (.tfw, .jgw, .pgw, .wld): six numbers, one a line, in the order A, D, B,
 * E, C, F. Blank lines at the end are allowed; anything else is an InputError naming the file
 * and line. A placement whose determinant A*E - B*D is 0 (the image on a line) is refused.
 *
 * @example parseWorldFile("0.1\n0\n0\n-0.1\n-15.95\n114.95\n", "map.pgw") // [0.1, 0, 0, -0.1, -15.95, 114.95]
 */
export function parseWorldFile(text: string, file: string): WorldNumbers {
  const lines = text.replace(/^\uFEFF/, "").split(/\r\n|\r|\n/);
  while (lines.length && lines.at(-1)!.trim() === "") lines.pop();
  const values: number[] = [];
  lines.forEach((raw, i) => {
    const line = i + 1,
      s = raw.trim();
    if (i >= 6)
      throw new InputError(
        file,
        line,
        `a world file has six lines (A, D, B, E, C, F); this one goes on with '${s.slice(0, 40)}'`,
      );
    if (s === "") throw new InputError(file, line, `is empty; expected ${WORLD_LINES[i]}`);
    if (!NUMBER.test(s))
      throw new InputError(file, line, `'${s.slice(0, 40)}' is not a number; expected ${WORLD_LINES[i]}`);
    values.push(Number(s));
  });
  if (values.length < 6)
    throw new InputError(
      file,
      values.length + 1,
      `the file ends after ${values.length} number${values.length === 1 ? "" : "s"}; a world file has six (A, D, B, E, C, F)`,
    );
  return checkWorld(values as unknown as WorldNumbers, file);
}

/**
 * Six typed numbers (as text, in world-file order) checked like a world file's lines; `what`
 * names them in messages ("the typed world file").
 */
export function parseWorldNumbers(fields: readonly string[], what: string): WorldNumbers {
  return parseWorldFile(fields.join("\n"), what);
}

function checkWorld(w: WorldNumbers, file: string): WorldNumbers {
  const bad = w.findIndex((v) => !Number.isFinite(v));
  if (bad >= 0) throw new InputError(file, bad + 1, `${WORLD_LINES[bad]} is not a finite number`);
  const [A, D, B, E] = w;
  if (A * E - B * D === 0) throw new InputError(file, 1, "places the image on a line: A*E - B*D is 0");
  return w;
}

/** A world file's text for six numbers (shortest round-trip form, one a line). */
export const formatWorldFile = (w: WorldNumbers): string => w.map((v) => String(v)).join("\n") + "\n";

/** File name endings that are world files. */
export const WORLD_FILE_EXTENSIONS = [".tfw", ".tifw", ".jgw", ".jpgw", ".pgw", ".pngw", ".wld", ".wpw"] as const;

export const isWorldFileName = (name: string): boolean =>
  WORLD_FILE_EXTENSIONS.some((e) => name.toLowerCase().endsWith(e));
