import { readFileSync, readdirSync } from "node:fs";
import { join } from "node:path";
import { describe, expect, it } from "vitest";
import {
  InputError,
  MAX_CSV_LINE,
  MAX_JSON_DEPTH,
  ProjectError,
  decodeUtf8,
  guessMapping,
  parseCsv,
  readControls,
  readMapped,
  readPoints,
} from "../../src/io";
import { DEFAULT_MODEL, FitError, fitModel } from "../../src/geometry";
import { readProject } from "../../src/state";

/**
 * The bad-input corpus (tests/fixtures/bad/, described in INDEX.md): every file is refused with
 * the exact message (file, line or JSON path, what), and nothing is returned.
 */

const dir = new URL("../fixtures/bad/", import.meta.url).pathname;

type Reader = "controls" | "fit" | "targets" | "points" | "project";
const readers: Record<Reader, (text: string, file: string) => unknown> = {
  controls: (text, file) => readControls(parseCsv(text, file)),
  // Controls that read but that the fit refuses, on the line the command line names.
  fit: (text, file) => {
    const table = parseCsv(text, file);
    const { controls, lines } = readControls(table);
    try {
      return fitModel(DEFAULT_MODEL, controls);
    } catch (e) {
      if (!(e instanceof FitError)) throw e;
      throw new InputError(file, e.index === undefined ? table.headerLine : lines[e.index]!, e.message);
    }
  },
  targets: (text, file) => {
    const t = parseCsv(text, file);
    return readMapped(t, guessMapping(t.header).mapping, ["id", "col", "row"]);
  },
  points: (text, file) => readPoints(text, file),
  project: (text) => readProject(text),
};
const readerOf = (file: string): Reader =>
  file.startsWith("csv-") || (file.startsWith("encoding-") && file.endsWith(".csv"))
    ? "controls"
    : file.startsWith("fit-")
      ? "fit"
      : file.startsWith("targets-")
        ? "targets"
        : file.endsWith(".points")
          ? "points"
          : "project";

