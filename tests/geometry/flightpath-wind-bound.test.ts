import { readFileSync } from "node:fs";
import { describe, expect, it } from "vitest";
import { fitFlightpath } from "../../src/geometry";
import { deriveFrames, readProject } from "../../src/state";

/**
 * A steady wind is at most half the airspeed (WIND_MAX, a 30 degree crab). The Chukchi sample's C7
 * dragged 9.6 km east and 7.3 km south, fitted as a drag's frames fit it (the full fit's path and
 * weights, no leave-one-out): the arc path's wind ran to the airspeed (crab -90 to 90 degrees along
 * the strip, k 0.18), and in its place the spline path's (k 0.56). (The spline path held to the full
 * fit's light weight errs as far with one crab angle, k 0.59: a drag's frames are not a fit to trust.)
 */
describe("flightpath's wind stays below the airspeed", () => {
  const { controls } = deriveFrames(readProject(readFileSync("public/samples/chukchi/project.json", "utf8")));
  const dragged = controls.map((c) => (c.id === "C7" ? { ...c, X: c.X + 9.6, Y: c.Y - 7.3 } : c));
  const choices = { path: "arc", arcSmoothing: 10 ** -2.5, smoothing: 5.12e-5, crabModel: "wind" } as const;

  it("a control dragged far: one crab angle, within 30 degrees, and k near 1", () => {
    const d = fitFlightpath(dragged, { ...choices, skipLeaveOneOut: true }).diagnostics.details;
    // Measured: the arc path with one crab angle, 9.4 degrees, k 1.36 (the control is 12 km out).
    const crabs = d.wind ? d.wind.crabDegrees : [d.crab.degrees];
    for (const c of crabs) expect(Math.abs(c)).toBeLessThanOrEqual(30);
    expect(d.k.value).toBeGreaterThan(0.9);
    expect(d.k.value).toBeLessThan(1.5);
  });

  it("the sample as it is keeps its wind", () => {
    const d = fitFlightpath(controls, { ...choices, skipLeaveOneOut: true }).diagnostics.details;
    expect(d.crabModel).toBe("wind");
    expect(d.path).toBe("arc");
  });
});
