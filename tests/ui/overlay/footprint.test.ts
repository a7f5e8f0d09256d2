import { describe, expect, it } from "vitest";
import { cut, drawnBounds, drawnPart, extrapolatedParts, footprint } from "../../../src/ui/overlay/footprint";
import type { WorldOf } from "../../../src/ui/overlay/mesh";

/** A polygon's area (shoelace), unsigned. */
const area = (p: readonly (readonly [number, number])[]) =>
  Math.abs(p.reduce((s, [x, y], i) => s + x * p[(i + 1) % p.length]![1] - p[(i + 1) % p.length]![0] * y, 0)) / 2;

/** The identity "fit": world pixels are strip pixels. */
const identity: WorldOf = (c, r, x, y) => {
  x.set(c);
  y.set(r);
};

/** A 1000 x 200 strip, S = col / 10 (0..100), t = 10 - row / 10 (10..-10). */
const strip = (covered: [number, number], across: [number, number]) => ({
  pyramid: { width: 1000, height: 200 },
  world: identity,
  S: [0.1, 0, 0] as const,
  t: [0, -0.1, 10] as const,
  covered,
  across,
});

describe("the rectified strip's outlines", () => {
  it("cut keeps the side where the function is not negative, meeting the line exactly", () => {
    const square: [number, number][] = [
      [0, 0],
      [10, 0],
      [10, 10],
      [0, 10],
    ];
    const left = cut(square, (p) => 4 - p[0]);
    expect(area(left)).toBeCloseTo(40, 12);
    expect(Math.max(...left.map((p) => p[0]))).toBe(4);
    // A slanted line: x + y <= 10 is half the square.
    expect(area(cut(square, (p) => 10 - p[0] - p[1]))).toBeCloseTo(50, 12);
    expect(cut(square, (p) => -1 - p[0])).toEqual([]);
  });

  it("the strip is drawn half the controls' spans beyond them, no farther", () => {
    // Controls at S 40..60 (cols 400..600) and t -2..2 (rows 80..120): drawn S 30..70, t -4..4.
    const o = strip([40, 60], [-2, 2]);
    expect(drawnBounds(o)).toEqual([300, 60, 700, 140]);
    expect(area(drawnPart(o))).toBeCloseTo(400 * 80, 9);
    // Controls over the whole strip: all of it.
    expect(drawnBounds(strip([0, 100], [-10, 10]))).toEqual([0, 0, 1000, 200]);
    // Controls far off the image: nothing.
    expect(drawnBounds(strip([400, 500], [-2, 2]))).toBeUndefined();
  });

  it("a strip without an image is drawn as its spans' box in S and t", () => {
    const { world, S, t, covered, across } = strip([40, 60], [-2, 2]);
    const o = { world, S, t, covered, across };
    // S 30..70 and t -4..4: cols 300..700, rows 60..140 (t runs up the rows), whatever the image would have cut.
    drawnBounds(o)!.forEach((v, i) => expect(v).toBeCloseTo([300, 60, 700, 140][i]!, 9));
    expect(area(footprint(o))).toBeCloseTo(400 * 80, 6);
    const far = { ...o, covered: [400, 500] as [number, number] };
    expect(area(footprint(far))).toBeCloseTo(2000 * 80, 6); // S 350..550, far past where an image would end
    // One control on the flight line and no target: no box.
    expect(footprint({ ...o, covered: [50, 50], across: [0, 0] })).toEqual([]);
  });

  it("the extrapolated parts are the drawn part before the first control and after the last", () => {
    const o = strip([40, 60], [-10, 10]);
    const parts = extrapolatedParts(o);
    expect(parts).toHaveLength(2);
    // S 30..40 and 60..70 over the whole height (t -10..10 reaches 20 beyond, past the image).
    expect(area(parts[0]!)).toBeCloseTo(100 * 200, 6);
    expect(area(parts[1]!)).toBeCloseTo(100 * 200, 6);
    expect(Math.max(...parts[0]!.map((p) => p[0]))).toBeCloseTo(400, 9);
    expect(Math.min(...parts[1]!.map((p) => p[0]))).toBeCloseTo(600, 9);
    // The footprint is the drawn part, mapped: here the rectangle S 30..70.
    expect(area(footprint(o))).toBeCloseTo(400 * 200, 6);
  });
});
