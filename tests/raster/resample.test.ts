import { describe, expect, it } from "vitest";
import { fitModel, type Transform } from "../../src/geometry";
import { footprint, groundPixel, gridOver, type OutputGrid, type StripGeometry } from "../../src/raster/grid";
import { Pyramid, halve, levelFor } from "../../src/raster/pyramid";
import { GREY_NODATA, resampleAll, resampler } from "../../src/raster/resample";
import type { RasterImage } from "../../src/raster/image";
import { stripFrame, type FlightLine } from "../../src/strip";
import { BACKGROUND, DOT_VALUE, dotStrip } from "./dots";

/** An affine map (S, t) -> (X, Y) and its exact inverse, written out independently of the models. */
const A = [0.8, -0.35, 0.3, 0.9, 1000, 2000] as const; // X = a S + b t + e, Y = c S + d t + f
const affineMap = (S: number, t: number) => [A[0] * S + A[1] * t + A[4], A[2] * S + A[3] * t + A[5]] as const;
function affineInverse(X: number, Y: number): [number, number] {
  const det = A[0] * A[3] - A[1] * A[2],
    x = X - A[4],
    y = Y - A[5];
  return [(A[3] * x - A[1] * y) / det, (A[0] * y - A[2] * x) / det];
}

/** A tilted flight line with unequal pixel sizes, so that the frame's every term is used. */
const LINE: FlightLine = { p0: [3, 70], p1: [120, 40], mirrored: true, pixelAlong: 1.5, pixelAcross: 0.75 };
const W = 120,
  H = 90;

function affineStrip(scale = 1): StripGeometry {
  const frame = stripFrame(LINE);
  const controls = [
    [0, 0],
    [150, -20],
    [40, 60],
    [120, 50],
  ].map(([col, row], i) => {
    const [S, t] = frame.toST(col!, row!);
    const [X, Y] = affineMap(S * scale, t * scale);
    return { id: `A${i}`, S, t, X, Y };
  });
  return { fit: fitModel("affine", controls), frame, width: W, height: H };
}

/** A 16-bit grey ramp, linear in the pixel centres: bilinear sampling reproduces it exactly between them. */
const ramp = (col: number, row: number) => 1000 + 37 * col + 11 * row;
function rampImage(): RasterImage {
  const data = new Uint16Array(W * H);
  for (let r = 0; r < H; r++) for (let c = 0; c < W; c++) data[r * W + c] = ramp(c, r);
  return { width: W, height: H, bands: 1, depth: 16, data };
}

const centre = (g: OutputGrid, i: number, j: number) =>
  [g.left + (i + 0.5) * g.pixel, g.top - (j + 0.5) * g.pixel] as const;

