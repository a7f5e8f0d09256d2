/** Root finding and table lookup for the flight simulator: bracketed Newton, sorted-table search. */

/** Cap on safeguarded Newton iterations; bisection alone shrinks a 1 s bracket below 1e-18 s in 60. */
export const ROOT_MAX_ITER = 60;

/** Largest i in [0, n - 1] with a[stride i + at] <= x (0 when none): the phase or table step holding x. */
export function floorIndex(a: ArrayLike<number>, x: number, n: number, stride = 1, at = 0): number {
  let lo = 0, hi = n;
  while (hi - lo > 1) {
    const mid = (lo + hi) >> 1;
    if (a[stride * mid + at]! <= x) lo = mid;
    else hi = mid;
  }
  return lo;
}

/** f and f' at T. */
export type ValueAndSlope = (T: number) => readonly [number, number];

/** Safeguarded Newton in [lo, hi], a bracket of a sign change of f; fd gives f and f'. */
export function solve(fd: ValueAndSlope, lo: number, hi: number, T: number, rising: boolean, tol: number): number {
  for (let it = 0; it < ROOT_MAX_ITER; it++) {
    const [v, dv] = fd(T);
    if (v === 0) return T;
    if (v > 0 === rising) hi = T;
    else lo = T;
    const next = T - v / dv;
    // A converged step may land on the bracket's end, which is T itself: accept it before bisecting.
    if (Math.abs(next - T) <= tol) return next;
    T = next > lo && next < hi ? next : 0.5 * (lo + hi);
  }
  return T;
}
