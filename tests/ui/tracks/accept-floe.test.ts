import { readFileSync } from "node:fs";
import { describe, expect, it } from "vitest";
import {
  currentStripId,
  floeSightings,
  History,
  remove,
  chooseStrip,
  stripById,
  stripsOf,
  targetTime,
  deriveFrames,
  onStrip,
  setStripTime,
  type Project,
} from "../../../src/state";
import { acceptFloe } from "../../../src/ui/tracks/accept-floe";
import { readTwoPassSample } from "../../../src/ui/two-pass-sample";

const dir = "public/samples/chukchi-two-pass/";
const sampleText = readFileSync(dir + "sample.json", "utf8");
const truth = JSON.parse(readFileSync(dir + "truth.json", "utf8")) as {
  strips: { id: string; sightings: { floe: string; X: number; Y: number; time: string }[] }[];
};
const { project } = readTwoPassSample(sampleText, JSON.stringify({ ...truth, format: "unbend-two-pass-truth" }));
/** The simulator's own pick of each floe on each strip (sample.json), image pixels. */
const picks = JSON.parse(sampleText) as { strips: { id: string; targets: { floe?: string; strip: number[] }[] }[] };

/** The sample with floe F5's sighting on strip B deleted, strip A current: F5 is tracked no more. */
function withoutF5OnB(): Project {
  const onB = chooseStrip("B")(project);
  return chooseStrip("A")(remove([], [stripById(onB, "B")!.targets.find((t) => t.floe === "F5")!.id])(onB));
}
const trueOnB = (floe: string) => truth.strips.find((s) => s.id === "B")!.sightings.find((s) => s.floe === floe)!;

describe("acceptFloe: Enter on a floe's prediction adds the sighting on the other strip", () => {
  it("adds a target with the floe id on strip B (A stays current), where B's fit's inverse puts the position", () => {
    const p = withoutF5OnB();
    const seen = trueOnB("F5");
    const done = acceptFloe(p, { floe: "F5", strip: "B", time: seen.time, X: seen.X, Y: seen.Y });
    if ("problem" in done) throw new Error(done.problem);
    const q = done.command(p);
    expect(currentStripId(q)).toBe("A");
    expect(q.targets).toBe(p.targets);
    const before = stripById(p, "B")!.targets,
      after = stripById(q, "B")!.targets;
    expect(after.slice(0, -1)).toEqual(before);
    const added = after.at(-1)!;
    // T1: the first free T id on strip B, as the target tool names targets.
    expect(added).toMatchObject({ id: "T1", floe: "F5" });
    expect(added.time).toBeUndefined();
    // Through B's fit forward again (floeSightings, as the tracks place it): the predicted position, to 1e-9 km.
    const back = floeSightings(q).sightings.find((s) => s.strip === "B" && s.floe === "F5")!;
    expect(Math.hypot(back.X - seen.X, back.Y - seen.Y)).toBeLessThan(1e-9);
    // Against the simulator's own pick of F5 on B (0.1 km pixels): within the fit's error there
    // (2.3 px, 0.23 km, measured, along track; flightpath's target RMS on a strip is about 0.25 km).
    const pick = picks.strips[1]!.targets.find((t) => t.floe === "F5")!.strip;
    expect(Math.hypot(added.strip[0] - pick[0]!, added.strip[1] - pick[1]!)).toBeLessThan(4);
    // Its time is strip B's at its S: near the time the beam crossed the floe (2.3 s measured: the
    // 0.23 km along track at about 0.1 km/s).
    const onB = onStrip(q, "B")!;
    const [S] = deriveFrames(onB).strip.toST(added.strip[0], added.strip[1]);
    const when = targetTime(onB, added, S);
    expect(when && "time" in when && Math.abs(Date.parse(when.time) - Date.parse(seen.time))).toBeLessThan(4000);
    expect(done.label).toBe("add target T1 (floe F5) on strip Pass B, 17 April 2024");
    expect(done.said).toMatch(
      /^Added target T1 on strip Pass B, 17 April 2024: floe F5 where its prediction is \(col /,
    );
  });

  it("is one undoable step", () => {
    const p = withoutF5OnB();
    const seen = trueOnB("F5");
    const done = acceptFloe(p, { floe: "F5", strip: "B", time: seen.time, X: seen.X, Y: seen.Y });
    if ("problem" in done) throw new Error(done.problem);
    const h = new History<Project>(p);
    h.run(done.label, done.command);
    expect(stripsOf(h.current)[1]!.targets).toHaveLength(32 + 1);
    h.undo();
    expect(h.current).toBe(p);
    expect(h.undoLabel).toBeUndefined();
  });

  it("refuses, changing nothing, where the strip is not the project's, already has the floe, or the position is off its image", () => {
    const seen = trueOnB("F6");
    const at = { floe: "F6", time: seen.time, X: seen.X, Y: seen.Y };
    const problem = (p: Project, strip: string, over: Partial<typeof at> = {}) => {
      const done = acceptFloe(p, { ...at, ...over, strip });
      return "problem" in done ? done.problem : "accepted";
    };
    expect(problem(project, "Z")).toMatch(/^Floe F6 predicted on strip Z at X .*, but the project has no strip Z/);
    expect(problem(project, "B")).toContain("floe F6 is target F6 on strip Pass B, 17 April 2024 already");
    // 60 km east of the floe: beyond strip B's swath (its image is 50 km across).
    expect(problem(withoutF5OnB(), "B", { floe: "F5", X: seen.X + 60 })).toMatch(/off strip Pass B.*'s image/);
  });

  it("gives the target the prediction's time where its strip has none", () => {
    const p = chooseStrip("A")(setStripTime(undefined)(chooseStrip("B")(withoutF5OnB())));
    const seen = trueOnB("F5");
    const done = acceptFloe(p, { floe: "F5", strip: "B", time: "2024-04-17T12:00:00-08:00", X: seen.X, Y: seen.Y });
    if ("problem" in done) throw new Error(done.problem);
    expect(stripById(done.command(p), "B")!.targets.at(-1)!.time).toBe("2024-04-17T12:00:00-08:00");
  });
});
