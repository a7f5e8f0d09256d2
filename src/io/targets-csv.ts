import { csvNumber, formatCsv } from "./csv";
import { wrapLongitude } from "./geojson";
import type { TargetRecord } from "./records";

/** Options of the targets table. */
export interface TargetsCsvOptions {
  /** The model that placed the targets, written on every row. */
  readonly model: string;
  /** The strip the targets were picked on (its image's name), as a `strip` column after `floe`. */
  readonly strip?: string;
  /** Write lon, lat (a geographic map). */
  readonly geographic: boolean;
  /** An error estimate per target (e.g. km from the leave-one-out spread), in target order; NaN (not known) is written empty. */
  readonly errors?: readonly number[];
  /** The error column's name; "error" by default. */
  readonly errorName?: string;
  /**
   * Targets' true map positions where known (in target order; undefined: not known, written
   * empty), as two last columns with these names (true_X, true_Y or true_lon, true_lat).
   */
  readonly truth?: {
    readonly names: readonly [string, string];
    readonly values: readonly (readonly [number, number] | undefined)[];
  };
}

/**
 * The targets as CSV: id, label, floe (empty for a target that is no floe), [strip,] time, col, row, S, t, X, Y, [lon, lat,] model, extrapolated,
 * [error,] [true position]. Full precision, '.' decimals (csvNumber: a number that is not finite, such as a
 * position the fit could not give, is an empty field), a header, RFC 4180 quoting where a field needs it, LF;
 * longitudes in [-180, 180].
 *
 * @example writeTargetsCsv(records, { model: "flightpath", geographic: false })
 */
export function writeTargetsCsv(records: readonly TargetRecord[], options: TargetsCsvOptions): string {
  const { errors, truth } = options;
  if (errors !== undefined && errors.length !== records.length) {
    throw new RangeError(`${errors.length} error estimates for ${records.length} targets`);
  }
  if (truth !== undefined && truth.values.length !== records.length) {
    throw new RangeError(`${truth.values.length} true positions for ${records.length} targets`);
  }
  const strip = options.strip === undefined ? [] : [options.strip];
  // Longitudes in [-180, 180], as the GeoJSON writes them (a planar map's true X stays as it is).
  const lonOf = (x: number | undefined) => (x === undefined ? x : wrapLongitude(x));
  const trueX = options.geographic ? lonOf : (x: number | undefined) => x;
  const header = [
    "id",
    "label",
    "floe",
    ...(strip.length ? ["strip"] : []),
    "time",
    "col",
    "row",
    "S",
    "t",
    "X",
    "Y",
    ...(options.geographic ? ["lon", "lat"] : []),
    "model",
    "extrapolated",
    ...(errors ? [options.errorName ?? "error"] : []),
    ...(truth ? truth.names : []),
  ];
  const rows = records.map((r, i) => [
    r.id,
    r.label ?? "",
    r.floe ?? "",
    ...strip,
    r.time ?? "",
    csvNumber(r.col),
    csvNumber(r.row),
    csvNumber(r.S),
    csvNumber(r.t),
    csvNumber(r.X),
    csvNumber(r.Y),
    ...(options.geographic ? [csvNumber(lonOf(r.lon)), csvNumber(r.lat)] : []),
    options.model,
    r.extrapolated ? "true" : "false",
    ...(errors ? [csvNumber(errors[i])] : []),
    ...(truth ? [csvNumber(trueX(truth.values[i]?.[0])), csvNumber(truth.values[i]?.[1])] : []),
  ]);
  return formatCsv(header, rows);
}