describe("the resampler", () => {
  it("is exact on an affine fit: each output pixel holds the ramp at its centre's strip position", () => {
    const geom = affineStrip();
    const frame = geom.frame;
    const grid = gridOver(footprint(geom), groundPixel(geom));
    for (const tolerance of [undefined, 0]) {
      const r = resampler(geom, new Pyramid(rampImage()), grid, tolerance === undefined ? {} : { tolerance });
      expect(r.level).toBe(0);
      const out = resampleAll(r);
      let checked = 0,
        worst = 0,
        strayData = 0;
      for (let j = 0; j < grid.height; j++) {
        for (let i = 0; i < grid.width; i++) {
          const [S, t] = affineInverse(...centre(grid, i, j));
          const [c, rr] = frame.toPixel(S, t);
          const v = out[j * grid.width + i]!;
          if (c < 0.5 || c > W - 0.5 || rr < 0.5 || rr > H - 0.5) {
            if ((c < -1e-6 || c > W + 1e-6 || rr < -1e-6 || rr > H + 1e-6) && v !== GREY_NODATA) strayData++;
            continue;
          }
          worst = Math.max(worst, Math.abs(v - ramp(c - 0.5, rr - 0.5)));
          checked++;
        }
      }
      // Rounded to the nearest 16-bit value, and nothing outside.
      expect(worst).toBeLessThanOrEqual(0.5 + 1e-6);
      expect(strayData).toBe(0);
      expect(checked).toBeGreaterThan(0.3 * grid.width * grid.height);
    }
  });

  it("samples nearest on request: the pixel the centre falls in", () => {
    const geom = affineStrip();
    const grid = gridOver(footprint(geom), 1.3);
    const out = resampleAll(resampler(geom, new Pyramid(rampImage()), grid, { nearest: true }));
    for (let j = 0; j < grid.height; j += 3) {
      for (let i = 0; i < grid.width; i += 3) {
        const [c, rr] = geom.frame.toPixel(...affineInverse(...centre(grid, i, j)));
        // Away from pixel edges, so that rounding cannot pick the neighbour.
        if (
          !(c > 0 && c < W && rr > 0 && rr < H) ||
          Math.abs(c - Math.round(c)) < 1e-6 ||
          Math.abs(rr - Math.round(rr)) < 1e-6
        )
          continue;
        expect(out[j * grid.width + i]).toBe(ramp(Math.floor(c), Math.floor(rr)));
      }
    }
  });

  it("samples the pyramid level whose pixel is no larger than the output pixel, so a fine checkerboard does not alias", () => {
    const checker = new Uint8Array(W * H).map((_, k) => (((k % W) + Math.floor(k / W)) % 2 ? 200 : 0));
    const image: RasterImage = { width: W, height: H, bands: 1, depth: 8, data: checker };
    const geom = affineStrip(1);
    const { fit, frame } = geom;
    // A map unit's step east and north, as strip pixels (through the affine's own inverse): the longer is the scale.
    const o = frame.toPixel(...affineInverse(0, 0)),
      e = frame.toPixel(...affineInverse(1, 0)),
      n = frame.toPixel(...affineInverse(0, 1));
    const perUnit = Math.max(Math.hypot(e[0] - o[0], e[1] - o[1]), Math.hypot(n[0] - o[0], n[1] - o[1]));
    const levels: [number, number][] = [];
    for (const [times, level] of [
      [4, 2],
      [3.9, 1],
      [2, 1],
      [1.9, 0],
    ] as const) {
      const grid = gridOver(footprint(geom), times / perUnit);
      const r = resampler({ fit, frame, width: W, height: H }, new Pyramid(image), grid);
      levels.push([r.level, level]);
      expect(r.scale).toBeCloseTo(times, 9);
      if (times === 4) {
        const out = resampleAll(r),
          aliased = resampleAll(resampler(geom, new Pyramid(image), grid, { level: 0 }));
        const inside = (o: ArrayLike<number>) => Array.from(o).filter((v) => v !== GREY_NODATA);
        // Level 1's box means of a 1-pixel checkerboard, and so level 2's, are all 100.
        const spread = (vs: number[]) => vs.filter((v) => Math.abs(v - 100) > 10).length / vs.length;
        expect(spread(inside(out))).toBeLessThan(0.05);
        expect(spread(inside(aliased))).toBeGreaterThan(0.5);
      }
    }
    expect(levels.map((l) => l[0])).toEqual(levels.map((l) => l[1]));
    expect([
      levelFor(4, 10),
      levelFor(3.99, 10),
      levelFor(1, 10),
      levelFor(0.3, 10),
      levelFor(1e6, 5),
      levelFor(NaN, 5),
    ]).toEqual([2, 1, 0, 0, 4, 0]);
  });

  it("halves an image by 2 x 2 box means, odd edges by what they have", () => {
    const img: RasterImage = {
      width: 3,
      height: 3,
      bands: 1,
      depth: 8,
      data: Uint8Array.from([0, 10, 100, 20, 30, 101, 7, 9, 255]),
    };
    expect(Array.from(halve(img).data)).toEqual([15, 101, 8, 255]);
    const rgb: RasterImage = {
      width: 2,
      height: 1,
      bands: 3,
      depth: 16,
      data: Uint16Array.from([0, 1000, 65535, 2, 3000, 65535]),
    };
    expect(Array.from(halve(rgb).data)).toEqual([1, 2000, 65535]);
    expect(new Pyramid(img).levels).toBe(3);
  });

  it("gives no data outside the image and where the model has no inverse (grey: 0, RGB: alpha 0)", () => {
    const geom = affineStrip();
    const grid = gridOver(footprint(geom), 2);
    // A model with no inverse west of a line: NaN there.
    const cut = grid.left + grid.width * grid.pixel * 0.6;
    const holed: Transform = {
      ...geom.fit,
      toImageInto(X, Y, S, t, flags) {
        geom.fit.toImageInto(X, Y, S, t, flags);
        for (let k = 0; k < X.length; k++) if (X[k]! < cut) S[k] = t[k] = NaN;
      },
    };
    const rgbData = new Uint8Array(W * H * 3).fill(0);
    const rgb: RasterImage = { width: W, height: H, bands: 3, depth: 8, data: rgbData };
    const out = resampleAll(resampler({ ...geom, fit: holed }, new Pyramid(rgb), grid));
    let inside = 0;
    for (let j = 0; j < grid.height; j++) {
      for (let i = 0; i < grid.width; i++) {
        const [X, Y] = centre(grid, i, j);
        const [c, r] = geom.frame.toPixel(...affineInverse(X, Y));
        const a = out[4 * (j * grid.width + i) + 3];
        if (Math.abs(X - cut) < 1e-9 || [c, W - c, r, H - r].some((d) => Math.abs(d) < 1e-6)) continue;
        const expected = X >= cut && c >= 0 && c <= W && r >= 0 && r <= H;
        expect(a).toBe(expected ? 255 : 0);
        inside += expected ? 1 : 0;
      }
    }
    expect(inside).toBeGreaterThan(100);
    // Grey: black stays data (1), the outside is 0.
    const black: RasterImage = { width: W, height: H, bands: 1, depth: 8, data: new Uint8Array(W * H) };
    const grey = resampleAll(resampler(geom, new Pyramid(black), grid));
    expect(new Set(grey)).toEqual(new Set([0, 1]));
  });

  it("puts each dot of a simulated curved, crabbed strip within one output pixel of its map position through the fit", () => {
    const s = dotStrip();
    const fit = fitModel("flightpath", s.controls);
    const geom = { fit, frame: s.frame, width: 500, height: s.grey.length / 500 };
    const grid = gridOver(footprint(geom), groundPixel(geom));
    expect(grid.pixel).toBeCloseTo(0.25, 2);
    const r = resampler(
      geom,
      new Pyramid({ width: geom.width, height: geom.height, bands: 1, depth: 8, data: s.grey }),
      grid,
    );
    const out = resampleAll(r);
    // The arc path (auto's since it takes a steady wind; the spline path before) follows the turns, and
    // more cells miss the interpolation's tolerance: 131 inverted to 685 interpolated (70 to 743 before).
    expect(r.cells().inverted).toBeLessThan(0.25 * r.cells().interpolated);
    for (const d of s.dots) {
      // Through the forward map: the resampler runs the inverse, interpolated.
      const p = fit.toMap(...s.frame.toST(d.col + 0.5, d.row + 0.5));
      const i = (p.X - grid.left) / grid.pixel - 0.5,
        j = (grid.top - p.Y) / grid.pixel - 0.5;
      // The output pixel holding the position is on the dot, and the dot's centroid is within half a pixel of it.
      expect(out[Math.round(j) * grid.width + Math.round(i)]).toBeGreaterThan(0.8 * DOT_VALUE);
      let sum = 0,
        sx = 0,
        sy = 0;
      for (let y = Math.round(j) - 3; y <= Math.round(j) + 3; y++)
        for (let x = Math.round(i) - 3; x <= Math.round(i) + 3; x++) {
          const v = Math.max(0, out[y * grid.width + x]! - BACKGROUND);
          sum += v;
          sx += v * x;
          sy += v * y;
        }
      expect(Math.hypot(sx / sum - i, sy / sum - j)).toBeLessThan(0.5);
    }
  });
});
