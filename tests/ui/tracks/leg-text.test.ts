// A leg in words and cells, on legs worked by hand (tests/tracks/planar.test.ts has their arithmetic).
import { describe, expect, it } from "vitest";
import { planarFrame } from "../../../src/crs";
import { buildTracks, type Sighting } from "../../../src/tracks";
import { legCells, legColumns, legKey, legLines, legName } from "../../../src/ui/tracks/leg-text";
import { arrowShape, HEAD_LENGTH_PX } from "../../../src/ui/tracks/arrow-shape";

const s = (floe: string, strip: string, time: string, X: number, Y: number, sigma?: number): Sighting => ({
  floe,
  strip,
  time,
  X,
  Y,
  ...(sigma !== undefined ? { sigma } : {}),
});

// 12 km east in 6 h: 48 km/day, 55.56 cm/s, toward 90; errors 0.3 and 0.4: sigma 0.5 km, 2 km/day.
const [east, still] = buildTracks(
  [
    s("F1", "a", "2024-03-01T00:00Z", 100, 50, 0.3),
    s("F1", "b", "2024-03-01T06:00Z", 112, 50, 0.4),
    s("F1", "c", "2024-03-01T06:00Z", 112, 50, 0.4),
  ],
  planarFrame(1),
  false,
).tracks[0]!.legs;

describe("a leg in words", () => {
  it("names the arrow: floe, leg, speed, direction", () => {
    expect(legName(east!)).toBe("drift of floe F1, leg 1: 48.00 km/day toward 90.0°");
    expect(legKey(east!)).toBe("F1#1");
  });

  it("says on hover the strips, both speeds, the direction and its north, dt, distance, 1-sigma, truth", () => {
    expect(legLines(east!, false, { displacementKm: 0.25, speedKmPerDay: 1 })).toEqual([
      "floe F1, leg 1: strip a → strip b",
      "48.00 km/day (55.56 cm/s)",
      "toward 90.0° from grid north",
      "dt 6.00 h, 12.000 km",
      "±0.500 km (1σ), ±2.00 km/day",
      "error vs truth 0.250 km",
    ]);
    expect(legLines(east!, true)[2]).toBe("toward 90.0° from true north");
  });

  it("says why a number is missing: the same instant, no motion", () => {
    const lines = legLines(still!, false);
    expect(lines[1]).toBe("no speed: both sightings are at the same instant");
    expect(lines[2]).toBe("no direction: no motion");
    expect(lines[lines.length - 1]).toContain("are at the same instant");
    expect(legName(still!)).toBe("drift of floe F1, leg 2: no speed (the strips are at the same instant)");
  });

  it("has a cell for every column, the error columns with the truth only", () => {
    expect(legColumns(false, false)).toHaveLength(14);
    expect(legColumns(true, true)).toHaveLength(16);
    expect(legColumns(true, false)[12]).toBe("direction (° from true north)");
    expect(legCells(east!, false)).toEqual([
      ...["F1", "1", "a", "2024-03-01T00:00Z", "b", "2024-03-01T06:00Z"],
      ...["6.00", "12.000", "0.000", "12.000", "48.00", "55.56", "90.0", "0.500"],
    ]);
    expect(legCells(still!, true).slice(6)).toEqual([
      "0.00",
      "0.000",
      "0.000",
      "0.000",
      "–",
      "–",
      "–",
      "0.566",
      "–",
      "–",
    ]);
  });
});

describe("arrowShape", () => {
  it("ends the shaft inside the head, whatever the arrow's length and direction", () => {
    const r = arrowShape([10, 10], [10, 110]); // straight down the screen
    expect(r.angleDeg).toBe(90);
    expect(r.shaftEnd![0]).toBeCloseTo(10, 12);
    expect(r.shaftEnd![1]).toBeCloseTo(110 - 0.6 * HEAD_LENGTH_PX, 12);
    expect(arrowShape([0, 0], [-3, -4]).angleDeg).toBeCloseTo(-126.8699, 4);
  });

  it("draws the head alone when the arrow is within it, and no direction for no length", () => {
    expect(arrowShape([0, 0], [5, 0])).toEqual({ shaftEnd: undefined, angleDeg: 0 });
    expect(arrowShape([3, 3], [3, 3])).toEqual({ shaftEnd: undefined, angleDeg: undefined });
  });
});
