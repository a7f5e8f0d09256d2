import { readFileSync } from "node:fs";
import { describe, expect, it } from "vitest";
import { floeSightings, StripProblem, stripsOf, withStrips, type Project, type Strip } from "../../../src/state";
import { buildTracks } from "../../../src/tracks";
import { NONE_LEFT_OUT, ProjectTracks } from "../../../src/ui/tracks/project-tracks";
import type { FloeSighting } from "../../../src/ui/tracks/tracks-ui";
import { readTwoPassSample } from "../../../src/ui/two-pass-sample";
import { statusLine } from "./status-line";

const dir = "public/samples/chukchi-two-pass/";
const { project } = readTwoPassSample(
  readFileSync(dir + "sample.json", "utf8"),
  readFileSync(dir + "truth.json", "utf8"),
);
const [A, B] = stripsOf(project) as [Strip, Strip];

/** A third pass a day after B (B's film, controls and floes, its times a day on), with the first `controls` of B's controls. */
function withPassC(controls: number): Project {
  const later = (time: string) => time.replace("2024-04-17", "2024-04-18");
  const time = B.strip.time;
  const C: Strip = {
    ...B,
    strip: {
      ...B.strip,
      id: "C",
      name: "Pass C, 18 April 2024",
      ...(time && "marks" in time ? { time: { marks: time.marks.map((m) => ({ ...m, time: later(m.time) })) } } : {}),
    },
    controls: B.controls.slice(0, controls),
    targets: B.targets.map((t) => (t.time !== undefined ? { ...t, time: later(t.time) } : t)),
  };
  return withStrips(project, [A, B, C], 0);
}

const legsOf = (placed: ReturnType<typeof floeSightings>) =>
  buildTracks(placed.sightings, placed.frame, false).tracks.flatMap((t) =>
    t.legs.map((l) => `${t.floe} ${l.from.strip}-${l.to.strip}`),
  );

describe("a project with one strip whose fit is refused", () => {
  const fitted = withPassC(B.controls.length);
  const refused = withPassC(1); // too few
  const A_B = floeSightings(project);

  it("fitted, C gives its own sightings and a second leg for each floe (what the refusal takes away)", () => {
    const all = floeSightings(fitted);
    expect(all.sightings.filter((s) => s.strip === "C")).toHaveLength(B.targets.length);
    expect(legsOf(all).filter((l) => l.endsWith("B-C"))).toHaveLength(legsOf(A_B).length);
  });

  it("floeSightings refuses the project by default, naming the strip and why (the command line's way)", () => {
    expect(() => floeSightings(refused)).toThrow(StripProblem);
    expect(() => floeSightings(refused)).toThrow(/^strip C: controls: need at least 2 enabled controls, got 1$/);
  });

  it("floeSightings, leaving refused strips out, gives the other strips' sightings and legs, C's problem in `refused`", () => {
    const placed = floeSightings(refused, { refused: "leave out" });
    expect(placed.sightings).toEqual(A_B.sightings);
    expect(placed.sightings.some((s) => s.strip === "C")).toBe(false);
    expect(legsOf(placed)).toEqual(legsOf(A_B));
    expect(legsOf(placed).length).toBeGreaterThan(0);
    expect(placed.fits.map((f) => f.id)).toEqual(["A", "B"]);
    expect(placed.unplaced).toEqual([]);
    expect(placed.refused.map((u) => [u.stripIndex, u.strip, u.member, u.what, u.target])).toEqual([
      [2, "C", "controls", "need at least 2 enabled controls, got 1", undefined],
    ]);
  });

  it("the app's tracks show A's and B's sightings and say which strip is left out and why", async () => {
    const shown: (readonly FloeSighting[])[] = [],
      status = statusLine(),
      said = status.said;
    const tracks = new ProjectTracks({ show: (s) => (shown.push(s), Promise.resolve(undefined)) }, status);
    const got = tracks.sightingsOf(refused);
    expect(got.sightings.map(({ truth: _t, ...s }) => s)).toEqual(A_B.sightings);
    await tracks.draw(refused);
    expect(shown).toHaveLength(1);
    expect(shown[0]!.map((s) => s.strip)).toEqual(A_B.sightings.map((s) => s.strip));
    const n = B.targets.filter((t) => t.floe !== undefined).length;
    expect(said).toEqual([
      [
        `The floes' tracks leave out ${n} sightings, and the legs that need them: ` +
          `strip Pass C, 18 April 2024 (its ${n} sightings): need at least 2 enabled controls, got 1.`,
        true,
      ],
    ]);
    expect(status.shows).toEqual({ text: said[0]![0], problem: true });
    // Fitted again, C's sightings are back, nothing more is said, and the status line no longer says C is left out.
    await tracks.draw(fitted);
    expect(shown.at(-1)!.filter((s) => s.strip === "C")).toHaveLength(n);
    expect(said).toHaveLength(1);
    expect(status.shows).toEqual({ text: NONE_LEFT_OUT, problem: false });
  });

  it("a left-out strip's problem is taken back only while the status line still says it", async () => {
    const status = statusLine();
    const tracks = new ProjectTracks({ show: () => Promise.resolve(undefined) }, status);
    await tracks.draw(refused);
    const problem = status.shows.text;
    expect(problem).toMatch(/^The floes' tracks leave out /);
    // Something else said since: it stays when C fits again.
    status.say("Moved control B3.", false);
    await tracks.draw(fitted);
    expect(status.shows).toEqual({ text: "Moved control B3.", problem: false });
    // Refused again, the problem is said again (it had gone), and taken back again.
    await tracks.draw(refused);
    expect(status.shows).toEqual({ text: problem, problem: true });
    await tracks.draw(fitted);
    expect(status.shows).toEqual({ text: NONE_LEFT_OUT, problem: false });
    // Fitted still: nothing more is said.
    await tracks.draw(fitted);
    expect(status.said.map(([t]) => t)).toEqual([problem, "Moved control B3.", problem]);
  });
});
