import { readFileSync } from "node:fs";
import { describe, expect, it } from "vitest";
import { fitModel, type Caution } from "../../../src/geometry";
import { deriveFrames, readProject } from "../../../src/state";
import { adviceFor, cautionsIn } from "../../../src/ui/panels/advice";
import { fullFit } from "../../../src/ui/fit/full-fit";

/** The page's full fit says when a crab given contradicts the controls, as the command line does (fixedContradicts). */
const DEG = Math.PI / 180;

describe("fullFit with a crab from the log", () => {
  it("on the Chukchi sample, where given -3 deg the fit still passes through every control", () => {
    const p = readProject(
      readFileSync(new URL("../../../public/samples/chukchi/project.json", import.meta.url), "utf8"),
    );
    const { controls } = deriveFrames(p);
    const fit = fitModel("flightpath", controls, { crab: -3 * DEG });
    const worst = Math.max(
      ...controls.map((c) => {
        const q = fit.toMap(c.S, c.t);
        return Math.hypot(q.X - c.X, q.Y - c.Y);
      }),
    );
    // The residuals alone cannot tell: under 2 m against 0.2 m free.
    expect(worst).toBeLessThan(0.002);
    // The page's full fit says so, with its advice.
    const reply = fullFit({ ...p, crabDegrees: -3 });
    if (!reply.ok) throw new Error(reply.message);
    const c = cautionsIn(reply.diagnostics).find((x: Caution) => x.kind === "fixed-contradicts");
    // Exact controls: no scatter, no standard deviation; 2 deg apart is the bound.
    expect(c?.text).toMatch(
      /^a crab of -3°, as given, contradicts the controls, which show 3\.59° when it is left to flightpath \(6\.6° apart\)/,
    );
    expect(reply.diagnostics.warnings).toContain(c?.text);
    expect(adviceFor(c!)).toContain('"crab from the log"');
    expect(adviceFor(c!)).not.toContain("Measure k");
    // k wrong and the crab right: k alone is named, and the advice is k's.
    const kWrong = fullFit({ ...p, k: 1.5, crabDegrees: 3.6 });
    const kc = kWrong.ok
      ? cautionsIn(kWrong.diagnostics).find((x: Caution) => x.kind === "fixed-contradicts")
      : undefined;
    expect(kc?.given).toEqual(["k"]);
    expect(kc?.text).toMatch(/^k = 1\.5, as given, contradicts the controls/);
    expect(adviceFor(kc!)).toContain("Measure k");
    expect(adviceFor(kc!)).not.toContain("crab from the log");
    // Its own crab, 3.59 deg, given to two figures: nothing said.
    const own = fullFit({ ...p, crabDegrees: 3.6 });
    expect(own.ok && cautionsIn(own.diagnostics).some((x) => x.kind === "fixed-contradicts")).toBe(false);
  });
});
