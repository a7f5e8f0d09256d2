import { describe, expect, it } from "vitest";
import { FitError, fitModel, type Control, type FlightpathDetails } from "../../../src/geometry";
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
  it("fits once while the controls, model, k and crab are the same; again when a value changes", () => {
    const fits = new StripFits(),
      key = {};
    const a = fits.fit(key, controls, "flightpath", {});
    expect(fits.fit(key, [...controls], "flightpath", {})).toBe(a);
    expect(fits.made).toBe(1);
    // The fit is fitModel's, as `unbend tracks` makes it.
    const want = fitModel("flightpath", controls).toMap(25, 4);
    expect(a.toMap(25, 4)).toEqual(want);
    // One control's t moved (a new flight line), the same key: refitted.
    const moved = controls.map((c) => (c.id === "B" ? { ...c, t: 2.5 } : c));
    expect(fits.fit(key, moved, "flightpath", {})).not.toBe(a);
    fits.fit(key, moved, "flightpath", { k: 1 });
    fits.fit(key, moved, "helmert", { k: 1 });
    expect(fits.made).toBe(4);
    // The same k and a crab from the log: refitted, the crab fixed.
    const crabbed = fits.fit(key, moved, "helmert", { k: 1, crabDegrees: 2 });
    expect(fits.made).toBe(5);
    const logged = fits.fit(key, moved, "flightpath", { crabDegrees: 2 });
    expect(fits.fit(key, moved, "flightpath", { crabDegrees: 2 })).toBe(logged);
    expect(fits.made).toBe(6);
    expect((logged.diagnostics.details as FlightpathDetails).crab).toMatchObject({ degrees: 2, source: "given" });
    expect(crabbed.diagnostics.model).toBe("helmert");
    // Another strip's key is another fit.
    fits.fit({}, controls, "flightpath", {});
    expect(fits.made).toBe(7);
  });

  it("keeps a refusal: thrown again, not fitted again", () => {
    const fits = new StripFits(),
      key = {};
    const two = controls.slice(0, 1);
    expect(() => fits.fit(key, two, "flightpath", {})).toThrow(FitError);
    expect(() => fits.fit(key, two, "flightpath", {})).toThrow(FitError);
    expect(fits.made).toBe(1);
  });
});
