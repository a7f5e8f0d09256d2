import { readFileSync } from "node:fs";
import { describe, expect, it, vi } from "vitest";
import { fitModel } from "../../../src/geometry";
import { addStrip, chooseStrip, floeSightings, moveControl, setFlightLine, stripsOf } from "../../../src/state";
import { ProjectTracks } from "../../../src/ui/tracks/project-tracks";
import type { FloeSighting } from "../../../src/ui/tracks/tracks-ui";
import { readTwoPassSample } from "../../../src/ui/two-pass-sample";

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

/** A ProjectTracks whose shows and sayings are recorded. */
function recorded() {
  const shown: (readonly FloeSighting[])[] = [],
    said: string[] = [];
  const tracks = new ProjectTracks(
    { show: (s) => (shown.push(s), Promise.resolve(undefined)) },
    (t) => void said.push(t),
  );
  return { tracks, shown, said };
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

  it("says a strip's problem once and shows nothing; a project without floes leaves others' tracks alone", async () => {
    const { tracks, shown, said } = recorded();
    // An empty strip with a floe: too few controls to fit.
    const added = addStrip()(project);
    const bad = { ...added, targets: [{ id: "T1", floe: "F1", strip: [1, 1] as const, time: "2024-04-18T00:00:00Z" }] };
    await tracks.draw(bad);
    await tracks.draw(bad);
    expect(said).toHaveLength(1);
    expect(said[0]).toMatch(/^The floes' tracks: strip S1: /);
    expect(shown).toEqual([]); // nothing was shown before: nothing to clear
    const none = { ...chooseStrip("A")(project), others: undefined };
    const noFloes = { ...none, targets: none.targets.map(({ floe: _f, ...t }) => t) };
    await tracks.draw(noFloes);
    expect(shown).toEqual([]);
  });
});
