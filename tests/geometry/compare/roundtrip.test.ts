import { describe, expect, it } from "vitest";
import { compareMethods, type CompareMethod } from "../../../src/geometry/compare";
import { spread12 } from "../../fixtures/gdal";

const names = Object.keys(compareMethods) as CompareMethod[];
const controls = spread12.controls;
const EXTENT = 100; // the controls' S span; t spans 48

// A grid over the strip and a little beyond its S range (-5..105), t across the swath.
const grid: [number, number][] = [];
for (let S = -5; S <= 105; S += 11) for (let t = -25; t <= 25; t += 10) grid.push([S, t]);

describe.each(names)("%s on 12 spread controls", (name) => {
  const fit = compareMethods[name](controls);

  it("is well-conditioned and says so: no warnings, condition reported", () => {
    expect(fit.model).toBe(name);
    expect(fit.diagnostics.model).toBe(name);
    expect(fit.diagnostics.warnings).toEqual([]);
    expect(fit.diagnostics.condition).toBeGreaterThanOrEqual(1);
    expect(fit.diagnostics.condition).toBeLessThan(1e3);
    expect(fit.diagnostics.k).toBeGreaterThan(0.5);
    expect(fit.diagnostics.k).toBeLessThan(2);
  });

  it("round-trips toMap -> toImage to 1e-9 relative", () => {
    for (const [S, t] of grid) {
      const q = fit.toMap(S, t);
      const p = fit.toImage(q.X, q.Y);
      expect(Math.abs(p.S - S)).toBeLessThanOrEqual(1e-9 * EXTENT);
      expect(Math.abs(p.t - t)).toBeLessThanOrEqual(1e-9 * EXTENT);
      expect(p.extrapolated).toBe(q.extrapolated);
    }
  });

  it("covers the controls' S range and flags points beyond it", () => {
    expect(fit.range).toEqual([2, 97]);
    expect(fit.toMap(2, 0).extrapolated).toBe(false);
    expect(fit.toMap(97, 0).extrapolated).toBe(false);
    expect(fit.toMap(1.9, 0).extrapolated).toBe(true);
    expect(fit.toMap(97.1, 30).extrapolated).toBe(true);
  });

  it("batch forms write what the scalar forms return", () => {
    const n = grid.length;
    const S = Float64Array.from(grid, (g) => g[0]),
      t = Float64Array.from(grid, (g) => g[1]);
    const X = new Float64Array(n),
      Y = new Float64Array(n),
      f1 = new Uint8Array(n).fill(7);
    fit.toMapInto(S, t, X, Y, f1);
    const S2 = new Float64Array(n),
      t2 = new Float64Array(n),
      f2 = new Uint8Array(n).fill(7);
    fit.toImageInto(X, Y, S2, t2, f2);
    grid.forEach(([s, u], i) => {
      const q = fit.toMap(s, u);
      expect(X[i]).toBe(q.X);
      expect(Y[i]).toBe(q.Y);
      expect(f1[i]).toBe(q.extrapolated ? 1 : 0);
      const p = fit.toImage(X[i]!, Y[i]!);
      expect(S2[i]).toBe(p.S);
      expect(t2[i]).toBe(p.t);
      expect(f2[i]).toBe(p.extrapolated ? 1 : 0);
    });
  });

  it("batch forms refuse an array shorter than the input, naming both lengths", () => {
    const a = (n: number) => new Float64Array(n).fill(10);
    expect(() => fit.toMapInto(a(4), a(4), a(3), a(4))).toThrow(
      new RangeError("toMapInto: X has length 3, shorter than S (length 4)"),
    );
    expect(() => fit.toMapInto(a(4), a(2), a(4), a(4))).toThrow(
      new RangeError("toMapInto: t has length 2, shorter than S (length 4)"),
    );
    expect(() => fit.toMapInto(a(4), a(4), a(4), a(4), new Uint8Array(1))).toThrow(
      /^toMapInto: flags has length 1, shorter than S \(length 4\)$/,
    );
    const q = fit.toMap(10, 10),
      X = a(4).fill(q.X),
      Y = a(4).fill(q.Y);
    expect(() => fit.toImageInto(X, Y, a(4), a(0))).toThrow(
      new RangeError("toImageInto: t has length 0, shorter than X (length 4)"),
    );
    expect(() => fit.toImageInto(X, a(3), a(4), a(4))).toThrow(
      new RangeError("toImageInto: Y has length 3, shorter than X (length 4)"),
    );
    expect(() => fit.toMapInto(a(4), a(4), a(3), a(4))).toThrow(RangeError);
    // Longer outputs are fine: only the first n are written.
    const S = a(6).fill(-1);
    fit.toImageInto(X, Y, S, a(6));
    expect(S[3]).toBeCloseTo(10, 9);
    expect(S[4]).toBe(-1);
  });

  it("ignores disabled controls", () => {
    const extra = { id: "junk", S: 50, t: 0, X: -1e6, Y: 1e6, enabled: false };
    const a = compareMethods[name]([...controls, extra]);
    for (const [S, t] of grid.slice(0, 8)) expect(a.toMap(S, t)).toBeNearPoint(fit.toMap(S, t), 1e-9);
  });
});

describe("toImage where the forward map has no inverse nearby", () => {
  it("returns NaN, flagged extrapolated, rather than a wrong point", () => {
    // X = S + 0.3 S^2 folds at S = -5/3, where X = -5/6: nothing maps to X < -5/6.
    const cs = [];
    for (let S = -2; S <= 2; S++)
      for (let t = -1; t <= 1; t++) cs.push({ id: `${S},${t}`, S, t, X: S + 0.3 * S * S, Y: t });
    const fit = compareMethods.polynomial2(cs);
    expect(fit.toImage(1.3, 0.5).S).toBeCloseTo(1, 12);
    const p = fit.toImage(-2, 0);
    expect(p.S).toBeNaN();
    expect(p.t).toBeNaN();
    expect(p.extrapolated).toBe(true);
  });
});
