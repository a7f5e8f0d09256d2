import { describe, expect, it } from "vitest";
import { gridLines, gridStep } from "../../../src/ui/panes/grid";

describe("the panes' grid lines", () => {
  it("puts a line at exactly 0, where a sum of steps came to -5.55e-17 (an empty map's axis labels)", () => {
    // Summed from -3 steps of 0.1, the third sum is -5.551115123125783e-17.
    let summed = Math.ceil(-0.3 / 0.1) * 0.1;
    for (let i = 0; i < 3; i++) summed += 0.1;
    expect(summed).not.toBe(0);
    const lines = gridLines(-0.3, 0.3, 0.1);
    expect(lines).toHaveLength(7);
    expect(Object.is(lines[3], 0)).toBe(true);
    expect(lines.map((v) => String(Number(v.toPrecision(6))))).toEqual([
      "-0.3",
      "-0.2",
      "-0.1",
      "0",
      "0.1",
      "0.2",
      "0.3",
    ]);
  });

  it("spans the range at the step, ends included within round-off, and none outside it", () => {
    for (const [a, b] of [
      [-5.55, 17.2],
      [2.9, 3.3],
      [-1e6, 2.5e6],
    ] as const) {
      const step = gridStep(b - a);
      const lines = gridLines(a, b, step);
      expect(lines[0]!).toBeGreaterThanOrEqual(a - 1e-8 * step);
      expect(lines.at(-1)!).toBeLessThanOrEqual(b + 1e-9 * step);
      expect(lines[0]! - step).toBeLessThan(a);
      expect(lines.at(-1)! + step).toBeGreaterThan(b);
      for (const v of lines) expect(Math.abs(v / step - Math.round(v / step))).toBeLessThan(1e-9);
    }
  });
});
