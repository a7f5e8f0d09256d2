import { readFileSync } from "node:fs";
import { describe, expect, it } from "vitest";
import { parseInstant } from "../../../src/geometry";
import { addStrip, chooseStrip, floeSightings, remove, type Project } from "../../../src/state";
import { floePickOf } from "../../../src/ui/tracks/floe-pick";
import { readTwoPassSample } from "../../../src/ui/two-pass-sample";

const dir = "public/samples/chukchi-two-pass/";
const truthText = readFileSync(dir + "truth.json", "utf8");
const { project } = readTwoPassSample(readFileSync(dir + "sample.json", "utf8"), truthText);
const truth = JSON.parse(truthText) as { strips: { sightings: { floe: string; time: string }[] }[] };
/** The sample with F5's sighting on strip B deleted, strip A current. */
const withoutB: Project = chooseStrip("A")(remove([], ["F5"])(chooseStrip("B")(project)));

describe("floePickOf: a floe picked on the current strip, and the strip of another time to predict it on", () => {
  it("picks it where the tracks place it, on the strip that lacks it, at the time that strip crossed its place", () => {
    const got = floePickOf(withoutB, "F5");
    if (!got || "problem" in got) throw new Error(`no pick: ${JSON.stringify(got)}`);
    const seen = floeSightings(withoutB).sightings.find((s) => s.strip === "A" && s.floe === "F5")!;
    expect(got.pick).toEqual({ floe: "F5", strip: "A", time: seen.time, X: seen.X, Y: seen.Y });
    expect(got.on.strip).toBe("B");
    // Strip B's time over F5's place of the day before, not over F5 (5.1 km on): measured 53 s from
    // the true sighting's, which at 9 km a day moves the prediction by 6 m.
    const trueB = truth.strips[1]!.sightings.find((s) => s.floe === "F5")!;
    const gap = Math.abs((parseInstant(got.on.time) as number) - (parseInstant(trueB.time) as number));
    expect(gap).toBeLessThan(120_000);
    expect(gap).toBeGreaterThan(0);
  });

  it("another strip whose fit is refused is one strip fewer to predict on; the current one's, no prediction and why", () => {
    // A third strip with a floe and no controls (as a strip still being set up is), then A current again.
    const added = addStrip()(withoutB);
    const floe = { id: "T1", floe: "F9", strip: [1, 1] as const, time: "2024-04-18T00:00:00Z" };
    const three = chooseStrip("A")({ ...added, targets: [floe] });
    const got = floePickOf(three, "F5");
    expect(got && "pick" in got ? [got.pick, got.on] : got).toEqual([
      (floePickOf(withoutB, "F5") as { pick: unknown }).pick,
      (floePickOf(withoutB, "F5") as { on: unknown }).on,
    ]);
    const onS1 = chooseStrip("S1")(three);
    expect(floePickOf(onS1, "T1")).toEqual({
      problem: "no prediction: strip S1: controls: need at least 2 enabled controls, got 0",
    });
  });

  it("none where every other strip has the floe, nor for a target that is not a floe's", () => {
    expect(floePickOf(project, "F5")).toBeUndefined();
    expect(floePickOf(chooseStrip("A")(project), "no such target")).toBeUndefined();
  });

  it("a time the tracks cannot read keeps out that target's prediction alone", () => {
    const timeOf = (id: string, time: string): Project => ({
      ...withoutB,
      targets: withoutB.targets.map((t) => (t.id === id ? { ...t, time } : t)),
    });
    expect(withoutB.targets.some((t) => t.id === "F6" && t.floe === "F6")).toBe(true);
    // Another floe's time unreadable (as an older save may hold it): F5 is predicted as before.
    const other = floePickOf(timeOf("F6", "12 March 1975"), "F5");
    expect(other && "pick" in other ? other.on : other).toEqual((floePickOf(withoutB, "F5") as { on: unknown }).on);
    // F5's own: no prediction, and why, in words rather than a member's path.
    expect(floePickOf(timeOf("F5", "2024-04-16 10:23"), "F5")).toEqual({
      problem:
        "no prediction: its time: '2024-04-16 10:23' has no time zone: add Z for UTC or the offset, e.g. 2024-04-16 10:23Z or 2024-04-16 10:23-08:00",
    });
  });
});
