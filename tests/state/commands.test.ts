import { describe, expect, it } from "vitest";
import { addControl, addTarget, idsOf, nextId, renameControl, renameProblem, type Project } from "../../src/state";
import { IDENTITY_LINE } from "../../src/strip";

const project: Project = {
  name: "ids",
  model: "flightpath",
  strip: { line: IDENTITY_LINE },
  map: { kind: "planar", kmPerUnit: 1, units: "km" },
  controls: [
    { id: "C1", strip: [0, 0], map: [0, 0], enabled: true },
    { id: "T1", strip: [50, 0], map: [50, 0], enabled: true },
  ],
  targets: [{ id: "C2", strip: [10, 5] }],
};

describe("one id, one point: a control and a target never share an id", () => {
  it("refuses a control's new name that a target has", () => {
    expect(renameProblem(project, "C1", "C2")).toBe("there is already a target called C2");
    expect(renameControl("C1", "C2")(project)).toBe(project);
    expect(renameProblem(project, "C1", "T1")).toBe("there is already a control called T1");
    expect(renameProblem(project, "C1", "C3")).toBeUndefined();
  });

  it("adds neither a control nor a target under an id the other has", () => {
    expect(addControl({ id: "C2", strip: [1, 1], map: [1, 1], enabled: true })(project)).toBe(project);
    expect(addTarget({ id: "T1", strip: [1, 1] })(project)).toBe(project);
    expect(addTarget({ id: "T2", strip: [1, 1] })(project).targets.map((t) => t.id)).toEqual(["C2", "T2"]);
  });

  it("numbers new points past the ids of both kinds, as the tools do", () => {
    expect(nextId(idsOf(project), "C")).toBe("C3");
    expect(nextId(idsOf(project), "T")).toBe("T2");
  });
});
