import { describe, expect, it } from "vitest";
import { FitError, fitModel, type Control } from "../../../src/geometry";
import { StripFits } from "../../../src/ui/fit/strip-fits";

/** Five controls on a gentle arc, two off the line. */
const controls: Control[] = [
  { id: "A", S: 0, t: 0, X: 0, Y: 0 },
  { id: "B", S: 10, t: 2, X: 10, Y: 2.4 },
  { id: "C", S: 20, t: 0, X: 20, Y: 1 },
  { id: "D", S: 30, t: -3, X: 30, Y: -1.6 },
  { id: "E", S: 40, t: 0, X: 40, Y: 0.5 },
];

describe("StripFits: each strip's fit, kept", () => {
  it("fits once while the controls, model and k are the same; again when a value changes", () => {
    const fits = new StripFits(),
      key = {};
    const a = fits.fit(key, controls, "flightpath", undefined);
    expect(fits.fit(key, [...controls], "flightpath", undefined)).toBe(a);
    expect(fits.made).toBe(1);
    // The fit is fitModel's, as `unbend tracks` makes it.
    const want = fitModel("flightpath", controls).toMap(25, 4);
    expect(a.toMap(25, 4)).toEqual(want);
    // One control's t moved (a new flight line), the same key: refitted.
    const moved = controls.map((c) => (c.id === "B" ? { ...c, t: 2.5 } : c));
    expect(fits.fit(key, moved, "flightpath", undefined)).not.toBe(a);
    fits.fit(key, moved, "flightpath", 1);
    fits.fit(key, moved, "helmert", 1);
    expect(fits.made).toBe(4);
    // Another strip's key is another fit.
    fits.fit({}, controls, "flightpath", undefined);
    expect(fits.made).toBe(5);
  });

  it("keeps a refusal: thrown again, not fitted again", () => {
    const fits = new StripFits(),
      key = {};
    const two = controls.slice(0, 1);
    expect(() => fits.fit(key, two, "flightpath", undefined)).toThrow(FitError);
    expect(() => fits.fit(key, two, "flightpath", undefined)).toThrow(FitError);
    expect(fits.made).toBe(1);
  });
});
