// Legs against the truth: the displacement's error and the speed's, worked by hand and against PROJ's geod.
import { describe, expect, it } from "vitest";
import { planarFrame, projectedFrame, resolveCrs } from "../../src/crs";
import { buildTracks, legErrors, type Sighting } from "../../src/tracks";

const s = (floe: string, strip: string, time: string, X: number, Y: number): Sighting => ({ floe, strip, time, X, Y });

describe("legErrors on a planar map", () => {
  const frame = planarFrame(1);
  const tracks = buildTracks(
    [
      s("F", "a", "2024-03-01T00:00Z", 0, 0),
      s("F", "b", "2024-03-01T06:00Z", 12.1, -0.2),
      s("F", "c", "2024-03-01T06:00Z", 12.5, 0),
      s("G", "a", "2024-03-01T00:00Z", 5, 5),
      s("G", "b", "2024-03-01T06:00Z", 6, 5),
    ],
    frame,
    false,
  );
  const [f1, f2] = tracks.tracks[0]!.legs;
  const truth = [
    { floe: "F", strip: "a", X: 0, Y: 0 },
    { floe: "F", strip: "b", X: 12, Y: 0 },
    { floe: "F", strip: "c", X: 12, Y: 0 },
    { floe: "G", strip: "a", X: 5, Y: 5 }, // G's second sighting has no truth
  ];
  const errors = legErrors(tracks, truth, frame);

  it("the displacement's error is the length of (dX, dY) minus the true (dX, dY)", () => {
    // (12.1, -0.2) - (12, 0) = (0.1, -0.2).
    expect(errors.get(f1!)!.displacementKm).toBeCloseTo(Math.sqrt(0.05), 14);
    // Over 6 h: hypot(12.1, 0.2) km against 12 km, times 4 for km/day.
    expect(errors.get(f1!)!.speedKmPerDay).toBeCloseTo((Math.sqrt(146.45) - 12) * 4, 12);
  });

  it("a leg of zero dt has a displacement error and no speed error", () => {
    expect(f2!.dtHours).toBe(0);
    // Measured (0.4, 0.2) between b and c, truly no motion.
    expect(errors.get(f2!)!.displacementKm).toBeCloseTo(Math.hypot(0.4, 0.2), 14);
    expect(errors.get(f2!)!.speedKmPerDay).toBeUndefined();
  });

  it("a leg with one end's truth unknown is left out", () => {
    expect(errors.size).toBe(2);
    expect(errors.has(tracks.tracks[1]!.legs[0]!)).toBe(false);
    expect(legErrors(tracks, [], frame).size).toBe(0);
  });
});

describe("legErrors on a geographic map", () => {
  it("the true leg is measured on WGS 84: its speed is geod's distance over dt", () => {
    const frame = projectedFrame(resolveCrs("EPSG:3413") as string);
    // PROJ 9: echo "72 -150 72.3 -149.2" | geod +ellps=WGS84 -I -f %.10f -> 43247.277 m.
    const [XA, YA] = frame.toPlanar([-150, 72]),
      [XB, YB] = frame.toPlanar([-149.2, 72.3]);
    const tracks = buildTracks(
      [
        { floe: "F", strip: "1", time: "2024-03-01T00:00Z", X: XA, Y: YA },
        // Seen 300 m east (grid) of where it truly was.
        { floe: "F", strip: "2", time: "2024-03-02T00:00Z", X: XB + 300, Y: YB },
      ],
      frame,
      true,
    );
    const leg = tracks.tracks[0]!.legs[0]!;
    const e = legErrors(
      tracks,
      [
        { floe: "F", strip: "1", X: XA, Y: YA },
        { floe: "F", strip: "2", X: XB, Y: YB },
      ],
      frame,
    ).get(leg)!;
    expect(e.displacementKm).toBeCloseTo(0.3, 9);
    expect(e.speedKmPerDay! - (leg.speedKmPerDay! - 43.247277)).toBeCloseTo(0, 5);
  });
});
