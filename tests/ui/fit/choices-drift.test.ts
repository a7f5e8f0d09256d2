import { readFileSync } from "node:fs";
import { describe, expect, it } from "vitest";
import { fitModel } from "../../../src/geometry";
import { readProject } from "../../../src/state";
import { choicesOf, fitOptions } from "../../../src/ui/fit/fitting";
import { drifting } from "../../geometry/flightpath-cases";

/** A project with no fixed k: fitOptions reads only that from it. */
const project = readProject(readFileSync("public/samples/chukchi/project.json", "utf8"));

describe("the full fit's choices, as the page's quick fits take them", () => {
  it("carry the film's drift: given them, a fit without leave-one-out is the full fit (within metres)", () => {
    // 2 % drift over the flight, 7 exact controls on the line: "auto" takes the drifting arc. Given
    // its path and weights but not its drift, the quick fit held one scale and erred 5-6 km at the
    // targets where the full fit errs 0.1-0.2 (seeds 1-3, measured by a review).
    for (const seed of [1, 2, 3]) {
      const sc = drifting(seed, 0.02);
      const full = fitModel("flightpath", sc.controls);
      const choices = choicesOf(full.diagnostics)!;
      expect(choices.arcDrift).toBe(true);
      const quick = fitModel("flightpath", sc.controls, { skipLeaveOneOut: true, ...fitOptions(project, choices) });
      for (const p of sc.targets) {
        const a = full.toMap(p.S, p.t),
          b = quick.toMap(p.S, p.t);
        // Measured: 1e-11 km on seeds 1 and 2, 2e-4 to 8e-4 km on seed 3, whose light heading weight
        // (1e-7) leaves the drift's valley flat, so that the refinement's start moves its end a little.
        expect(Math.hypot(a.X - b.X, a.Y - b.Y), `seed ${seed}`).toBeLessThan(0.005);
      }
    }
  });

  it("hold one scale where the full fit did", () => {
    const sc = drifting(1, 0);
    const full = fitModel("flightpath", sc.controls);
    const choices = choicesOf(full.diagnostics)!;
    expect(choices).not.toHaveProperty("arcDrift");
    expect(fitOptions(project, choices)).not.toHaveProperty("arcDrift");
  });
});
