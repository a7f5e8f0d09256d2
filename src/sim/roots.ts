/** Root finding and table lookup for the flight simulator: bracketed Newton, sorted-table search. */

/** Cap on safeguarded Newton iterations; bisection alone shrinks a 1 s bracket below 1e-18 s in 60. */
export const ROOT_MAX_ITER = 60;

/** Largest i in [0, n - 1] with a[stride i + at] <= x (0 when none): the phase or table step holding x. */
export function floorIndex(a: ArrayLike<number>, x: number, n: number, stride = 1, at = 0): number {
  let lo = 0,
    hi = n;
  while (hi - lo > 1) {
    const mid = (lo + hi) >> 1;
    if (a[stride * mid + at]! <= x) lo = mid;
    else hi = mid;
  }
  return lo;
}

/** f and f' at T. */
export type ValueAndSlope = (T: number) => readonly [number, number];

/**
 * Safeguarded Newton in [lo, hi], a bracket of a sign change of f (rising: f < 0 at lo); fd gives
 * f and f'. Returns a T in [lo, hi] once a Newton step or the bracket is below `tol`. Throws when
 * f is not finite, or when ROOT_MAX_ITER steps do not converge: a guess is never returned as a root.
 */
export function solve(fd: ValueAndSlope, lo: number, hi: number, T: number, rising: boolean, tol: number): number {
  const lo0 = lo,
    hi0 = hi;
  for (let it = 0; it < ROOT_MAX_ITER; it++) {
    const [v, dv] = fd(T);
    if (v === 0) return T;
    if (!Number.isFinite(v)) throw new RangeError(`root finder: f(${T}) = ${v} is not finite, in [${lo0}, ${hi0}]`);
    if (v > 0 === rising) hi = T;
    else lo = T;
    const next = T - v / dv;
    // Rounding in f can put a converged step just past the bracket's end: clamp it back in.
    if (Math.abs(next - T) <= tol) return Math.min(hi, Math.max(lo, next));
    if (hi - lo <= tol) return 0.5 * (lo + hi);
    T = next > lo && next < hi ? next : 0.5 * (lo + hi);
  }
  throw new RangeError(
    `root finder did not converge in ${ROOT_MAX_ITER} steps in [${lo0}, ${hi0}] (tolerance ${tol}): bracket left [${lo}, ${hi}]`,
  );
}
