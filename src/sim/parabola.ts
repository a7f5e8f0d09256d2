import type { Control } from "../geometry";

/**
 * The paper's synthetic test: the flight y = c x^2 on the map, with S the arc length from the
 * origin and t the distance along the left normal. Exact, in closed form.
 */
export interface Parabola {
  /** Arc length of y = c x^2 from 0 to x. */
  arcLength(x: number): number;
  /** Map position of the strip point at parameter x, distance t left of the path. */
  point(x: number, t: number): { X: number; Y: number };
  /** Controls on the path (t = 0) at the given x. */
  controls(xs: readonly number[]): Control[];
}

/** y = c x^2 (the paper uses c = 0.1). */
export function parabola(c = 0.1): Parabola {
  const a = 2 * c;
  const arcLength = (x: number) => 0.5 * (x * Math.sqrt(1 + a * a * x * x) + Math.asinh(a * x) / a);
  // The offset along the left normal (-a x, 1) / sqrt(1 + (a x)^2): X = x - t a x / sqrt(1 + (a x)^2),
  // Y = c x^2 + t / sqrt(1 + (a x)^2). The paper writes X = x - t / sqrt(1 + 1/(a x)^2), true for x >= 0 only.
  const point = (x: number, t: number) => {
    const q = Math.sqrt(1 + a * a * x * x);
    return { X: x - (t * a * x) / q, Y: c * x * x + t / q };
  };
  return {
    arcLength,
    point,
    controls: (xs) => xs.map((x, i) => ({ id: String.fromCharCode(65 + i), S: arcLength(x), t: 0, ...point(x, 0) })),
  };
}
