import type { Control } from "../geometry";
import { parseCsv, parseNumber } from "../io";

/** A strip point to project, with its measured map position where the sample has one. */
export interface Target {
  readonly id: string;
  readonly S: number;
  readonly t: number;
  readonly measured?: { readonly X: number; readonly Y: number };
}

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

/** A bundled sample: controls, targets, the map's km per unit, and the paper's columns. */
export interface Sample {
  readonly name: string;
  readonly controls: readonly Control[];
  readonly targets: readonly Target[];
  readonly kmPerUnit: number;
  readonly paper: readonly PaperRow[];
}

/** km per map unit on the paper's map: 20 km = 12.6 units (Table 1 note). */
export const LING1978_KM_PER_UNIT = 20 / 12.6;

/** Parse public/samples/ling1978-table1.csv (role,id,S,t,X,Y,calcX,calcY,linX,linY). */
export function readLing1978(text: string, file = "ling1978-table1.csv"): Sample {
  const csv = parseCsv(text, file);
  const col = (name: string) => csv.header.indexOf(name);
  const rows = csv.rows.map((r) => {
    const num = (name: string) => {
      const raw = r.fields[col(name)] ?? "";
      return raw === "" ? NaN : parseNumber(raw, name, csv.file, r.line);
    };
    return {
      role: r.fields[col("role")] ?? "", id: r.fields[col("id")] ?? "",
      S: num("S"), t: num("t"), X: num("X"), Y: num("Y"),
      paper: [num("calcX"), num("calcY")] as const, lin: [num("linX"), num("linY")] as const,
    };
  });
  const tests = rows.filter((r) => r.role === "test");
  return {
    name: "Ling 1978, Alaska",
    controls: rows.filter((r) => r.role === "control").map(({ id, S, t, X, Y }) => ({ id, S, t, X, Y, enabled: true })),
    targets: tests.map(({ id, S, t, X, Y }) => ({ id, S, t, measured: { X, Y } })),
    kmPerUnit: LING1978_KM_PER_UNIT,
    paper: tests.map(({ id, S, t, X, Y, paper, lin }) => ({ id, S, t, X, Y, paper, lin })),
  };
}
