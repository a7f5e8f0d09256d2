import { readFileSync } from "node:fs";
import { describe, expect, it } from "vitest";
import { controlQuality, solve } from "../../src/ui/fit/fitting";
import { History, moveControl, setEnabled, setModel } from "../../src/state";
import { readLing1978 } from "../../src/ui/sample";
import { errorEstimates } from "../../src/ui/panels/targets-table";

const sample = readLing1978(readFileSync(new URL("../../public/samples/ling1978-table1.csv", import.meta.url), "utf8"));
const project = sample.project;
const paper = sample.paper!;

describe("the Ling 1978 sample", () => {
  it("has controls A-E and five test points with the paper's column (6), the strip's rows = -t", () => {
    expect(project.controls.map((c) => c.id)).toEqual(["A", "B", "C", "D", "E"]);
    expect(project.targets).toHaveLength(5);
    expect(paper.rows[0]!.paper).toEqual([6.42, 7.81]);
    expect(paper.kmPerUnit).toBeCloseTo(20 / 12.6, 12);
    // Test point 1 is at S = 4.6, t = 7.8 in Table 1: pixel col 4.6, row -7.8.
    expect(project.targets[0]!.strip).toEqual([4.6, -7.8]);
  });
});

describe("project commands", () => {
  it("move a control in the strip or the map frame only", () => {
    const p = moveControl("C", "strip", [31, -0.5])(project);
    expect(p.controls[2]).toMatchObject({ id: "C", strip: [31, -0.5], map: [41.7, 0.4] });
    const q = moveControl("C", "map", [42, 1])(project);
    expect(q.controls[2]).toMatchObject({ strip: [30.6, 0], map: [42, 1] });
    expect(project.controls[2]).toMatchObject({ strip: [30.6, 0], map: [41.7, 0.4] }); // the original is untouched
    expect(moveControl("Z", "map", [0, 0])(project)).toBe(project);
  });

  it("enable, disable and choose a model; no-ops return the same project", () => {
    expect(setEnabled("B", true)(project)).toBe(project);
    expect(setEnabled("B", false)(project).controls[1]!.enabled).toBe(false);
    expect(setModel("ling1978")(project).model).toBe("ling1978");
    expect(setModel("flightpath")(project)).toBe(project);
    expect(setModel("no-such-model")(project)).toBe(project);
  });
});

describe("solve", () => {
  it("ling1978 reproduces the paper's column (6) within 0.014 through the pixel frame", () => {
    const out = solve(setModel("ling1978")(project));
    if (!out.ok) throw new Error(out.message);
    paper.rows.forEach((p, i) => {
      expect({ X: out.solution.targets[2 * i]!, Y: out.solution.targets[2 * i + 1]! }).toBeNearPoint(
        { X: p.paper[0], Y: p.paper[1] },
        0.014,
      );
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
    h.run("move", moveControl("C", "map", [41.7, 2]));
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

  it("estimates each target's error from the neighbouring controls' leave-one-out errors", () => {
    const fp = solve(project);
    if (!fp.ok) throw new Error(fp.message);
    const q = controlQuality(fp.solution);
    const est = errorEstimates(fp.solution);
    const c = fp.solution.derived.controls;
    // Test point 1 (S = 4.6) lies between A (S = 0) and B (S = 13.4).
    const a = q.get("A")!.leaveOneOut,
      b = q.get("B")!.leaveOneOut;
    const u = (4.6 - c[0]!.S) / (c[1]!.S - c[0]!.S);
    expect(est[0]).toBeCloseTo(a + u * (b - a), 12);
  });

  it("measures truth errors against the targets' measured positions (Table 1) in km", () => {
    const out = solve(setModel("ling1978")(project));
    if (!out.ok) throw new Error(out.message);
    // Table 1's measured position of test point 1 is (6.8, 7.7).
    expect([out.solution.truth[0], out.solution.truth[1]]).toEqual([6.8, 7.7]);
  });
});

describe("diagnostics in words", () => {
  it("says k and the crab with their uncertainty, and where they came from", async () => {
    const { describeEstimates } = await import("../../src/ui/panels/diagnostics-panel");
    expect(
      describeEstimates({
        k: { value: 0.99779, sd: 0.0041, source: "estimated" },
        crab: { degrees: 3.541, sdDegrees: 0.21, source: "estimated" },
        path: "spline",
      }),
    ).toBe("k estimated: 0.9978 ± 0.0041; crab estimated: 3.54° ± 0.21°; path: smoothing spline in S.");
    expect(describeEstimates({ k: { value: 1, sd: NaN, source: "assumed" } })).toBe("k assumed: 1.");
    // A value to its uncertainty's two figures, not past them: the "3.24 deg +- 63 deg".
    expect(
      describeEstimates({
        k: { value: 0.99779, sd: 0.022, source: "estimated" },
        crab: { degrees: 3.2412, sdDegrees: 63.4, source: "estimated" },
      }),
    ).toBe("k estimated: 0.998 ± 0.022; crab estimated: 3° ± 63°.");
    expect(describeEstimates({})).toBe("");
  });
});
