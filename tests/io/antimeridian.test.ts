import fc from "fast-check";
import { describe, expect, it } from "vitest";
import { splitAtAntimeridian, wrapLongitude, writeGeoJson } from "../../src/io";

describe("GeoJSON at the antimeridian (RFC 7946 3.1.9)", () => {
  it("cuts a line where it crosses, at the latitude interpolated there, either way round", () => {
    expect(
      splitAtAntimeridian([
        [179, 70],
        [-179, 72],
      ]),
    ).toEqual([
      [
        [179, 70],
        [180, 71],
      ],
      [
        [-180, 71],
        [-179, 72],
      ],
    ]);
    expect(
      splitAtAntimeridian([
        [-178, 66],
        [179, 69],
        [177, 70],
      ]),
    ).toEqual([
      [
        [-178, 66],
        [-180, 68],
      ],
      [
        [180, 68],
        [179, 69],
        [177, 70],
      ],
    ]);
    // Out and back: three pieces.
    expect(
      splitAtAntimeridian([
        [179.5, 70],
        [-179.5, 70],
        [179.5, 70.5],
      ]),
    ).toHaveLength(3);
    // Not crossing, though near it, or crossing the prime meridian: one piece, unchanged.
    const near: [number, number][] = [
      [170, 65],
      [179.9, 66],
      [179.99, 66.5],
    ];
    expect(splitAtAntimeridian(near)).toEqual([near]);
    expect(
      splitAtAntimeridian([
        [-1, 51],
        [1, 52],
      ]),
    ).toEqual([
      [
        [-1, 51],
        [1, 52],
      ],
    ]);
    // Longitudes past 180 are wrapped first (a line given in 0..360).
    expect(
      splitAtAntimeridian([
        [178, 60],
        [182, 62],
      ]),
    ).toEqual([
      [
        [178, 60],
        [180, 61],
      ],
      [
        [-180, 61],
        [-178, 62],
      ],
    ]);
  });

  it("every piece stays within [-180, 180] with steps under 180 degrees, and no position is lost", () => {
    const lonlat = fc.tuple(
      fc.double({ min: -360, max: 360, noNaN: true }),
      fc.double({ min: -89, max: 89, noNaN: true }),
    );
    fc.assert(
      fc.property(fc.array(lonlat, { minLength: 2, maxLength: 30 }), (line) => {
        const pieces = splitAtAntimeridian(line);
        for (const p of pieces) {
          for (const [lon] of p) expect(Math.abs(lon)).toBeLessThanOrEqual(180);
          for (let i = 1; i < p.length; i++) expect(Math.abs(p[i]![0] - p[i - 1]![0])).toBeLessThanOrEqual(180);
        }
        // The input's points, in order, plus two made at each cut.
        expect(pieces.reduce((n, p) => n + p.length, 0)).toBe(line.length + 2 * (pieces.length - 1));
      }),
      { numRuns: 200 },
    );
    expect(wrapLongitude(190)).toBe(-170);
    expect(wrapLongitude(-190)).toBe(170);
    expect(wrapLongitude(180)).toBe(180);
    expect(wrapLongitude(-180)).toBe(-180);
  });

  it("a flight path over the antimeridian is written as a MultiLineString; points wrapped", () => {
    const doc = JSON.parse(
      writeGeoJson(
        {
          model: "m",
          targets: [],
          controls: [{ id: "A", enabled: true, col: 0, row: 0, lon: 185, lat: 66 }],
          path: [178, 66, 179.5, 66.2, -179.5, 66.4, -178, 66.6],
        },
        true,
      ),
    ) as { features: { geometry: { type: string; coordinates: unknown } }[] };
    const path = doc.features.find((f) => f.geometry.type !== "Point")!;
    expect(path.geometry.type).toBe("MultiLineString");
    expect(path.geometry.coordinates).toEqual([
      [
        [178, 66],
        [179.5, 66.2],
        [180, 66.30000000000001],
      ],
      [
        [-180, 66.30000000000001],
        [-179.5, 66.4],
        [-178, 66.6],
      ],
    ]);
    expect(doc.features.find((f) => f.geometry.type === "Point")!.geometry.coordinates).toEqual([-175, 66]);
  });
});
