import "./style.css";
import { fitLing1978, fitSimilarity2, type Control } from "../geometry";
import { parseCsv, parseNumber } from "../io";
import { el, table } from "./dom";

/** km per map unit on the paper's map: 20 km = 12.6 units (Table 1 note). */
const KM_PER_UNIT = 20 / 12.6;
const f2 = (x: number) => x.toFixed(2);
const pair = (x: number, y: number) => `(${f2(x)}, ${f2(y)})`;

interface Row {
  role: string;
  id: string;
  S: number;
  t: number;
  X: number;
  Y: number;
  paper: [number, number];
  lin: [number, number];
}

function readTable1(text: string): Row[] {
  const csv = parseCsv(text, "ling1978-table1.csv");
  const col = (name: string) => csv.header.indexOf(name);
  return csv.rows.map((r) => {
    const num = (name: string) => {
      const raw = r.fields[col(name)] ?? "";
      return raw === "" ? NaN : parseNumber(raw, name, csv.file, r.line);
    };
    return {
      role: r.fields[col("role")]!, id: r.fields[col("id")]!,
      S: num("S"), t: num("t"), X: num("X"), Y: num("Y"),
      paper: [num("calcX"), num("calcY")], lin: [num("linX"), num("linY")],
    };
  });
}

function render(root: HTMLElement, rows: Row[], k: number): void {
  const controls: Control[] = rows.filter((r) => r.role === "control");
  const tests = rows.filter((r) => r.role === "test");
  const ling = fitLing1978(controls, { k });
  const sim = fitSimilarity2(controls);
  const t1 = tests.map((p) => {
    const q = ling.toMap(p.S, p.t);
    const err = Math.hypot(q.X - p.X, q.Y - p.Y) * KM_PER_UNIT;
    return [p.id, pair(p.S, p.t), pair(p.X, p.Y), pair(q.X, q.Y), pair(...p.paper), err.toFixed(2)];
  });
  const t2 = tests.map((p) => {
    const a = ling.toMap(p.S, p.t), b = sim.toMap(p.S, p.t);
    return [p.id, pair(p.X, p.Y), pair(a.X, a.Y), pair(b.X, b.Y), pair(...p.lin)];
  });
  root.replaceChildren(
    el("h1", {}, "unbend"),
    el("p", {}, "Flight-path curvature correction for side-looking airborne radar strips, after Ling, Rasmussen & Campbell (1978). ",
      "Below, the paper's Alaska strip, computed live in your browser from its five control points."),
    table("Control points (Table 1, columns 1-2; map units, 1/4 inch)", ["id", "image (S, t)", "map (X, Y)"],
      controls.map((c) => [c.id, pair(c.S, c.t), pair(c.X, c.Y)]), "controls"),
    table(`Table 1: test points by the 1978 method (k = ${k})`,
      ["id", "image (S, t)", "map, measured", "map, computed here", "paper's column (6)", "error vs measured (km)"], t1, "table1"),
    table("Table 2: ling1978 beside the similarity through the first and last controls",
      ["id", "measured", "ling1978", "linear only (computed)", "paper's column (4)"], t2, "table2"),
  );
}

async function start(): Promise<void> {
  const root = document.getElementById("app")!;
  root.textContent = "Loading the Ling 1978 sample…";
  try {
    const res = await fetch("samples/ling1978-table1.csv");
    if (!res.ok) throw new Error(`samples/ling1978-table1.csv: HTTP ${res.status}`);
    render(root, readTable1(await res.text()), 1);
  } catch (e) {
    root.replaceChildren(el("p", { role: "alert" }, `Could not open the sample: ${e instanceof Error ? e.message : String(e)}`));
  }
}

void start();
