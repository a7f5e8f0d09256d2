import { describe, expect, it } from "vitest";
import { seededRng } from "../../src/sim";

const draw = (seed: number, n: number, stream = 0) => {
  const r = seededRng(seed, stream);
  return Array.from({ length: n }, () => r.next());
};

describe("seededRng", () => {
  it("repeats for the same seed and stream", () => {
    expect(draw(7, 100)).toEqual(draw(7, 100));
    expect(draw(7, 100, 3)).toEqual(draw(7, 100, 3));
  });

  it("differs between seeds, neighbouring seeds and streams", () => {
    expect(draw(7, 10)).not.toEqual(draw(8, 10));
    expect(draw(7, 10)).not.toEqual(draw(7, 10, 1));
    // Seeds that differ only in their high word still differ.
    expect(draw(1, 10)).not.toEqual(draw(1 + 2 ** 32, 10));
  });

  it("stays in [0, 1) with a flat histogram", () => {
    const xs = draw(1978, 100_000);
    expect(Math.min(...xs)).toBeGreaterThanOrEqual(0);
    expect(Math.max(...xs)).toBeLessThan(1);
    const bins = new Array<number>(10).fill(0);
    for (const x of xs) bins[Math.floor(x * 10)]!++;
    // 10,000 expected per bin; 4.5 sigma of the binomial is about 430.
    for (const b of bins) expect(Math.abs(b - 10_000)).toBeLessThan(430);
  });

  it("uniform(a, b) stays in [a, b)", () => {
    const r = seededRng(3);
    for (let i = 0; i < 1000; i++) {
      const x = r.uniform(-25, 25);
      expect(x).toBeGreaterThanOrEqual(-25);
      expect(x).toBeLessThan(25);
    }
  });

  it("gaussian has the asked sigma, mean 0, and sigma 0 gives 0", () => {
    const r = seededRng(11);
    const n = 100_000;
    const zs = Array.from({ length: n }, () => r.gaussian(0.1));
    const mean = zs.reduce((a, b) => a + b, 0) / n;
    const sd = Math.sqrt(zs.reduce((a, z) => a + (z - mean) ** 2, 0) / (n - 1));
    expect(Math.abs(mean)).toBeLessThan(5 * (0.1 / Math.sqrt(n)));
    expect(Math.abs(sd - 0.1)).toBeLessThan(0.002);
    // About 95.45 % within 2 sigma.
    const within = zs.filter((z) => Math.abs(z) < 0.2).length / n;
    expect(Math.abs(within - 0.9545)).toBeLessThan(0.004);
    expect(Math.abs(seededRng(1).gaussian(0))).toBe(0);
  });

  it("refuses seeds that are not safe integers", () => {
    expect(() => seededRng(1.5)).toThrow(RangeError);
    expect(() => seededRng(Number.NaN)).toThrow(RangeError);
  });
});
