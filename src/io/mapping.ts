import { restoreFormula, type CsvTable } from "./csv";
import { checkFieldCount } from "./csv-rows";
import { InputError } from "./errors";
import { parseNumber } from "./table";

/**
 * CSV files of controls or targets with columns named however their author named them: a
 * mapping from what unbend needs (id, col, row, X, Y, lon, lat, ...) to the file's column names.
 */

export const NUMERIC_FIELDS = ["col", "row", "S", "t", "X", "Y", "lon", "lat"] as const;
/** A target's true map position (planar X, Y or lon, lat), where it is known: a row may leave them empty. */
export const TRUTH_FIELDS = ["trueX", "trueY", "trueLon", "trueLat"] as const;
export const TEXT_FIELDS = ["id", "label", "floe", "time"] as const;
export type NumericField = (typeof NUMERIC_FIELDS)[number] | (typeof TRUTH_FIELDS)[number];
export type Field = (typeof TEXT_FIELDS)[number] | NumericField | "enabled";

/** Which column (by its header name) holds each field. */
export type ColumnMapping = Partial<Record<Field, string>>;

/** Common names, in order of preference; the first pass matches case exactly (x: pixel, X: easting). */
const SYNONYMS: Readonly<Record<Field, readonly string[]>> = {
  id: ["id", "name", "label", "point", "pid", "fid"],
  label: ["label", "description", "desc", "note"],
  floe: ["floe", "floe_id", "floeid", "floe id"],
  time: ["time", "datetime", "timestamp", "date"],
  col: [
    "col",
    "column",
    "x",
    "px",
    "pixel_x",
    "pixelx",
    "pixel x",
    "x_px",
    "x_pixel",
    "image_x",
    "img_x",
    "sourcex",
    "source_x",
  ],
  row: ["row", "y", "py", "pixel_y", "pixely", "pixel y", "y_px", "y_pixel", "image_y", "img_y", "line"],
  S: ["S", "along", "along_track"],
  t: ["t", "across", "cross_track", "across_track"],
  X: ["X", "easting", "east", "e", "mapx", "map_x", "x_map"],
  Y: ["Y", "northing", "north", "n", "mapy", "map_y", "y_map"],
  lon: ["lon", "longitude", "long", "lng", "lon_deg"],
  lat: ["lat", "latitude", "lat_deg"],
  enabled: ["enabled", "enable", "use", "active"],
  trueX: ["true_X", "truth_X", "X_true", "true X", "trueX"],
  trueY: ["true_Y", "truth_Y", "Y_true", "true Y", "trueY"],
  trueLon: ["true_lon", "truth_lon", "lon_true", "true lon", "trueLon"],
  trueLat: ["true_lat", "truth_lat", "lat_true", "true lat", "trueLat"],
};
const ORDER: readonly Field[] = [
  "id",
  "label",
  "floe",
  "time",
  "trueX",
  "trueY",
  "trueLon",
  "trueLat",
  "col",
  "row",
  "S",
  "t",
  "X",
  "Y",
  "lon",
  "lat",
  "enabled",
];

/**
 * A guess at the mapping from a header, and which of `required` it could not find. A column is
 * given to one field at most; `label` is left to `id` when it is the only name-like column.
 *
 * @example guessMapping(["Name", "x_px", "y_px", "Easting", "Northing"], ["id", "col", "row", "X", "Y"])
 * // { mapping: { id: "Name", col: "x_px", row: "y_px", X: "Easting", Y: "Northing" }, missing: [] }
 */
export function guessMapping(
  header: readonly string[],
  required: readonly Field[] = [],
): { mapping: ColumnMapping; missing: Field[] } {
  const names = header.map((h) => h.trim());
  const used = new Set<number>(),
    mapping: ColumnMapping = {};
  const pass = (same: (a: string, b: string) => boolean) => {
    for (const field of ORDER) {
      if (mapping[field] !== undefined) continue;
      for (const syn of SYNONYMS[field]) {
        const i = names.findIndex((h, j) => !used.has(j) && same(h, syn));
        if (i !== -1) {
          mapping[field] = names[i]!;
          used.add(i);
          break;
        }
      }
    }
  };
  pass((a, b) => a === b);
  pass((a, b) => a.toLowerCase() === b.toLowerCase());
  return { mapping, missing: required.filter((f) => mapping[f] === undefined) };
}

/**
 * Does a header look like control pairs (a pixel and a map position each: col, row and X, Y or
 * lon, lat found by guessMapping) rather than targets (pixels only, perhaps a true position)?
 *
 * @example holdsControls(["name", "pixel_x", "pixel_y", "easting", "northing"]) // true
 * @example holdsControls(["id", "col", "row", "true_X", "true_Y"]) // false
 */
