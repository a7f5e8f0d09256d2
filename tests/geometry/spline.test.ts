import { describe, expect, it } from "vitest";
import {
  roughness,
  roughnessMatrix,
  RUNOUT_INTERVALS,
  runoutLength,
  splineAt,
  splineSecondDerivatives,
} from "../../src/geometry/spline";

const knots = Float64Array.from([0, 1, 2.5, 3, 5]);

describe("cubic spline with parabolic runout", () => {
  it("reproduces a straight line exactly, with zero roughness", () => {
    const p = knots.map((x) => 2 * x - 1);
    const g = splineSecondDerivatives(knots, p);
    expect([...g].every((v) => Math.abs(v) < 1e-14)).toBe(true);
    const out = new Float64Array(2);
    splineAt(knots, p, g, 2, 2.7, out, 0);
    expect(out[0]).toBeCloseTo(4.4, 13);
    expect(out[1]).toBeCloseTo(2, 13);
  });

  it("reproduces a parabola exactly (the end intervals keep their curvature)", () => {
    const p = knots.map((x) => 0.5 * x * x - x);
    const g = splineSecondDerivatives(knots, p);
    for (const v of g) expect(v).toBeCloseTo(1, 12);
    const out = new Float64Array(2);
    splineAt(knots, p, g, 0, 0.3, out, 0);
    expect(out[0]).toBeCloseTo(0.045 - 0.3, 13);
    expect(out[1]).toBeCloseTo(-0.7, 13);
  });

  it("interpolates and is C1 at the knots, with the end curvature carried from the neighbour", () => {
    const p = Float64Array.from([0, 1, -1, 0.5, 2]);
    const g = splineSecondDerivatives(knots, p);
    expect(g[0]).toBe(g[1]);
    expect(g[4]).toBe(g[3]);
    const out = new Float64Array(2);
    for (let j = 0; j < 4; j++) {
      splineAt(knots, p, g, j, knots[j]!, out, 0);
      expect(out[0]).toBeCloseTo(p[j]!, 13);
      if (j > 0) {
        const left = new Float64Array(2);
        splineAt(knots, p, g, j - 1, knots[j]!, left, 0);
        expect(left[1]).toBeCloseTo(out[1]!, 12);
      }
    }
  });

  it("roughness pᵀKp equals ∫P''² by quadrature", () => {
    const p = Float64Array.from([0, 1, -1, 0.5, 2]);
    const K = roughnessMatrix(knots);
    let quad = 0;
    for (let i = 0; i < 5; i++) for (let j = 0; j < 5; j++) quad += p[i]! * K[i * 5 + j]! * p[j]!;
    // P'' is linear on each interval between the knots' gammas: ∫ = h (g0² + g0 g1 + g1²) / 3.
    const g = splineSecondDerivatives(knots, p);
    let exact = 0;
    for (let j = 0; j < 4; j++) {
      const h = knots[j + 1]! - knots[j]!;
      exact += (h * (g[j]! ** 2 + g[j]! * g[j + 1]! + g[j + 1]! ** 2)) / 3;
    }
    expect(quad).toBeCloseTo(exact, 10);
    expect(exact).toBeGreaterThan(0);
    // K is symmetric.
    for (let i = 0; i < 5; i++) for (let j = 0; j < 5; j++) expect(K[i * 5 + j]).toBeCloseTo(K[j * 5 + i]!, 12);
  });

  it("roughness() is pᵀKp as a sum of squares: the same value, and never below zero on a line", () => {
    const p = Float64Array.from([0, 1, -1, 0.5, 2]);
    const K = roughnessMatrix(knots);
    let quad = 0;
    for (let i = 0; i < 5; i++) for (let j = 0; j < 5; j++) quad += p[i]! * K[i * 5 + j]! * p[j]!;
    expect(roughness(knots, p)).toBeCloseTo(quad, 12);
    // A heading linear in S (a constant-bank turn) at any offset: ∫P''² is 0, and the quadratic
    // form, rounding with |p|, comes out on either side of it.
    const x = Float64Array.from({ length: 22 }, (_, i) => i);
    const Kx = roughnessMatrix(x);
    let negative = 0;
    for (let c = -4; c <= 4; c += 0.05) {
      const line = x.map((v) => c + 0.09 * v);
      expect(roughness(x, line)).toBeGreaterThanOrEqual(0);
      expect(roughness(x, line)).toBeLessThan(1e-20);
      let q = 0;
      for (let i = 0; i < 22; i++) for (let j = 0; j < 22; j++) q += line[i]! * Kx[i * 22 + j]! * line[j]!;
      if (q < 0) negative++;
    }
    expect(negative).toBeGreaterThan(0);
  });

  it("runs out beyond each end: P'' falls linearly to 0 over a mean knot interval, then a line", () => {
    // The parabola x² / 2 - x: P'' = 1 at the ends. Mean interval 1.25, so the run-outs end at -1.25 and 6.25.
    const p = knots.map((x) => 0.5 * x * x - x);
    const g = splineSecondDerivatives(knots, p),
      out = new Float64Array(2);
    const at = (s: number) => {
      splineAt(knots, p, g, s < 0 ? 0 : knots.length - 2, s, out, 0);
      return [out[0]!, out[1]!] as const;
    };
    const second = (s: number, h = 1e-4) => (at(s + h)[1] - at(s - h)[1]) / (2 * h);
    expect(RUNOUT_INTERVALS * (5 / 4)).toBe(runoutLength(knots));
    // P'' continuous at the end knots (1 from both sides), halfway down mid run-out, 0 past it.
    for (const [s, want] of [
      [5 - 1e-3, 1],
      [5 + 1e-3, 1 - 1e-3 / 1.25],
      [5 + 0.625, 0.5],
      [-0.625, 0.5],
      [7, 0],
      [-2, 0],
    ] as const)
      expect(second(s)).toBeCloseTo(want, 6);
    // Past the run-out: the line with the slope gained over it, P'(5) + 1.25 / 2.
    expect(at(9)[1]).toBeCloseTo(4 + 0.625, 12);
    expect(at(9)[0] - at(8)[0]).toBeCloseTo(4.625, 12);
  });
});
