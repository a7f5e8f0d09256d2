import { describe, expect, it } from "vitest";
import { parabola } from "../../src/sim";

describe("parabola: the paper's synthetic flight y = c x^2", () => {
  const c = 0.1,
    a = 2 * c,
    p = parabola(c);

  it("puts (x, t) t to the left of the path along its normal, for x of either sign", () => {
    for (const x of [-3, -1, -0.2, 0, 0.4, 2.5]) {
      for (const t of [-1, 0.5, 2]) {
        const q = p.point(x, t),
          o = p.point(x, 0);
        const dx = q.X - o.X,
          dy = q.Y - o.Y;
        expect(Math.abs(dx * 1 + dy * a * x)).toBeLessThan(1e-15); // square to the tangent (1, a x)
        expect(Math.abs(Math.hypot(dx, dy) - Math.abs(t))).toBeLessThan(1e-15);
        expect(Math.sign(1 * dy - a * x * dx)).toBe(Math.sign(t)); // left of the direction of flight
      }
    }
  });

  it("matches the paper's X = x - t / sqrt(1 + 1/(a x)^2) for x > 0 and mirrors it for x < 0", () => {
    const paperX = (x: number, t: number) => x - t / Math.sqrt(1 + 1 / (a * x) ** 2);
    expect(p.point(0.7, 1).X).toBeCloseTo(paperX(0.7, 1), 15);
    expect(p.point(-0.7, 1).X).toBeCloseTo(-0.7 + (0.7 - paperX(0.7, 1)), 15);
    expect(p.point(-0.7, 1).X).not.toBeCloseTo(paperX(-0.7, 1), 3);
  });

  it("S is the arc length: odd in x, and its derivative is the speed sqrt(1 + (a x)^2)", () => {
    for (const x of [-2, -0.5, 0.3, 1.7]) {
      expect(p.arcLength(-x)).toBeCloseTo(-p.arcLength(x), 14);
      const h = 1e-5;
      expect((p.arcLength(x + h) - p.arcLength(x - h)) / (2 * h)).toBeCloseTo(Math.sqrt(1 + (a * x) ** 2), 8);
    }
  });
});