/** file -> [line, what]; a project file's `what` starts with its JSON path. */
const expected: Record<string, [number, string]> = {
  "csv-semicolon.csv": [1, "the header is ';'-separated; unbend reads comma-separated CSV"],
  "csv-tab.csv": [1, "the header is tab-separated; unbend reads comma-separated CSV"],
  "csv-missing-column.csv": [1, "missing column 't' (the header has: id, S, X, Y)"],
  "csv-column-twice.csv": [1, "column 'X' appears twice in the header"],
  "csv-text-in-number.csv": [3, "column S: 'ten' is not a number"],
  "csv-bom-text-in-number.csv": [3, "column X: 'one' is not a number"],
  "csv-crlf-short-row.csv": [4, "expected 5 fields as in the header, got 4"],
  "csv-blank-lines-duplicate-id.csv": [5, "id 'A' already used on line 2"],
  "csv-duplicate-id.csv": [4, "id 'B' already used on line 3"],
  "csv-unclosed-quote.csv": [3, "malformed CSV: quoted field unterminated"],
  "csv-empty.csv": [1, "no header row (the file is empty)"],
  "csv-only-comments.csv": [1, "no header row (the file is empty)"],
  "csv-empty-id.csv": [3, "empty id"],
  "csv-bad-enabled.csv": [3, "column enabled: 'maybe' is not one of 1, 0, true, false"],
  "csv-hex-number.csv": [2, "column S: '0x10' is not a number"],
  "csv-decimal-comma.csv": [2, "column S: '1,5' is not a number"],
  "fit-y-1e308.csv": [
    3,
    "control B: Y = 1e+308 is beyond ±1e100, the largest magnitude the fit can carry (it cubes differences of coordinates, and doubles overflow past 1.8e308)",
  ],
  "fit-tiny-s-spread.csv": [
    1,
    "the enabled controls' S values span only 3e-298, below 1e-100, the smallest spread the fit can carry (it cubes differences, and doubles lose every digit below 2.2e-308): give S and t (or the pixel sizes) in larger units",
  ],
  "targets-missing-row.csv": [1, "no column chosen for row (the header has: name, x_px, notes)"],
  "targets-text-in-row.csv": [3, "column y_px: 'twenty' is not a number"],
  "targets-duplicate-id.csv": [4, "id 'F1' already used on line 2"],
  "points-three-columns.points": [
    3,
    "expected at least 4 comma-separated columns (mapX, mapY, sourceX, sourceY), got 3",
  ],
  "points-old-tab-three-columns.points": [
    2,
    "expected at least 4 tab-separated columns (mapX, mapY, sourceX, sourceY), got 3",
  ],
  "points-text-in-number.points": [3, "column mapY: 'six' is not a number"],
  "points-no-header-words.points": [
    1,
    "'x' is neither a number nor the mapX of a .points header (mapX, mapY, sourceX, sourceY, ...)",
  ],
  "points-semicolon.points": [1, "expected comma- or tab-separated columns mapX, mapY, sourceX, sourceY"],
  "points-crs-late.points": [3, "a #CRS: line must come first, once"],
  "points-empty.points": [2, "no control points in the file"],
  "points-bad-enable.points": [2, "column enable: 'yes' is not 1 or 0"],
  "points-short-header.points": [
    1,
    "the header has 3 columns; a .points file has at least mapX, mapY, sourceX, sourceY",
  ],
  "project-wrong-format.json": [2, 'format: should be "unbend-project": this is not an unbend project'],
  "project-no-format.json": [1, "format: is missing: this is not an unbend project"],
  "project-newer-version.json": [
    3,
    "version: is 3: the file was made by a newer unbend (this one reads versions 0 to 2); update unbend to open it",
  ],
  "project-version-text.json": [3, 'version: should be a whole number, not "1"'],
  "project-missing-strip.json": [4, "project.strip: is missing"],
  "project-missing-control-map.json": [41, "project.controls[1].map: is missing"],
  "project-k-text.json": [7, "project.k: should be a finite number"],
  "project-control-map-text.json": [48, "project.controls[1].map[0]: should be a finite number"],
  "project-pair-of-three.json": [58, "project.targets[0].strip: should be a pair of numbers [a, b]"],
  "project-duplicate-control.json": [42, "project.controls[1].id: 'C1' is used twice"],
  "project-unknown-model.json": [
    6,
    "project.model: 'magic' is not a model (flightpath, ling1978, similarity2, helmert, affine, polynomial1, polynomial2, polynomial3, derenyi1974, leberl1972, tps)",
  ],
  "project-same-pixel-line.json": [9, "project.strip.line: the flight line's two points are the same pixel"],
  "project-long-name.json": [5, "project.name: is longer than 200 characters"],
  "project-bad-data-url.json": [
    26,
    "project.strip.image.data: should be a data: URL of an image, data:image/png;base64,...",
  ],
  "project-proto-key.json": [
    6,
    "project.__proto__: this key is not allowed in a project file (it could alter built-in objects)",
  ],
  "project-constructor-key.json": [
    31,
    "project.controls[0].constructor: this key is not allowed in a project file (it could alter built-in objects)",
  ],
  "project-not-json.json": [27, "file: is not JSON ("],
  "project-top-level-list.json": [1, "file: should be a JSON object (an unbend project file)"],
  "project-unexpected-token.json": [7, "file: is not JSON (unexpected token 'w' at line 7, column 9)"],
  "encoding-utf16le-bom.csv": [
    1,
    "the file is UTF-16 (little-endian, with a byte-order mark), not text in UTF-8; unbend reads UTF-8: save the file as UTF-8",
  ],
  "encoding-utf16be-no-bom.csv": [
    1,
    "the file is UTF-16 (big-endian, without a byte-order mark), not text in UTF-8; unbend reads UTF-8: save the file as UTF-8",
  ],
  "encoding-latin1.csv": [
    3,
    "byte 0xE9 is not UTF-8: the file looks like an 8-bit encoding such as Latin-1 (ISO-8859-1) or Windows-1252; unbend reads UTF-8: save the file as UTF-8",
  ],
  "encoding-nul.csv": [1, "the file holds NUL bytes: it is binary, not UTF-8 text"],
  "encoding-utf16le-bom.json": [
    1,
    "the file is UTF-16 (little-endian, with a byte-order mark), not text in UTF-8; unbend reads UTF-8: save the file as UTF-8",
  ],
  "encoding-latin1.json": [
    5,
    "byte 0xE9 is not UTF-8: the file looks like an 8-bit encoding such as Latin-1 (ISO-8859-1) or Windows-1252; unbend reads UTF-8: save the file as UTF-8",
  ],
  "project-v0-text-in-S.json": [9, "project.controls[0].S: should be a finite number"],
  "project-pixel-size-1e-300.json": [
    8,
    "project.strip.line: a pixel size of 1e-300 is outside 1e-100 to 1e100, the magnitudes the fit can carry (it cubes them, and doubles overflow past 1.8e308 and lose every digit below 2.2e-308)",
  ],
  "project-duplicate-key.json": [
    7,
    "project.model: is given twice (lines 6 and 7): JSON keeps only the last silently, so the file is refused",
  ],
  "project-control-lat-91.json": [52, "project.controls[1].map[1]: 91 is not a latitude (-90 to 90)"],
  "project-control-lon-1e300.json": [
    39,
    "project.controls[0].map[0]: 1e+300 is not a longitude (-360 to 360: one turn either way of Greenwich, room for one written unwrapped across 180)",
  ],
  "project-target-truth-lon-400.json": [66, "project.targets[0].truth[0]: -400 is not a longitude (-360 to 360"],
  "project-v2-strip-id-twice.json": [71, "project.strips[1].id: 'S1' is used twice"],
  "project-v2-strip-without-id.json": [70, "project.strips[1].id: is missing: with several strips each needs an id"],
  "project-v2-current-not-a-strip.json": [11, "project.current: 'S9' is not a strip's id (S1, S2)"],
  "project-v2-no-strips.json": [11, "project.strips: should hold one strip at least"],
  "project-v2-marks-not-increasing.json": [
    98,
    "project.strips[1].time.marks[2].S: should be greater than the mark before's (50): marks run in increasing S",
  ],
  "project-v2-marks-time-backwards.json": [
    95,
    "project.strips[1].time.marks[1].time: should be later than the mark before's (2024-03-02T06:00Z): the film runs forward in time",
  ],
  "project-v2-time-no-zone.json": [
    31,
    "project.strips[0].time.end: '2024-03-01 06:20' has no time zone: add Z for UTC or the offset, e.g. 2024-03-01 06:20Z or 2024-03-01 06:20-08:00",
  ],
  "project-v2-start-and-marks.json": [102, "project.strips[1].time.start: give start and end, or marks, not both"],
  "project-v2-end-missing.json": [
    29,
    "project.strips[0].time.end: is missing (give start and end, or marks at chosen S)",
  ],
  "project-v2-floe-twice.json": [
    140,
    "project.strips[1].targets[1].floe: 'F1' is target T1's floe already: a floe is one point on a strip",
  ],
  "project-v2-strip-model-unknown.json": [
    73,
    "project.strips[1].model: 'magic' is not a model (flightpath, ling1978, similarity2, helmert, affine, polynomial1, polynomial2, polynomial3, derenyi1974, leberl1972, tps)",
  ],
  "project-v2-strip-line-same-pixel.json": [
    74,
    "project.strips[1].line: the flight line's two points are the same pixel",
  ],
  "project-duplicate-controls.json": [
    53,
    "project.controls: is given twice (lines 27 and 53): JSON keeps only the last silently, so the file is refused",
  ],
  "map-tile-url-not-http.json": [
    27,
    "project.map.tiles.url: the tile URL should start with http:// or https:// (got 'ftp://tiles.example.org/{z}/{x}/{y}.png')",
  ],
  "map-tile-url-javascript.json": [
    27,
    "project.map.tiles.url: the tile URL should start with http:// or https:// (got 'javascript:alert(1)//{z}/{x}/{y}')",
  ],
  "map-tile-url-no-xyz.json": [
    27,
    "project.map.tiles.url: the tile URL lacks {y} (an XYZ template looks like https://host/{z}/{x}/{y}.png)",
  ],
  "map-unknown-epsg.json": [25, "project.map.crs: EPSG:9999 is not one this app knows offline"],
  "map-malformed-proj.json": [25, "project.map.crs: the proj string could not be read"],
  "map-longlat-crs.json": [25, "project.map.crs: EPSG:4326 is lon/lat, not a projected CRS"],
  "map-zero-km-per-unit.json": [25, "project.map.kmPerUnit: should be positive"],
  "map-latlong-proj.json": [25, "project.map.crs: +proj=latlong is lon/lat, not a projected CRS"],
  "map-geocent-proj.json": [25, "project.map.crs: +proj=geocent is Earth-centred X, Y, Z, not a map projection"],
  "map-utm-zone-99.json": [
    25,
    "project.map.crs: the proj string is not right: +zone=99: should be a UTM zone, a whole number 1 to 60",
  ],
  "map-lat-ts-95.json": [
    25,
    "project.map.crs: the proj string is not right: +lat_ts=95: should be a latitude, -90 to 90",
  ],
  "map-proj-text-number.json": [25, "project.map.crs: the proj string is not right: +lat_0=abc: 'abc' is not a number"],
  "map-proj-zero-to-meter.json": [
    25,
    "project.map.crs: the proj string is not right: +to_meter=0: should be a unit's length in metres, 1e-6 to 1e6",
  ],
  "map-proj-trailing-junk.json": [
    25,
    "project.map.crs: the proj string is not right: 'junk' is not a parameter: each one is written +name or +name=value",
  ],
};

