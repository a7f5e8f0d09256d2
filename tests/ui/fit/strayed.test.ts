import { readFileSync } from "node:fs";
import { describe, expect, it } from "vitest";
import { fitModel, type ModelTransform } from "../../../src/geometry";
import { deriveFrames, readProject, type Project } from "../../../src/state";
import { choicesOf, fitOptions, solve, strayed } from "../../../src/ui/fit/fitting";

const chukchi = readProject(readFileSync("public/samples/chukchi/project.json", "utf8"));

/** The project with control `id`'s map position moved by (dx, dy) map units (km). */
const moved = (p: Project, id: string, dx: number, dy: number): Project => ({
  ...p,
  controls: p.controls.map((c) => (c.id === id ? { ...c, map: [c.map[0] + dx, c.map[1] + dy] as const } : c)),
});

/** The least Jacobian determinant of the mapping over the strip and 30 km either side: below 0 it folds. */
function leastJacobian(fit: ModelTransform): number {
  const h = 1e-3;
  let least = Infinity;
  for (let s = -5; s <= 125; s += 1)
    for (let t = -30; t <= 30; t += 2) {
      const a = fit.toMap(s, t),
        b = fit.toMap(s + h, t),
        c = fit.toMap(s, t + h);
      least = Math.min(least, ((b.X - a.X) * (c.Y - a.Y) - (b.Y - a.Y) * (c.X - a.X)) / (h * h));
    }
  return least;
}

describe("a drag's quick fit leaves the full fit's choices once they no longer suit the controls", () => {
  const full = solve(chukchi);
  if (!full.ok) throw new Error(full.message);
  const choices = choicesOf(full.solution.diagnostics)!;

  it("holds the full fit's k and crab beside its choices, and passes neither to the fit", () => {
    const d = full.solution.diagnostics;
    if (d.model !== "flightpath") throw new Error("not flightpath");
    expect(choices.held).toEqual({ k: d.details.k.value, crab: d.details.crab.radians });
    expect(fitOptions(chukchi, choices)).not.toHaveProperty("held");
    expect(fitOptions(chukchi, choices)).not.toHaveProperty("k");
  });

  it("C7 dragged 6 km: with the choices the far range folds (k 11 % off); the quick fit chooses afresh and does not", () => {
    const p = moved(chukchi, "C7", 4.77, -3.65);
    const controls = deriveFrames(p).controls;
    const held = fitModel("flightpath", controls, { skipLeaveOneOut: true, ...fitOptions(p, choices) });
    expect(strayed(held.diagnostics, choices.held)).toBe(true);
    expect(leastJacobian(held)).toBeLessThan(0);
    const live = solve(p, true, choices);
    if (!live.ok) throw new Error(live.message);
    expect(strayed(live.solution.diagnostics, choices.held)).toBe(false);
    expect(leastJacobian(live.solution.fit)).toBeGreaterThan(0.5);
  });

  it("C7 nudged 0.5 km: the choices still suit, and are kept", () => {
    const p = moved(chukchi, "C7", 0.4, -0.3);
    const live = solve(p, true, choices);
    if (!live.ok || live.solution.diagnostics.model !== "flightpath") throw new Error("refused");
    expect(live.solution.diagnostics.details.path).toBe(choices.path);
    expect(live.solution.diagnostics.details.arcSmoothing).toBe(choices.arcSmoothing);
  });
});
