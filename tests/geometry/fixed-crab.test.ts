import { describe, expect, it } from "vitest";
import { fitModel, fixedContradicts } from "../../src/geometry";
import { nearLine130km, realistic130km } from "../../src/sim";

/**
 * A crab given that the controls contradict: a log's drift angle typed with its sign turned (the
 * fit's crab is + to the left, a log's + to starboard). The residuals cannot say so: the spline path
 * bends through every control with the wrong crab (tests/ui/fit/full-fit.test.ts). The free fit's
 * crab and its standard deviation can.
 */
const DEG = Math.PI / 180;
const given = (controls: Parameters<typeof fitModel>[1], deg: number) => {
  const options = { crab: deg * DEG };
  return fixedContradicts("flightpath", controls, options, fitModel("flightpath", controls, options));
};

describe("a given crab against the controls", () => {
  // The realistic strip's 3.4 deg crab at take-off; its controls, 4 of 9 off the line, show 3.27 ± 0.41 deg (no leave-one-out).
  const offLine = realistic130km({ seed: 5001, heading: 0, controlsOffLine: true }).controls;

  it("says nothing of the flight's own crab, and names a crab with its sign turned", () => {
    expect(given(offLine, 3.4)).toBeUndefined();
    const turned = given(offLine, -3.4);
    expect(turned?.kind).toBe("fixed-contradicts");
    expect(turned?.text).toMatch(/^a crab of -3\.4°, as given, contradicts the controls, which show 3\.\d+° ± 0\.\d+°/);
    expect(turned?.given).toEqual(["crab"]);
    expect(turned?.text).toContain("check the value given and its sign");
  });

  it("says nothing where the controls cannot show the crab: all of them on the flight line", () => {
    const onLine = nearLine130km({ seed: 11001, wind: true }).controls;
    for (const deg of [-6, 0, 6]) expect(given(onLine, deg)).toBeUndefined();
  });
});
