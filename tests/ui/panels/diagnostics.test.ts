import { readFileSync } from "node:fs";
import { describe, expect, it } from "vitest";
import { solve } from "../../../src/ui/fit/fitting";
import { refusalAdvice, tangencySentence } from "../../../src/ui/panels/diagnostics-panel";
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

describe("a refused fit's advice", () => {
  const empty = { ...ling, controls: [] };

  it("says how to place control pairs when there are too few", () => {
    const o = solve(empty);
    if (o.ok) throw new Error("fitted no controls");
    expect(o.message).toBe("need at least 2 enabled controls, got 0");
    expect(refusalAdvice(o.message, empty)).toBe(
      "On this page: place 2 control pairs with Control pair (P): click a point on the strip, then the same point on the map.",
    );
    expect(
      refusalAdvice(
        "affine: needs at least 3 enabled controls for its 6 parameters, got 2: the system is singular",
        ling,
      ),
    ).toMatch(/^On this page: place one more control pair with Control pair \(P\)/);
    expect(
      refusalAdvice("polynomial2: needs at least 6 enabled controls for 6 terms each in X and Y, got 2", ling),
    ).toMatch(/^On this page: place 4 more control pairs/);
  });

  it("names the enabled box when controls are left out", () => {
    const off = { ...ling, controls: ling.controls.map((c, i) => ({ ...c, enabled: i === 0 })) };
    const o = solve(off);
    if (o.ok) throw new Error("fitted one control");
    expect(refusalAdvice(o.message, off)).toBe(
      'On this page: place one more control pair with Control pair (P): click a point on the strip, then the same point on the map. Or tick "enabled" in the controls table for a control left out.',
    );
  });

  it("adds nothing to a refusal whose message says what to change", () => {
    expect(refusalAdvice("control C: map X is not a finite number", ling)).toBeUndefined();
  });
});
