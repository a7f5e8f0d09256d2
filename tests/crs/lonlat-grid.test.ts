import { describe, expect, it } from "vitest";
import {
  circleRing,
  EXACT_LIMIT,
  localAeqd,
  lonLatInto,
  nominalMetres,
  projectedFrame,
  resolveCrs,
  wrapNear,
} from "../../src/crs";

const frame3413 = projectedFrame(resolveCrs("EPSG:3413") as string);
const rad = Math.PI / 180;
const groundM = (a: readonly number[], b: readonly number[]) =>
  111_320 * Math.hypot((a[0]! - b[0]!) * Math.cos(a[1]! * rad), a[1]! - b[1]!);

/** A strip-sized block of points (130 km x 50 km) about (lon, lat), planar. */
function block(frame: ReturnType<typeof projectedFrame>, lon: number, lat: number, n: number): Float64Array {
  const [cx, cy] = frame.toPlanar([lon, lat]);
  const xy = new Float64Array(2 * n),
    side = Math.ceil(Math.sqrt(n));
  for (let i = 0; i < n; i++) {
    xy[2 * i] = cx - 65_000 + ((i % side) / side) * 130_000 + 17.3 * (i % 7);
    xy[2 * i + 1] = cy - 25_000 + (Math.floor(i / side) / side) * 50_000;
  }
  return xy;
}

describe("planar -> lon/lat for drawing", () => {
  for (const [name, frame] of [
    ["EPSG:3413", frame3413],
    ["local AEQD", projectedFrame(localAeqd(-163, 70.5))],
    ["UTM 4N", projectedFrame(resolveCrs("UTM 4N") as string)],
  ] as const) {
    it(`${name}: 10,000 points within the tolerance of the exact inverse`, () => {
      const xy = block(frame, -163, 70.5, 10_000),
        out = new Float64Array(xy.length);
      for (const tol of [5, 50]) {
        lonLatInto(frame, xy, out, -163, tol);
        let worst = 0;
        for (let i = 0; i < 10_000; i += 3)
          worst = Math.max(
            worst,
            groundM(frame.fromPlanar(xy[2 * i]!, xy[2 * i + 1]!), [out[2 * i]!, out[2 * i + 1]!]),
          );
        expect(worst).toBeLessThanOrEqual(tol);
        // Not exact either: the grid did the work (else this test proves nothing about it).
        expect(worst).toBeGreaterThan(0);
      }
    });
  }

  it("few points are exact; non-finite points give NaN", () => {
    const xy = block(frame3413, -163, 70.5, EXACT_LIMIT);
    xy[0] = NaN;
    const out = lonLatInto(frame3413, xy, new Float64Array(xy.length), -163, 50);
    expect(out[0]).toBeNaN();
    expect(out[1]).toBeNaN();
    const [lon, lat] = frame3413.fromPlanar(xy[2]!, xy[3]!);
    expect([out[2], out[3]]).toEqual([lon, lat]);
  });

  it("longitudes stay near the reference across the antimeridian", () => {
    expect(wrapNear(-179, 179)).toBe(181);
    expect(wrapNear(179, -179)).toBe(-181);
    expect(wrapNear(-150, -163)).toBe(-150);
    const [X, Y] = frame3413.toPlanar([179.5, 70]);
    const out = lonLatInto(frame3413, new Float64Array([X, Y]), new Float64Array(2), -179);
    expect(out[0]).toBeCloseTo(-180.5, 9);
  });
});

describe("envelope circles on a geographic map", () => {
  /** The closed-form scale factor of the ellipsoidal polar stereographic (Snyder 1987, eqs. 15-9, 21-33, 21-34). */
  function stereScale(latDeg: number, latTsDeg = 70): number {
    const e2 = 0.00669437999014,
      e = Math.sqrt(e2);
    const m = (p: number) => Math.cos(p) / Math.sqrt(1 - e2 * Math.sin(p) ** 2);
    const t = (p: number) => Math.tan(Math.PI / 4 - p / 2) / ((1 - e * Math.sin(p)) / (1 + e * Math.sin(p))) ** (e / 2);
    const p = latDeg * rad,
      pc = latTsDeg * rad;
    return (m(pc) * t(p)) / (t(pc) * m(p));
  }

  it("a ring's vertices lie at the planar radius, and on the ground at radius / scale factor, not the nominal metres", () => {
    const [X, Y] = frame3413.toPlanar([-163, 60]);
    const r = 20_000; // planar metres
    const ring = circleRing(frame3413, X, Y, r, -163);
    for (const v of ring) {
      const [x, y] = frame3413.toPlanar(v);
      expect(Math.hypot(x - X, y - Y)).toBeCloseTo(r, 4);
    }
    const k = stereScale(60);
    expect(k).toBeGreaterThan(1.035); // 3.8 % at 60 N: what L.circle(radius = nominal metres) would get wrong
    const ground = ring.map((v) => groundM([-163, 60], v));
    const mean = ground.reduce((s, g) => s + g, 0) / ground.length;
    expect(Math.abs(mean - r / k) / (r / k)).toBeLessThan(0.005);
    expect(Math.abs(mean - nominalMetres(r, frame3413)) / r).toBeGreaterThan(0.03);
  });

  it("nominal metres: planar length x km per unit x 1000", () => {
    expect(
      nominalMetres(
        12.6,
        projectedFrame("+proj=stere +lat_0=90 +lat_ts=70 +lon_0=-45 +datum=WGS84 +units=km +no_defs"),
      ),
    ).toBeCloseTo(12_600, 9);
    expect(nominalMetres(3, frame3413)).toBeCloseTo(3, 12);
  });
});
