import { InputError } from "./errors";
import { parseNumber } from "./table";

/**
 * QGIS georeferencer `.points` files: one control a line, positional columns mapX, mapY,
 * sourceX, sourceY[, enable, dX, dY, residual]. sourceX is the image column and sourceY minus
 * the image row (QGIS puts an ungeoreferenced raster's pixels at (col, -row)). QGIS 3 writes a
 * first line `#CRS: <WKT>` and a header; QGIS 1-2 wrote tab-separated lines, some without a
 * header. Reading accepts all of these; writing follows QGIS 3.
 */

/** WGS 84 (EPSG:4326) as WKT 1: the CRS of lon/lat map coordinates in a written file. */
export const WGS84_WKT =
  'GEOGCS["WGS 84",DATUM["WGS_1984",SPHEROID["WGS 84",6378137,298.257223563,AUTHORITY["EPSG","7030"]],AUTHORITY["EPSG","6326"]],PRIMEM["Greenwich",0,AUTHORITY["EPSG","8901"]],UNIT["degree",0.0174532925199433,AUTHORITY["EPSG","9122"]],AUTHORITY["EPSG","4326"]]';

export const POINTS_HEADER = ["mapX", "mapY", "sourceX", "sourceY", "enable", "dX", "dY", "residual"] as const;

/** A control as a `.points` line holds it, with the pixel it means. */
export interface PointsRow {
  readonly line: number;
  readonly mapX: number;
  readonly mapY: number;
  readonly sourceX: number;
  readonly sourceY: number;
  readonly enabled: boolean;
  /** Image pixel: col = sourceX, row = -sourceY. */
  readonly col: number;
  readonly row: number;
}

export interface PointsFile {
  /** The `#CRS:` line's text (WKT or a proj string), when there is one. */
  readonly crs?: string;
  readonly points: readonly PointsRow[];
}

const NAMES = ["mapX", "mapY", "sourceX", "sourceY"] as const;
/** The longest line read; a `.points` line is under 200 characters. */
export const MAX_POINTS_LINE = 100_000;

/** Read a `.points` file; an InputError naming the file and line for anything malformed, nothing partial. */
export function readPoints(text: string, file: string): PointsFile {
  const lines = (text.startsWith("\ufeff") ? text.slice(1) : text).split(/\r\n?|\n/);
  let crs: string | undefined,
    delimiter: string | undefined,
    headerSeen = false;
  const points: PointsRow[] = [];
  lines.forEach((raw, i) => {
    const line = i + 1,
      s = raw.trim();
    if (raw.length > MAX_POINTS_LINE)
      throw new InputError(file, line, `line is longer than ${MAX_POINTS_LINE} characters`);
    if (s === "") return;
    if (s.startsWith("#")) {
      const m = /^#\s*CRS\s*:(.*)$/i.exec(s);
      if (m) {
        if (crs !== undefined || points.length > 0 || headerSeen)
          throw new InputError(file, line, "a #CRS: line must come first, once");
        crs = m[1]!.trim();
      }
      return;
    }
    const d = delimiter ?? (raw.includes("\t") ? "\t" : raw.includes(",") ? "," : undefined);
    if (d === undefined)
      throw new InputError(file, line, "expected comma- or tab-separated columns mapX, mapY, sourceX, sourceY");
    delimiter = d;
    const fields = raw.split(d).map((f) => f.trim());
    if (!headerSeen && points.length === 0 && /^mapx$/i.test(fields[0]!)) {
      headerSeen = true;
      if (fields.length < 4)
        throw new InputError(
          file,
          line,
          `the header has ${fields.length} columns; a .points file has at least mapX, mapY, sourceX, sourceY`,
        );
      return;
    }
    if (fields.length < 4) {
      const sep = d === "\t" ? "tab" : "comma";
      throw new InputError(
        file,
        line,
        `expected at least 4 ${sep}-separated columns (mapX, mapY, sourceX, sourceY), got ${fields.length}`,
      );
    }
    if (!headerSeen && points.length === 0 && !/^[+-]?[\d.]/.test(fields[0]!)) {
      throw new InputError(
        file,
        line,
        `'${fields[0]!.slice(0, 40)}' is neither a number nor the mapX of a .points header (mapX, mapY, sourceX, sourceY, ...)`,
      );
    }
    const [mapX, mapY, sourceX, sourceY] = NAMES.map((name, c) => parseNumber(fields[c]!, name, file, line)) as [
      number,
      number,
      number,
      number,
    ];
    let enabled = true;
    if (fields.length > 4 && fields[4] !== "") {
      const e = fields[4]!.toLowerCase();
      if (e === "1" || e === "true") enabled = true;
      else if (e === "0" || e === "false") enabled = false;
      else throw new InputError(file, line, `column enable: '${fields[4]!.slice(0, 40)}' is not 1 or 0`);
    }
    points.push({ line, mapX, mapY, sourceX, sourceY, enabled, col: sourceX, row: 0 - sourceY });
  });
  if (points.length === 0)
    throw new InputError(
      file,
      Math.max(1, lines.length - (lines.at(-1) === "" ? 1 : 0)),
      "no control points in the file",
    );
  return crs === undefined ? { points } : { crs, points };
}

/** A control to write: map coordinates in the file's CRS, the image pixel, and the fit's residual. */
export interface PointsControl {
  readonly mapX: number;
  readonly mapY: number;
  readonly col: number;
  readonly row: number;
  readonly enabled: boolean;
  /** Map-frame residual (fitted minus given) and its length, where a fit is at hand; 0 otherwise. */
  readonly dX?: number;
  readonly dY?: number;
  readonly residual?: number;
}

/**
 * A `.points` file as QGIS 3 writes it: `#CRS: <crs>` first when a CRS is given (a geographic
 * map: lon/lat, WGS84_WKT; a planar map has none and gets no line), the header, then one control
 * a line in full precision with sourceY = -row.
 */
export function writePoints(controls: readonly PointsControl[], crs?: string): string {
  if (crs !== undefined && /[\r\n]/.test(crs)) throw new RangeError("a CRS for a .points file must be one line");
  const out: string[] = [];
  if (crs !== undefined) out.push(`#CRS: ${crs}`);
  out.push(POINTS_HEADER.join(","));
  for (const c of controls) {
    out.push(
      [c.mapX, c.mapY, c.col, 0 - c.row, c.enabled ? 1 : 0, c.dX ?? 0, c.dY ?? 0, c.residual ?? 0]
        .map(String)
        .join(","),
    );
  }
  return out.join("\n") + "\n";
}
