import fc from "fast-check";
import { describe, expect, it } from "vitest";
import { IDENTITY_LINE, stripFrame, type FlightLine } from "../../src/strip";

describe("strip frame", () => {
  it("follows DESIGN's conventions: S along P0 -> P1, t positive to the left as viewed (row down)", () => {
    // Flight left to right along row 100: a point above the line (smaller row) is left of flight.
    const f = stripFrame({ p0: [10, 100], p1: [510, 100], mirrored: false, pixelAlong: 0.05, pixelAcross: 0.05 });
    expect(f.toST(110, 100)).toEqual([5, 0]);
    const [S, t] = f.toST(10, 80);
    expect(S).toBeCloseTo(0, 12);
    expect(t).toBeCloseTo(1, 12);
    // Flying up the image (row decreasing): left as viewed is smaller col.
    const up = stripFrame({ p0: [50, 500], p1: [50, 0], mirrored: false, pixelAlong: 1, pixelAcross: 1 });
    expect(up.toST(40, 500)[1]).toBeCloseTo(10, 12);
    expect(up.toST(50, 400)[0]).toBeCloseTo(100, 12);
  });

  it("mirrored film flips t only", () => {
    const line: FlightLine = { p0: [0, 0], p1: [100, 7], mirrored: false, pixelAlong: 1, pixelAcross: 1 };
    const a = stripFrame(line).toST(30, -40),
      b = stripFrame({ ...line, mirrored: true }).toST(30, -40);
    expect(b[0]).toBeCloseTo(a[0], 12);
    expect(b[1]).toBeCloseTo(-a[1], 12);
  });

  it("applies pixel sizes to the image axes: a long along-track pixel stretches S, not t", () => {
    const f = stripFrame({ p0: [0, 0], p1: [10, 0], mirrored: false, pixelAlong: 2, pixelAcross: 0.5 });
    expect(f.toST(3, -4)).toEqual([6, 2]);
  });

  it("is the identity (col = S, row = -t) for IDENTITY_LINE", () => {
    const [S, t] = stripFrame(IDENTITY_LINE).toST(4.6, -7.8);
    expect(S).toBe(4.6);
    expect(t).toBe(7.8);
  });

  it("refuses a line of one pixel and non-positive pixel sizes", () => {
    expect(() => stripFrame({ ...IDENTITY_LINE, p1: [0, 0] })).toThrow(/same pixel/);
    expect(() => stripFrame({ ...IDENTITY_LINE, pixelAcross: 0 })).toThrow(/positive/);
  });

  it("toPixel inverts toST to 1e-9 for any line, mirroring and pixel sizes (property)", () => {
    const coord = fc.double({ min: -5000, max: 5000, noNaN: true });
    fc.assert(
      fc.property(
        coord,
        coord,
        fc.double({ min: 0, max: 2 * Math.PI, noNaN: true }),
        fc.double({ min: 1, max: 3000, noNaN: true }),
        fc.boolean(),
        fc.double({ min: 0.01, max: 10, noNaN: true }),
        fc.double({ min: 0.01, max: 10, noNaN: true }),
        coord,
        coord,
        (x0, y0, angle, len, mirrored, pa, pc, col, row) => {
          const f = stripFrame({
            p0: [x0, y0],
            p1: [x0 + len * Math.cos(angle), y0 + len * Math.sin(angle)],
            mirrored,
            pixelAlong: pa,
            pixelAcross: pc,
          });
          const [S, t] = f.toST(col, row);
          const [c, r] = f.toPixel(S, t);
          const scale = 1 + Math.abs(col) + Math.abs(row) + Math.abs(x0) + Math.abs(y0);
          expect(Math.abs(c - col)).toBeLessThan(1e-9 * scale);
          expect(Math.abs(r - row)).toBeLessThan(1e-9 * scale);
        },
      ),
    );
  });
});
