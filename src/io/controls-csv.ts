import { csvNumber, formatCsv } from "./csv";
import { wrapLongitude } from "./geojson";

/** A control as the controls CSV writes it: its pixel, its map position, and what the fit says of it where known. */
export interface ControlCsvRecord {
  readonly id: string;
  readonly enabled: boolean;
  readonly col: number;
  readonly row: number;
  /** The strip frame, where the project's frames could be made. */
  readonly S?: number;
  readonly t?: number;
  /** The planar map frame: the map's own X, Y on a planar map; the projected X, Y on a geographic one (where it could be made). */
  readonly X?: number;
  readonly Y?: number;
  /** A geographic map's lon, lat, as the project holds them. */
  readonly lon?: number;
  readonly lat?: number;
  /** The fit's residual and leave-one-out error (NaN or undefined: not known, written empty). */
  readonly residual?: number;
  readonly leaveOneOut?: number;
}

/** Options of the controls table. */
export interface ControlsCsvOptions {
  /** Write lon, lat (a geographic map). */
  readonly geographic: boolean;
  /** The residual's and the leave-one-out error's column names; "residual" and "leave_one_out" by default. */
  readonly residualName?: string;
  readonly leaveOneOutName?: string;
}

/**
 * The controls as CSV: id, enabled, col, row, [S, t,] [X, Y,] [lon, lat,] residual, leave-one-out (S, t and
 * X, Y where any record has them; a planar map's X, Y are its map position, always there). The
 * column names are those the CSV import (guessMapping) takes without asking, so the file reads
 * back as the same controls. Full precision, '.' decimals, a header, RFC 4180 quoting where a
 * field needs it, LF; longitudes in [-180, 180].
 *
 * @example writeControlsCsv(records, { geographic: false })
 */
export function writeControlsCsv(records: readonly ControlCsvRecord[], options: ControlsCsvOptions): string {
  const geo = options.geographic;
  // Frames are the project's, made for every control or none: columns no control has are left out,
  // not written empty (the import refuses an empty number where it needs one, as X, Y on a planar map).
  const st = records.some((r) => r.S !== undefined),
    xy = records.some((r) => r.X !== undefined);
  const header = [
    "id",
    "enabled",
    "col",
    "row",
    ...(st ? ["S", "t"] : []),
    ...(xy ? ["X", "Y"] : []),
    ...(geo ? ["lon", "lat"] : []),
    options.residualName ?? "residual",
    options.leaveOneOutName ?? "leave_one_out",
  ];
  const rows = records.map((r) => [
    r.id,
    r.enabled ? "true" : "false",
    csvNumber(r.col),
    csvNumber(r.row),
    ...(st ? [csvNumber(r.S), csvNumber(r.t)] : []),
    ...(xy ? [csvNumber(r.X), csvNumber(r.Y)] : []),
    ...(geo ? [csvNumber(r.lon === undefined ? r.lon : wrapLongitude(r.lon)), csvNumber(r.lat)] : []),
    csvNumber(r.residual),
    csvNumber(r.leaveOneOut),
  ]);
  return formatCsv(header, rows);
}
