import { readFileSync } from "node:fs";
import { describe, expect, it, vi } from "vitest";
import { fitModel } from "../../../src/geometry";
import {
  addStrip,
  chooseStrip,
  floeSightings,
  moveControl,
  setFlightLine,
  stripNameOf,
  stripsOf,
  type Project,
} from "../../../src/state";
import { buildTracks } from "../../../src/tracks";
import { NONE_LEFT_OUT, ProjectTracks } from "../../../src/ui/tracks/project-tracks";
import type { FloeSighting } from "../../../src/ui/tracks/tracks-ui";
import { readTwoPassSample } from "../../../src/ui/two-pass-sample";
import { statusLine } from "./status-line";

// fitModel counted (state's floeSightings and ProjectTracks both call it).
vi.mock("../../../src/geometry", async (original) => {
  const m = await original<typeof import("../../../src/geometry")>();
  return { ...m, fitModel: vi.fn(m.fitModel) };
});

const dir = "public/samples/chukchi-two-pass/";
const { project } = readTwoPassSample(
  readFileSync(dir + "sample.json", "utf8"),
  readFileSync(dir + "truth.json", "utf8"),
);

/** A ProjectTracks whose shows and sayings are recorded, on a status line of its own (`said`: its texts). */
function recorded() {
  const shown: (readonly FloeSighting[])[] = [],
    status = statusLine(),
    said: string[] = [];
  const tracks = new ProjectTracks(
    { show: (s) => (shown.push(s), Promise.resolve(undefined)) },
    { say: (t, problem) => (said.push(t), status.say(t, problem)), takeBack: status.takeBack },
  );
  return { tracks, shown, said, status };
}

