import { describe, expect, it } from "vitest";
import { compareModels } from "../../src/geometry";
import { table1Controls, table1Tests } from "../fixtures/ling1978";

describe("compareModels on the paper's Table 1 (the story of Table 2)", () => {
  const rows = compareModels(table1Controls, table1Tests);
  const row = (m: string) => rows.find((r) => r.model === m)!;

  it("has a line for every model, and the singular ones say why instead of showing numbers", () => {
    expect(rows.map((r) => r.model)).toContain("flightpath");
    for (const m of ["affine", "polynomial2", "tps"]) {
      expect(row(m).refused).toMatch(new RegExp(m));
      expect(row(m).targets).toBeUndefined();
    }
  });

  it("gives ling1978's error on the measured test points: max 0.50 units (0.8 km), as the paper's column (6) implies", () => {
    const r = row("ling1978").targets!;
    expect(r.n).toBe(5);
    // The paper's column (6) against column (5): largest difference 0.50 units at point 3.
    const paper = Math.max(...table1Tests.map((p) => Math.hypot(p.calc.X - p.X, p.calc.Y - p.Y)));
    expect(Math.abs(r.max - paper)).toBeLessThan(0.02);
  });

  it("ranks the five-term polynomials far behind the similarity, which is behind ling1978, as Table 2 does", () => {
    const lin = row("similarity2").targets!.rms,
      ling = row("ling1978").targets!.rms;
    expect(ling).toBeLessThan(lin);
    expect(row("derenyi1974").targets!.rms).toBeGreaterThan(3 * lin);
    expect(row("leberl1972").targets!.rms).toBeGreaterThan(3 * lin);
    expect(row("derenyi1974").warnings.join(" ")).toMatch(/conditioned/);
  });

  it("gives leave-one-out errors over the controls where a model survives losing one", () => {
    expect(row("ling1978").leaveOneOut!.n).toBe(5);
    expect(row("ling1978").leaveOneOut!.rms).toBeGreaterThan(0);
    expect(row("ling1978").warnings.join(" ")).not.toMatch(/no leave-one-out/);
  });

  it("says why where no refit survives losing a control: the five-term polynomials on five controls", () => {
    for (const m of ["derenyi1974", "leberl1972"]) {
      expect(row(m).leaveOneOut).toBeUndefined();
      expect(row(m).warnings.join(" ")).toMatch(
        /no leave-one-out error: without any one control the model refuses \(.+\)/,
      );
    }
  });
});
