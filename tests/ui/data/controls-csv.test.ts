import { describe, expect, it } from "vitest";
import { guessMapping, parseCsv, readControls, readMapped } from "../../../src/io";
import type { Project } from "../../../src/state";
import { controlsCsv, exportNames, LEAVE_ONE_OUT_COLUMN, RESIDUAL_COLUMN } from "../../../src/ui/data/exports";
import { controlsFromRows, requiredFields } from "../../../src/ui/data/imports";
import { controlQuality, solve, type Solution } from "../../../src/ui/fit/fitting";
import { chukchi, geographic, ling } from "../../fixtures/sample-projects";

/** The Chukchi sample with one control off and ids a CSV must quote (and a spreadsheet must not run). */
const awkward: Project = {
  ...chukchi,
  controls: chukchi.controls.map((c, i) =>
    i === 0 ? { ...c, id: '=C, "one"' } : i === 1 ? { ...c, enabled: false } : c,
  ),
};

function solved(p: Project): Solution {
  const o = solve(p);
  if (!o.ok) throw new Error(o.message);
  return o.solution;
}

/** A file's controls as the Data menu's import reads them into an empty project of the same map: no column asked for. */
function imported(text: string, like: Project) {
  const empty: Project = { ...like, controls: [], targets: [] };
  const table = parseCsv(text, "c.csv");
  const required = requiredFields("controls", empty);
  const { mapping, missing } = guessMapping(table.header, required);
  expect(missing).toEqual([]);
  return controlsFromRows(empty, readMapped(table, mapping, required), "c.csv");
}

const pairs = (p: Project) => p.controls.map((c) => ({ id: c.id, strip: c.strip, map: c.map, enabled: c.enabled }));

describe("the controls CSV", () => {
  it("is named after the project, as the other exports are", () => {
    expect(exportNames({ ...ling, name: "a b" }).controlsCsv).toBe("a-b-controls.csv");
  });

  it("reads back through the CSV import as the same controls (planar and geographic, with and without a fit)", () => {
    for (const p of [ling, chukchi, geographic, awkward]) {
      for (const s of [solved(p), undefined]) {
        const back = imported(controlsCsv(p, s), p);
        expect(back.renamed).toEqual([]);
        expect(back.controls.map((c) => ({ ...c, strip: [...c.strip], map: [...c.map] }))).toEqual(
          pairs(p).map((c) => ({ ...c, strip: [...c.strip], map: [...c.map] })),
        );
      }
    }
  });

  it("carries each control's residual and leave-one-out error in km, as the fit has them", () => {
    for (const p of [chukchi, geographic]) {
      const s = solved(p),
        km = s.derived.map.kmPerUnit,
        quality = controlQuality(s);
      const t = parseCsv(controlsCsv(p, s), "c.csv");
      const col = (name: string) => t.header.indexOf(name);
      expect(col(RESIDUAL_COLUMN)).toBeGreaterThan(0);
      for (const r of t.rows) {
        const q = quality.get(r.fields[col("id")]!)!;
        expect(Number(r.fields[col(RESIDUAL_COLUMN)])).toBe(q.residual * km);
        const loo = r.fields[col(LEAVE_ONE_OUT_COLUMN)]!;
        if (Number.isFinite(q.leaveOneOut)) expect(Number(loo)).toBe(q.leaveOneOut * km);
        else expect(loo).toBe("");
      }
      // The default model's full fit has a leave-one-out figure for its controls.
      if (p.model === "flightpath" && s.checked)
        expect(t.rows.some((r) => r.fields[col(LEAVE_ONE_OUT_COLUMN)] !== "")).toBe(true);
    }
    // No fit, or a fit of other controls: the columns are there, empty.
    for (const text of [controlsCsv(chukchi, undefined), controlsCsv(awkward, solved(chukchi))]) {
      const t = parseCsv(text, "c.csv");
      const at = [RESIDUAL_COLUMN, LEAVE_ONE_OUT_COLUMN].map((n) => t.header.indexOf(n));
      for (const r of t.rows) for (const i of at) expect(r.fields[i]).toBe("");
    }
  });

  it("gives the strip frame and planar map frame in full precision: the command line's --controls reads it", () => {
    const s = solved(chukchi);
    const { controls } = readControls(parseCsv(controlsCsv(chukchi, s), "c.csv"));
    expect(controls).toEqual(s.derived.controls.map((c) => ({ ...c, enabled: c.enabled !== false })));
  });
});