export function holdsControls(header: readonly string[]): boolean {
  const planar = guessMapping(header, ["col", "row", "X", "Y"]).missing.length === 0;
  return planar || guessMapping(header, ["col", "row", "lon", "lat"]).missing.length === 0;
}

/** A row read through a mapping: the fields it maps, numbers parsed, with its line. */
export interface MappedRow {
  readonly line: number;
  readonly id?: string;
  readonly label?: string;
  /** A target's floe id: within one file (one strip) a floe is on one row at most. */
  readonly floe?: string;
  readonly time?: string;
  readonly enabled: boolean;
  readonly values: Readonly<Partial<Record<NumericField, number>>>;
}

const TRUE = new Set(["1", "true", "yes"]),
  FALSE = new Set(["0", "false", "no"]);

/**
 * Every row of a table through a mapping: all or nothing. Throws an InputError on the header
 * line for a required field with no column (or a column not in the header), and on a row's line
 * for a non-numeric number, an empty one in a required field, an unknown enabled value, an empty
 * or repeated id, or a repeated floe id (a floe is one point on a strip). An empty number in a
 * field not required (a target's X, Y, a true position not known) is left out of the row's values.
 */
export function readMapped(table: CsvTable, mapping: ColumnMapping, required: readonly Field[]): MappedRow[] {
  const { file, headerLine } = table;
  const index: Partial<Record<Field, number>> = {};
  for (const field of ORDER) {
    const name = mapping[field];
    if (name === undefined) {
      if (required.includes(field))
        throw new InputError(
          file,
          headerLine,
          `no column chosen for ${field} (the header has: ${table.header.join(", ")})`,
        );
      continue;
    }
    const i = table.header.indexOf(name);
    if (i === -1)
      throw new InputError(
        file,
        headerLine,
        `column '${name}' (for ${field}) is not in the header (${table.header.join(", ")})`,
      );
    if (table.header.indexOf(name, i + 1) !== -1)
      throw new InputError(file, headerLine, `column '${name}' appears twice in the header`);
    index[field] = i;
  }
  const seen = new Map<string, number>(),
    floes = new Map<string, number>();
  return table.rows.map((r): MappedRow => {
    // One row at a time, its width with its values: of two bad rows, the first in the file is named.
    checkFieldCount(r, table.header.length, file);
    // Text as the app's writers wrote it: a neutralised formula start reads back as it was.
    const get = (f: Field) => (index[f] === undefined ? undefined : restoreFormula(r.fields[index[f]!]!.trim()));
    const id = get("id");
    if (id !== undefined) {
      if (id === "") throw new InputError(file, r.line, "empty id");
      const before = seen.get(id);
      if (before !== undefined) throw new InputError(file, r.line, `id '${id}' already used on line ${before}`);
      seen.set(id, r.line);
    }
    const values: Partial<Record<NumericField, number>> = {};
    // Every field read as a number (the list built here: at the module's top level it is a side
    // effect the bundler keeps, and with it this module and papaparse in the page's first load).
    for (const f of [...NUMERIC_FIELDS, ...TRUTH_FIELDS]) {
      const c = index[f];
      if (c === undefined) continue;
      // An empty cell is no value (csvNumber writes a position the fit could not give so): an error only where the reading needs it.
      if (r.fields[c]!.trim() === "" && !required.includes(f)) continue;
      values[f] = parseNumber(r.fields[c]!, table.header[c]!, file, r.line);
    }
    let enabled = true;
    const e = get("enabled")?.toLowerCase();
    if (e !== undefined && e !== "") {
      if (FALSE.has(e)) enabled = false;
      else if (!TRUE.has(e))
        throw new InputError(
          file,
          r.line,
          `column ${mapping.enabled}: '${e.slice(0, 40)}' is not one of 1, 0, true, false`,
        );
    }
    const label = get("label"),
      time = get("time"),
      floe = get("floe");
    if (floe) {
      const before = floes.get(floe);
      if (before !== undefined)
        throw new InputError(
          file,
          r.line,
          `floe '${floe}' is on line ${before} already: a floe is one point on a strip`,
        );
      floes.set(floe, r.line);
    }
    return {
      line: r.line,
      ...(id !== undefined ? { id } : {}),
      ...(label ? { label } : {}),
      ...(floe ? { floe } : {}),
      ...(time ? { time } : {}),
      enabled,
      values,
    };
  });
}
