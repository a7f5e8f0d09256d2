import { readFileSync } from "node:fs";
import { describe, expect, it } from "vitest";
import { solve } from "../../../src/ui/fit/fitting";
import { tangencySentence } from "../../../src/ui/panels/diagnostics-panel";
import { readLing1978 } from "../../../src/ui/sample";

const ling = readLing1978(
  readFileSync(new URL("../../../public/samples/ling1978-table1.csv", import.meta.url), "utf8"),
).project;

function sentence(model: string): string | undefined {
  const o = solve({ ...ling, model });
  if (!o.ok) throw new Error(o.message);
  return tangencySentence(o.solution);
}

describe("the envelope's sentence", () => {
  it("writes a tangency error near zero in scientific notation, not as a run of zeros", () => {
    // The default model's spline path, within 1.8e-6 quarter inches (measured).
    expect(sentence("flightpath")).toMatch(/within 1\.8e-6 units of 1\/4 inch \(worst: B\)\.$/);
    expect(sentence("ling1978")).not.toMatch(/0\.0000/);
  });

  it("says a tangency error of rounding's size is rounding", () => {
    // ling1978 passes through the Ling controls: 1.4e-13 of 83 quarter inches' extent (measured).
    expect(sentence("ling1978")).toBe(
      "Envelope of circles: the flight path is tangent to every control's circle to rounding (worst: C, 1.4e-13 units of 1/4 inch).",
    );
    // The spline path's 1.8e-6 is its smoothing, not rounding: said as it is.
    expect(sentence("flightpath")).toContain("within 1.8e-6");
  });
});
