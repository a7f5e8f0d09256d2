/** The paper's Table 1 and Table 2, computed from the Ling sample's controls. */
import { fitLing1978, fitSimilarity2 } from "../../geometry";
import { el, table } from "../dom";
import type { Sample } from "../sample";

const f2 = (x: number) => x.toFixed(2);
const pair = (x: number, y: number) => `(${f2(x)}, ${f2(y)})`;

/** The paper's Table 1 and Table 2, computed from the sample's controls as published (k = 1). */
export function paperTables(paperData: NonNullable<Sample["paper"]>, k = 1): HTMLElement {
  const { controls, rows: paper, kmPerUnit } = paperData;
  const ling = fitLing1978(controls, { k });
  const sim = fitSimilarity2(controls);
  const t1 = paper.map((p) => {
    const q = ling.toMap(p.S, p.t);
    const err = Math.hypot(q.X - p.X, q.Y - p.Y) * kmPerUnit;
    return [p.id, pair(p.S, p.t), pair(p.X, p.Y), pair(q.X, q.Y), pair(...p.paper), err.toFixed(2)];
  });
  const t2 = paper.map((p) => {
    const a = ling.toMap(p.S, p.t),
      b = sim.toMap(p.S, p.t);
    return [p.id, pair(p.X, p.Y), pair(a.X, a.Y), pair(b.X, b.Y), pair(...p.lin)];
  });
  return el(
    "section",
    { id: "paper" },
    el("h2", {}, "The paper's tables, recomputed"),
    el(
      "p",
      {},
      "The Alaska strip of Ling, Rasmussen & Campbell (1978), computed in your browser from its five control points as published; these do not follow the edits above.",
    ),
    table(
      "Control points (Table 1, columns 1-2; map units, 1/4 inch)",
      ["id", "image (S, t)", "map (X, Y)"],
      controls.map((c) => [c.id, pair(c.S, c.t), pair(c.X, c.Y)]),
      "controls",
    ),
    table(
      `Table 1: test points by the 1978 method (k = ${k})`,
      ["id", "image (S, t)", "map, measured", "map, computed here", "paper's column (6)", "error vs measured (km)"],
      t1,
      "table1",
    ),
    table(
      "Table 2: ling1978 beside the similarity through the first and last controls",
      ["id", "measured", "ling1978", "linear only (computed)", "paper's column (4)"],
      t2,
      "table2",
    ),
  );
}