/** Read; return what was returned (must be nothing) and what was thrown. */
function attempt(reader: Reader, text: string, file: string): { returned: unknown; error: unknown } {
  let returned: unknown;
  try {
    returned = readers[reader](text, file);
  } catch (error) {
    return { returned, error };
  }
  return { returned, error: undefined };
}

/** Decode the bytes as UTF-8 (decodeUtf8), then read. */
function attemptDecoded(reader: Reader, bytes: Uint8Array, file: string): { returned: unknown; error: unknown } {
  try {
    return attempt(reader, decodeUtf8(bytes, file), file);
  } catch (error) {
    return { returned: undefined, error };
  }
}

describe("bad-input corpus", () => {
  // Strip scans and raster projects are rectify's and geoloc's: tests/cli/raster-refusals.test.ts reads them.
  const files = readdirSync(dir)
    .filter((f) => f !== "INDEX.md" && !f.startsWith("scan-") && !f.startsWith("raster-"))
    .sort();

  it("has at least 30 files, each with an expectation and a line in INDEX.md", () => {
    expect(files.length).toBeGreaterThanOrEqual(30);
    expect(files).toEqual(Object.keys(expected).sort());
    const index = readFileSync(join(dir, "INDEX.md"), "utf8");
    for (const f of files) expect(index).toContain(`\`${f}\``);
  });

  it.each(Object.entries(expected))("%s", (file, [line, what]) => {
    const reader = readerOf(file);
    // encoding-*: the bytes as the command line reads them, decoded before the reader sees any text.
    const bytes = readFileSync(join(dir, file));
    const { returned, error } = file.startsWith("encoding-")
      ? attemptDecoded(reader, bytes, file)
      : attempt(reader, bytes.toString("utf8"), file);
    expect(returned).toBeUndefined();
    if (reader === "project" && !file.startsWith("encoding-")) {
      expect(error).toBeInstanceOf(ProjectError);
      const e = error as ProjectError;
      expect(`${e.path}: ${e.what}`.startsWith(what)).toBe(true);
      expect(e.line).toBe(line);
    } else {
      expect(error).toBeInstanceOf(InputError);
      expect(error).toEqual(new InputError(file, line, what));
    }
  });

  it("a 10 MB line (generated): refused on its line, not parsed", () => {
    const text = `id,S,t,X,Y\nA,0,0,0,0\nB,${"1".repeat(10 * 1024 * 1024)},0,0,0\n`;
    for (const reader of ["controls", "targets"] as const) {
      const { returned, error } = attempt(reader, text, "huge.csv");
      expect(returned).toBeUndefined();
      expect(error).toEqual(
        new InputError("huge.csv", 3, `line is longer than ${MAX_CSV_LINE} characters (is this a CSV file?)`),
      );
    }
    const { returned, error } = attempt("points", `1,2,3,${"4".repeat(10 * 1024 * 1024)}\n`, "huge.points");
    expect(returned).toBeUndefined();
    expect(error).toEqual(new InputError("huge.points", 1, "line is longer than 100000 characters"));
  });

  it("50 MB of [[[[ (generated): a message, not a stack overflow", () => {
    const text = "[".repeat(50 * 1024 * 1024);
    const { returned, error } = attempt("project", text, "deep.json");
    expect(returned).toBeUndefined();
    expect(error).toEqual(new ProjectError("file", `nests lists or objects deeper than ${MAX_JSON_DEPTH} levels`, 1));
    // Deep but closed, inside a real member; and the bracket inside a string does not count.
    const nested = `{"format": "unbend-project", "version": 1, "project": {"name": "[[[[", "x": ${"[".repeat(100)}${"]".repeat(100)}}}`;
    expect(attempt("project", nested, "deep.json").error).toEqual(
      new ProjectError("file", `nests lists or objects deeper than ${MAX_JSON_DEPTH} levels`, 1),
    );
  });
});