describe("ProjectTracks: the project's floe sightings for app.tracks", () => {
  it("gives floeSightings' sightings, each with its target's truth", async () => {
    const { tracks, shown } = recorded();
    await tracks.draw(project);
    const want = floeSightings(project).sightings;
    expect(shown).toHaveLength(1);
    expect(shown[0]!.map(({ truth: _t, ...s }) => s)).toEqual(want);
    // Planar km: the truth is truth.json's numbers as they are, the target's.
    const truthOf = (s: (typeof want)[number]) => stripsOf(project)[s.stripIndex]!.targets[s.targetIndex]!.truth;
    expect(shown[0]!.map((s) => s.truth)).toEqual(want.map(truthOf));
    expect(shown[0]!.every((s) => s.truth)).toBe(true);
  });

  it("refits only the strip whose controls changed", async () => {
    const { tracks, shown } = recorded();
    const fits = vi.mocked(fitModel);
    fits.mockClear();
    await tracks.draw(project);
    expect(fits).toHaveBeenCalledTimes(2);
    await tracks.draw(project);
    expect(fits).toHaveBeenCalledTimes(2);
    const moved = moveControl("C1", "map", [5.5, 5.9])(project); // on strip A, the current one
    await tracks.draw(moved);
    expect(fits).toHaveBeenCalledTimes(3);
    fits.mockClear();
    const [before, after] = [shown[0]!, shown[2]!];
    const onB = (s: readonly FloeSighting[]) => s.filter((x) => x.strip === "B");
    // B's positions are the very same numbers (its fit kept); A's moved, as a fresh floeSightings has them.
    expect(onB(after)).toEqual(onB(before));
    expect(after.map(({ truth: _t, ...s }) => s)).toEqual(floeSightings(moved).sightings);
    expect(after.find((x) => x.strip === "A")!.X).not.toBe(before.find((x) => x.strip === "A")!.X);
  });

  it("refits a strip whose flight line changed, its controls array the same", async () => {
    const { tracks, shown } = recorded();
    await tracks.draw(project);
    // The line tilted on strip A (the controls array kept): every control's and floe's S and t move.
    const tilted = setFlightLine({ p1: [1250, 300] })(project);
    expect(tilted.controls).toBe(project.controls);
    await tracks.draw(tilted);
    const onA = (s: readonly FloeSighting[]) => s.filter((x) => x.strip === "A").map(({ truth: _t, ...x }) => x);
    expect(onA(shown[1]!)).toEqual(onA(floeSightings(tilted).sightings));
    expect(onA(shown[1]!)[0]!.X).not.toBeCloseTo(onA(shown[0]!)[0]!.X, 3);
  });

  it("says a strip's problem once and shows the other strips'; a project without floes leaves others' tracks alone", async () => {
    const { tracks, shown, said } = recorded();
    // An empty strip with a floe: too few controls to fit.
    const added = addStrip()(project);
    const bad = { ...added, targets: [{ id: "T1", floe: "F1", strip: [1, 1] as const, time: "2024-04-18T00:00:00Z" }] };
    await tracks.draw(bad);
    await tracks.draw(bad);
    expect(said).toHaveLength(1);
    expect(said[0]).toMatch(/^The floes' tracks leave out one sighting, and the legs that need it: strip S1 /);
    // A's and B's sightings, as they are without the empty strip.
    expect(shown).toHaveLength(2);
    expect(shown[0]!.map(({ truth: _t, ...s }) => s)).toEqual(floeSightings(project).sightings);
    const none = { ...chooseStrip("A")(project), others: undefined };
    const noFloes = { ...none, targets: none.targets.map(({ floe: _f, ...t }) => t) };
    const before = shown.length;
    await tracks.draw(noFloes);
    await tracks.draw(noFloes);
    expect(shown.at(-1)).toEqual([]); // what was shown is cleared once
    expect(shown).toHaveLength(before + 1);
  });

  it("leaves out a floe target whose time cannot be read, alone: the other floes' legs stay, and it is named by id and strip", async () => {
    // As a file or an older save may hold it (the targets table refuses it now): F5 on strip A, the current one.
    const timeOf = (q: Project, time: string): Project => ({
      ...q,
      targets: q.targets.map((t) => (t.id === "F5" ? { ...t, time } : t)),
    });
    const all = floeSightings(project);
    const legsOf = (sightings: typeof all.sightings) =>
      buildTracks(sightings, all.frame, false).tracks.reduce((n, t) => n + t.legs.length, 0);
    // truth.json's 33 legs, each floe seen once on each strip.
    expect(legsOf(all.sightings)).toBe(33);
    const { tracks, shown, said, status } = recorded();
    for (const [time, why] of [
      ["2024-04-16 10:23", "'2024-04-16 10:23' has no time zone: add Z for UTC or the offset, e.g. 2024-04-16 10:23Z"],
      ["12 March 1975", "'12 March 1975' is not an ISO 8601 time with a zone, e.g. 2024-03-01T14:05:00Z"],
    ] as const) {
      const bad = timeOf(project, time);
      const placed = floeSightings(bad);
      expect(placed.unplaced.map((u) => [u.target, u.strip, u.member])).toEqual([["F5", "A", "targets[4].time"]]);
      // Every sighting but F5's on A: F5's one leg goes, the other 32 stay.
      expect(placed.sightings).toEqual(all.sightings.filter((s) => !(s.strip === "A" && s.target === "F5")));
      expect(legsOf(placed.sightings)).toBe(32);
      await tracks.draw(bad);
      expect(shown.at(-1)!.map(({ truth: _t, ...s }) => s)).toEqual(placed.sightings);
      const name = stripNameOf(stripsOf(bad)[0]!);
      expect(said.at(-1)).toContain(`target F5 (floe F5) on strip ${name}: ${why}`);
      expect(said.at(-1)).not.toContain("targets[4]");
      expect(status.shows).toEqual({ text: said.at(-1), problem: true });
    }
    expect(said).toHaveLength(2);
    // Put right, every leg is back, nothing more is said, and the problem leaves the status line.
    await tracks.draw(project);
    expect(shown.at(-1)).toHaveLength(all.sightings.length);
    expect(said).toHaveLength(2);
    expect(status.shows).toEqual({ text: NONE_LEFT_OUT, problem: false });
  });
});
