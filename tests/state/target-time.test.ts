import { describe, expect, it } from "vitest";
import { describeTarget, targetTimeProblem, type Project } from "../../src/state";
import { IDENTITY_LINE } from "../../src/strip";

const project: Project = {
  name: "times",
  model: "flightpath",
  strip: { line: IDENTITY_LINE },
  map: { kind: "planar", kmPerUnit: 1, units: "km" },
  controls: [],
  targets: [
    { id: "F5", floe: "F5", strip: [10, 5], time: "2024-04-16T10:23:22.860-08:00" },
    // As an older save may hold it: a time the tracks cannot read.
    { id: "T2", strip: [20, 5], time: "12 March 1975" },
  ],
};

describe("a target's time: ISO 8601 with a zone, or none", () => {
  it("refuses what parseInstant cannot read, saying the form wanted; takes a zoned time or an empty one", () => {
    expect(targetTimeProblem("2024-04-16 10:23")).toBe(
      "'2024-04-16 10:23' has no time zone: add Z for UTC or the offset, e.g. 2024-04-16 10:23Z or 2024-04-16 10:23-08:00",
    );
    expect(targetTimeProblem("12 March 1975")).toMatch(/^'12 March 1975' is not an ISO 8601 time with a zone, e\.g\. /);
    expect(targetTimeProblem("2024-02-30T10:00Z")).toBe("'2024-02-30T10:00Z': month 2 of 2024 has no day 30");
    expect(targetTimeProblem("2024-04-16T10:23Z")).toBeUndefined();
    expect(targetTimeProblem(" 2024-04-16 10:23-08:00 ")).toBeUndefined();
    expect(targetTimeProblem("")).toBeUndefined();
  });

  it("describeTarget changes nothing for a time it cannot read, and gives one it can", () => {
    expect(describeTarget("F5", "", "2024-04-16 10:23")(project)).toBe(project);
    expect(describeTarget("F5", "a label", "12 March 1975")(project)).toBe(project);
    const given = describeTarget("F5", "", "2024-04-16T10:23Z")(project);
    expect(given.targets[0]).toEqual({ id: "F5", floe: "F5", strip: [10, 5], time: "2024-04-16T10:23Z" });
    expect(describeTarget("F5", "", "")(project).targets[0]).toEqual({ id: "F5", floe: "F5", strip: [10, 5] });
  });

  it("keeps a time the target holds already, so its label can still be changed", () => {
    const labelled = describeTarget("T2", "lead", "12 March 1975")(project);
    expect(labelled.targets[1]).toEqual({ id: "T2", label: "lead", strip: [20, 5], time: "12 March 1975" });
  });
});
