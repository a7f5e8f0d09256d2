import fc from "fast-check";
import { describe, expect, it } from "vitest";
import {
  chordError,
  mercatorBands,
  mercatorLat,
  mercatorLng,
  mercatorX,
  mercatorY,
  MIN_BAND_PX,
  wholeRasterError,
} from "../../../src/ui/image/mercator";
import { imageBoxOf, type Affine } from "../../../src/ui/image/pyramid";
import { boundsPlace, placeBounds } from "../../../src/ui/image/raster-place";

const apply = (t: Affine, u: number, v: number) => [t[0] * u + t[1] * v + t[2], t[3] * u + t[4] * v + t[5]];

describe("a raster placed by lon/lat bounds", () => {
  it("puts the top-left corner at (west, north) and the bottom-right at (east, south), col linear in lon, row in lat", () => {
    const t = boundsPlace(40, 20, [-170, 69, -160, 71]);
    expect(apply(t, 0, 0)).toEqual([-170, 71]);
    expect(apply(t, 40, 20)).toEqual([-160, 69]);
    // Pixel (10, 5)'s centre: a quarter across plus half a pixel, a quarter down plus half a pixel.
    const [lng, lat] = apply(t, 10.5, 5.5);
    expect(lng).toBeCloseTo(-170 + 10.5 * 0.25, 12);
    expect(lat).toBeCloseTo(71 - 5.5 * 0.1, 12);
    expect(boundsPlace(360, 180, [-180, -90, 180, 90])).toEqual([1, 0, -180, 0, -1, 90]);
  });
  it("round-trips bounds -> placement -> bounds, and image box <- pane box", () => {
    fc.assert(
      fc.property(
        fc.integer({ min: 1, max: 50_000 }),
        fc.integer({ min: 1, max: 50_000 }),
        fc.double({ min: -180, max: 179, noNaN: true }),
        fc.double({ min: 0.001, max: 1, noNaN: true }),
        fc.double({ min: -85, max: 84, noNaN: true }),
        fc.double({ min: 0.001, max: 1, noNaN: true }),
        (w, h, west, fx, south, fy) => {
          const b = [west, south, west + fx * (180 - west), south + fy * (85 - south)] as [
            number,
            number,
            number,
            number,
          ];
          const t = boundsPlace(w, h, b);
          placeBounds(w, h, t).forEach((v, i) => expect(v).toBeCloseTo(b[i]!, 9));
          const box = imageBoxOf(t, b[0], b[2], b[1], b[3]);
          expect(box.u0).toBeCloseTo(0, 6);
          expect(box.u1).toBeCloseTo(w, 6);
          expect(box.v0).toBeCloseTo(0, 6);
          expect(box.v1).toBeCloseTo(h, 6);
        },
      ),
    );
  });
});

describe("web Mercator in world pixels", () => {
  it("agrees with Leaflet's L.CRS.EPSG3857 and inverts", () => {
    // Leaflet needs a window to load, so its formulas as it writes them (SphericalMercator.project:
    // R ln((1 + sin)/(1 - sin)) / 2, then Transformation(0.5 / (pi R), 0.5, -0.5 / (pi R), 0.5) times 256 2^z).
    const R = 6378137;
    const leaflet = (lat: number, lng: number, z: number) => {
      const sin = Math.sin((lat * Math.PI) / 180),
        s = 256 * 2 ** z,
        k = 0.5 / (Math.PI * R);
      return {
        x: s * (k * R * ((lng * Math.PI) / 180) + 0.5),
        y: s * ((-k * (R * Math.log((1 + sin) / (1 - sin)))) / 2 + 0.5),
      };
    };
    for (const z of [0, 3, 11]) {
      const scale = 256 * 2 ** z;
      for (const [lat, lng] of [
        [0, 0],
        [70, -165.5],
        [-33.9, 18.4],
        [85, 179.9],
      ] as const) {
        const p = leaflet(lat, lng, z);
        expect(mercatorX(lng, scale)).toBeCloseTo(p.x, 6);
        expect(mercatorY(lat, scale)).toBeCloseTo(p.y, 6);
        expect(mercatorLat(mercatorY(lat, scale), scale)).toBeCloseTo(lat, 10);
        expect(mercatorLng(mercatorX(lng, scale), scale)).toBeCloseTo(lng, 10);
      }
    }
  });
  it("one affine through a 2-degree-tall raster's corners at 70N is 1.2% of its height off (about 2.7 km)", () => {
    const f = wholeRasterError(69, 71);
    expect(f).toBeGreaterThan(0.0115);
    expect(f).toBeLessThan(0.0125);
    expect(f * 2 * 111_320).toBeCloseTo(2670, -2);
    // Near the equator the same raster is almost linear.
    expect(wholeRasterError(-1, 1)).toBeLessThan(1e-4);
  });
  it("cuts a tile into whole-pixel bands each within the tolerance, sampled densely, from zoom 2 up", () => {
    for (const z of [2, 4, 7, 12]) {
      const scale = 256 * 2 ** z;
      for (let ty = 0; ty < 2 ** z; ty += Math.max(1, 2 ** z / 16)) {
        const y0 = ty * 256,
          bands = mercatorBands(y0, 256, scale, 0.25);
        expect(bands[0]!.ya).toBe(y0);
        expect(bands.at(-1)!.yb).toBe(y0 + 256);
        for (const { ya, yb } of bands) {
          expect(Number.isInteger(ya) && Number.isInteger(yb)).toBe(true);
          const latA = mercatorLat(ya, scale),
            latB = mercatorLat(yb, scale);
          let worst = 0;
          for (let i = 0; i <= 64; i++) {
            const lat = latA + ((latB - latA) * i) / 64;
            worst = Math.max(worst, Math.abs(mercatorY(lat, scale) - (ya + ((yb - ya) * i) / 64)));
          }
          // Where the bands reach their cap the chord error is what it is (the top tiles at low zoom).
          if (yb - ya > MIN_BAND_PX) expect(worst).toBeLessThan(0.25 * 1.1);
        }
      }
    }
    // At a deep zoom one band is enough.
    expect(mercatorBands(1000 * 256, 256, 256 * 2 ** 12, 0.25)).toHaveLength(1);
    expect(chordError(0, 128, 256)).toBeGreaterThan(10);
  });
});
