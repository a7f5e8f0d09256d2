import { readFileSync } from "node:fs";
import { describe, expect, it } from "vitest";
import { roundingFloor, solve } from "../../../src/ui/fit/fitting";
import { residualDrawing } from "../../../src/ui/panes/residual-scale";
import { readLing1978 } from "../../../src/ui/sample";

const ling = readLing1978(
  readFileSync(new URL("../../../public/samples/ling1978-table1.csv", import.meta.url), "utf8"),
).project;

/** The largest residual of `model` on the Ling sample, and its rounding floor. */
function residuals(model: string): { largest: number; floor: number } {
  const o = solve({ ...ling, model });
  if (!o.ok) throw new Error(o.message);
  const s = o.solution;
  const largest = Math.max(
    ...s.derived.controls.map((c) => {
      const q = s.fit.toMap(c.S, c.t);
      return Math.hypot(q.X - c.X, q.Y - c.Y);
    }),
  );
  return { largest, floor: roundingFloor(s) };
}

describe("the residual vectors' drawing", () => {
  it("draws residuals of rounding's size not at all, and says so", () => {
    // ling1978 through the Ling controls: 1.4e-13 quarter inches, which drawn to 8% of an 83 unit view would be 1e13 times.
    const { largest, floor } = residuals("ling1978");
    expect(largest).toBeGreaterThan(0);
    expect(residualDrawing(largest, floor, 83, "1/4 inch")).toEqual({
      scale: undefined,
      caption: "residuals zero to rounding, not drawn (largest 1.4e-13 units of 1/4 inch)",
    });
    expect(residualDrawing(0, floor, 83, "km").scale).toBeUndefined();
  });

  it("draws real residuals a power of ten times their length, however small", () => {
    // The default model's smoothing spline: 2.8e-6 quarter inches, 3.3e-8 of the controls' extent.
    const { largest, floor } = residuals("flightpath");
    expect(residualDrawing(largest, floor, 83, "1/4 inch")).toEqual({
      scale: 1e6,
      caption: "residuals drawn 1,000,000× their length (largest 2.8e-6 units of 1/4 inch)",
    });
    expect(residualDrawing(2, 1e-9, 0.5, "km")).toEqual({
      scale: 0.01,
      caption: "residuals drawn at 1/100 of their length (largest 2 km)",
    });
  });
});
