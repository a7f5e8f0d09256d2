import { readFileSync } from "node:fs";
import { describe, expect, it } from "vitest";
import { DEFAULT_MODEL } from "../../src/geometry";
import { controlQuality, solve } from "../../src/ui/fitting";
import { History } from "../../src/ui/history";
import { moveControl, setEnabled, setModel, type Project } from "../../src/ui/project";
import { readLing1978 } from "../../src/ui/sample";

const sample = readLing1978(readFileSync(new URL("../../public/samples/ling1978-table1.csv", import.meta.url), "utf8"));
const project: Project = { model: DEFAULT_MODEL, controls: sample.controls, targets: sample.targets, kmPerUnit: sample.kmPerUnit };

describe("the Ling 1978 sample", () => {
  it("has controls A-E and five test points with the paper's column (6)", () => {
    expect(sample.controls.map((c) => c.id)).toEqual(["A", "B", "C", "D", "E"]);
    expect(sample.targets).toHaveLength(5);
    expect(sample.paper[0]!.paper).toEqual([6.42, 7.81]);
    expect(sample.kmPerUnit).toBeCloseTo(20 / 12.6, 12);
  });
});

describe("project commands", () => {
  it("move a control in the strip or the map frame only", () => {
    const p = moveControl("C", "strip", 31, 0.5)(project);
    expect(p.controls[2]).toMatchObject({ id: "C", S: 31, t: 0.5, X: 41.7, Y: 0.4 });
    const q = moveControl("C", "map", 42, 1)(project);
    expect(q.controls[2]).toMatchObject({ S: 30.6, t: 0, X: 42, Y: 1 });
    expect(project.controls[2]).toMatchObject({ S: 30.6, X: 41.7 }); // the original is untouched
    expect(moveControl("Z", "map", 0, 0)(project)).toBe(project);
  });

  it("enable, disable and choose a model; no-ops return the same project", () => {
    expect(setEnabled("B", true)(project)).toBe(project);
    expect(setEnabled("B", false)(project).controls[1]!.enabled).toBe(false);
    expect(setModel("ling1978")(project).model).toBe("ling1978");
    expect(setModel(DEFAULT_MODEL)(project)).toBe(project);
    expect(setModel("no-such-model")(project)).toBe(project);
  });
});

describe("solve", () => {
  it("ling1978 reproduces the paper's column (6) within 0.014", () => {
    const out = solve(setModel("ling1978")(project));
    if (!out.ok) throw new Error(out.message);
    sample.paper.forEach((p, i) => {
      expect({ X: out.solution.targets[2 * i]!, Y: out.solution.targets[2 * i + 1]! }).toBeNearPoint({ X: p.paper[0], Y: p.paper[1] }, 0.014);
    });
  });

  it("a refused fit is a message, not a throw", () => {
    const out = solve(setModel("tps")(project));
    expect(out.ok).toBe(false);
    if (!out.ok) expect(out.message).toMatch(/^tps: .*singular/);
  });

  it("undo after a move gives back bit-identical projections", () => {
    const h = new History(project);
    const before = solve(h.current);
    h.run("move", moveControl("C", "map", 41.7, 2));
    const moved = solve(h.current);
    h.undo();
    const after = solve(h.current);
    if (!before.ok || !moved.ok || !after.ok) throw new Error("fit failed");
    expect(Array.from(moved.solution.targets)).not.toEqual(Array.from(before.solution.targets));
    expect(Array.from(after.solution.targets)).toEqual(Array.from(before.solution.targets));
  });

  it("reports per-control quality: the model's own where given, else the residual through toMap", () => {
    const fp = solve(project);
    if (!fp.ok) throw new Error(fp.message);
    const q = controlQuality(fp.solution);
    expect(q.get("A")!.leaveOneOut).toBeGreaterThan(0);
    const sim = solve(setModel("similarity2")(project));
    if (!sim.ok) throw new Error(sim.message);
    const r = controlQuality(sim.solution);
    expect(r.get("A")!.residual).toBeLessThan(1e-9); // similarity2 passes through the first and last
    expect(r.get("C")!.residual).toBeGreaterThan(0.01);
    expect(Number.isNaN(r.get("C")!.leaveOneOut)).toBe(true);
  });
});
