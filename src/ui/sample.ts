/** The bundled samples as projects: the Ling 1978 table and the Chukchi scene. */
import type { Control } from "../geometry";
import { checkFieldCount, parseCsv, parseNumber } from "../io";
import type { Project } from "../state";
import { IDENTITY_LINE } from "../strip";
import { LING1978_NAME } from "./sample-names";

/** One test row of the paper's Table 1 with its published columns (6) and Table 2 (4). */
export interface PaperRow {
  readonly id: string;
  readonly S: number;
  readonly t: number;
  readonly X: number;
  readonly Y: number;
  readonly paper: readonly [number, number];
  readonly lin: readonly [number, number];
}

/** A bundled sample: the project it opens, and for the paper's sample its published columns. */
export interface Sample {
  readonly name: string;
  readonly project: Project;
  /** The paper's controls and test rows as published (the Ling sample only). */
  readonly paper?: {
    readonly controls: readonly Control[];
    readonly rows: readonly PaperRow[];
    readonly kmPerUnit: number;
  };
}

/** km per map unit on the paper's map: 20 km = 12.6 units (Table 1 note). */
export const LING1978_KM_PER_UNIT = 20 / 12.6;

export { LING1978_NAME };

/**
 * Parse public/samples/ling1978-table1.csv (role,id,S,t,X,Y,calcX,calcY,linX,linY) into a
 * project with no strip image: the strip's "pixels" are the paper's S and t (col = S, row = -t,
 * so t is up as the paper draws it), the map planar in quarter inches.
 */
export function readLing1978(text: string, file = "ling1978-table1.csv"): Sample {
  const csv = parseCsv(text, file);
  const col = (name: string) => csv.header.indexOf(name);
  const rows = csv.rows.map((r) => {
    checkFieldCount(r, csv.header.length, csv.file);
    const num = (name: string) => {
      const raw = r.fields[col(name)] ?? "";
      return raw === "" ? NaN : parseNumber(raw, name, csv.file, r.line);
    };
    return {
      role: r.fields[col("role")] ?? "",
      id: r.fields[col("id")] ?? "",
      S: num("S"),
      t: num("t"),
      X: num("X"),
      Y: num("Y"),
      paper: [num("calcX"), num("calcY")] as const,
      lin: [num("linX"), num("linY")] as const,
    };
  });
  const tests = rows.filter((r) => r.role === "test");
  const controls = rows
    .filter((r) => r.role === "control")
    .map(({ id, S, t, X, Y }): Control => ({ id, S, t, X, Y, enabled: true }));
  const project: Project = {
    name: LING1978_NAME,
    model: "flightpath",
    strip: { line: IDENTITY_LINE },
    map: { kind: "planar", kmPerUnit: LING1978_KM_PER_UNIT, units: "1/4 inch" },
    // 0 - t, not -t: a row of -0 would print as "-0".
    controls: controls.map((c) => ({ id: c.id, strip: [c.S, 0 - c.t], map: [c.X, c.Y], enabled: true })),
    targets: tests.map(({ id, S, t, X, Y }) => ({ id, label: `test point ${id}`, strip: [S, 0 - t], truth: [X, Y] })),
  };
  return {
    name: LING1978_NAME,
    project,
    paper: {
      controls,
      rows: tests.map(({ id, S, t, X, Y, paper, lin }) => ({ id, S, t, X, Y, paper, lin })),
      kmPerUnit: LING1978_KM_PER_UNIT,
    },
  };
}

export { readSampleProject } from "./sample-project";
