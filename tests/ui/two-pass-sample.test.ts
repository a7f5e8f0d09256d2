import { readFileSync } from "node:fs";
import { describe, expect, it } from "vitest";
import { currentStripId, floeSightings, stripsOf, writeProject, readProject } from "../../src/state";
import { buildTracks } from "../../src/tracks";
import { readTwoPassSample } from "../../src/ui/two-pass-sample";

const dir = "public/samples/chukchi-two-pass/";
const sampleText = readFileSync(dir + "sample.json", "utf8"),
  truthText = readFileSync(dir + "truth.json", "utf8");
const truth = JSON.parse(truthText) as {
  strips: { id: string; sightings: { floe: string; X: number; Y: number }[] }[];
  legs: { floe: string; distanceKm: number; dXKm: number; dYKm: number }[];
};

describe("the two-pass sample as a project", () => {
  const { project } = readTwoPassSample(sampleText, truthText);

  it("has both strips, the first current, with their controls, floes and times", () => {
    const strips = stripsOf(project);
    expect(strips.map((s) => s.strip.id)).toEqual(["A", "B"]);
    expect(currentStripId(project)).toBe("A");
    expect(strips.map((s) => s.controls.length)).toEqual([9, 9]);
    // docs/two-pass.md: 35 and 33 sightings.
    expect(strips.map((s) => s.targets.filter((t) => t.floe).length)).toEqual([35, 33]);
    for (const s of strips) expect(s.strip.time && "marks" in s.strip.time).toBe(true);
  });

  it("carries each sighting's true position from truth.json", () => {
    stripsOf(project).forEach((s, i) => {
      const seen = truth.strips[i]!.sightings;
      expect(s.targets.map((t) => t.truth)).toEqual(
        s.targets.map((t) => {
          const x = seen.find((v) => v.floe === t.floe)!;
          return [x.X, x.Y];
        }),
      );
    });
  });

  it("gives truth.json's 33 legs, within the drift error docs/two-pass.md measured", () => {
    const { sightings, frame } = floeSightings(project);
    const tracks = buildTracks(sightings, frame, false);
    const legs = tracks.tracks.flatMap((t) => t.legs.map((l) => ({ floe: t.floe, l })));
    expect(legs.map((x) => x.floe).sort()).toEqual(truth.legs.map((l) => l.floe).sort());
    const sq = legs.map(({ floe, l }) => {
      const want = truth.legs.find((t) => t.floe === floe)!;
      return (l.dXKm - want.dXKm) ** 2 + (l.dYKm - want.dYKm) ** 2;
    });
    const rms = Math.sqrt(sq.reduce((a, b) => a + b, 0) / sq.length);
    // Legs 0.28 km RMS on this sample (docs/two-pass.md, "Measured on the sample"; 0.40 before every
    // control informed the path and the arc path took the wind).
    expect(rms).toBeGreaterThan(0.2);
    expect(rms).toBeLessThan(0.35);
  });

  it("keeps everything through a project file", () => {
    expect(readProject(writeProject(project))).toEqual(project);
  });

  it("without truth.json has no truth, and refuses another format", () => {
    expect(stripsOf(readTwoPassSample(sampleText).project).every((s) => s.targets.every((t) => !t.truth))).toBe(true);
    expect(() => readTwoPassSample(truthText)).toThrow(/format/);
  });
});
