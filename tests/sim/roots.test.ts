import { describe, expect, it } from "vitest";
import { floorIndex, ROOT_MAX_ITER, solve } from "../../src/sim/roots";

describe("solve: safeguarded Newton in a bracket", () => {
  it("finds a simple root to the tolerance", () => {
    const T = solve((x) => [x * x - 2, 2 * x], 1, 2, 1.5, true, 1e-15);
    expect(Math.abs(T - Math.SQRT2)).toBeLessThan(1e-15);
  });

  it("never returns outside [lo, hi], even when rounding puts f's root just past an end", () => {
    // f's root is 1e-15 past hi: the caller's bracket is wrong by rounding, as g is at a film end.
    const hi = 1,
      root = hi + 1e-15;
    const T = solve((x) => [x - root, 1], 0, hi, hi, true, 1e-14);
    expect(T).toBeLessThanOrEqual(hi);
    expect(T).toBe(hi);
    // ... and the same at the low end, for a falling f.
    const lo = 3;
    const U = solve((x) => [lo - 1e-15 - x, -1], lo, 4, lo, false, 1e-14);
    expect(U).toBe(lo);
  });

  it("stops on a bracket below the tolerance when Newton's steps are useless (a slope off by 1e30)", () => {
    const T = solve((x) => [x - 0.3, 1e-30], 0, 1, 0.5, true, 1e-12);
    expect(Math.abs(T - 0.3)).toBeLessThanOrEqual(1e-12);
  });

  it("throws, naming the bracket, when it does not converge, instead of returning its last guess", () => {
    // A bracket of 1e30 halves to 1e12, not 1e-12, in ROOT_MAX_ITER bisections.
    let calls = 0;
    const fd = (x: number): readonly [number, number] => {
      calls++;
      return [x - 0.3, 1e-30];
    };
    expect(() => solve(fd, 0, 1e30, 1e30, true, 1e-12)).toThrow(/did not converge in 60 steps in \[0, 1e\+30\]/);
    expect(calls).toBe(ROOT_MAX_ITER);
  });

  it("throws on a non-finite f rather than bisecting on NaN", () => {
    expect(() => solve(() => [NaN, NaN], 0, 1, 0.5, true, 1e-14)).toThrow(/f\(0\.5\) = NaN is not finite, in \[0, 1\]/);
  });
});

describe("floorIndex", () => {
  it("finds the step holding x, in a strided table, 0 below the first entry", () => {
    const a = [0, 10, 1, 11, 2, 12, 3, 13];
    expect(floorIndex(a, 11.5, 4, 2, 1)).toBe(1);
    expect(floorIndex(a, -1, 4, 2, 0)).toBe(0);
    expect(floorIndex(a, 99, 4, 2, 0)).toBe(3);
  });
});
