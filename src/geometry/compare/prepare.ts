import { controlName as label, type PreparedControls } from "../controls";
import { type Control, FitError } from "../types";

/**
 * The enabled controls for a 2-D comparison method, in input order. Unlike `prepareControls`
 * (built for methods that run along the flight), two controls may share an S: a grid of
 * controls is the normal case here. Fails, naming the method and the control, on non-finite
 * numbers, and when fewer than `min` controls are enabled (`need` says what for).
 */
export function prepareCompare(
  method: string,
  controls: readonly Control[],
  min: number,
  need: string,
): PreparedControls {
  const order: number[] = [];
  controls.forEach((c, i) => {
    for (const key of ["S", "t", "X", "Y"] as const) {
      if (!Number.isFinite(c[key])) throw new FitError(`${method}: ${label(c, i)}: ${key} is not a finite number`, i);
    }
    if (c.enabled !== false) order.push(i);
  });
  if (order.length < min) {
    throw new FitError(
      `${method}: needs at least ${min} enabled controls for ${need}, got ${order.length}: the system is singular`,
    );
  }
  const n = order.length;
  const pick = (key: "S" | "t" | "X" | "Y") => Float64Array.from(order, (i) => controls[i]![key]);
  return {
    S: pick("S"),
    t: pick("t"),
    X: pick("X"),
    Y: pick("Y"),
    ids: order.map((i) => controls[i]!.id),
    source: order,
    length: n,
  };
}

/** The S range of the prepared controls, for `Transform.range` and the `extrapolated` flag. */
export function sRange(c: PreparedControls): readonly [number, number] {
  let lo = Infinity,
    hi = -Infinity;
  for (let i = 0; i < c.length; i++) {
    lo = Math.min(lo, c.S[i]!);
    hi = Math.max(hi, c.S[i]!);
  }
  return Object.freeze([lo, hi] as const);
}

/** Name a prepared control in a message: its id, or its position in the caller's array. */
export function controlLabel(c: PreparedControls, j: number): string {
  return c.ids[j] === "" ? `control #${c.source[j]! + 1}` : `control ${c.ids[j]}`;
}

/**
 * The controls' map positions about their mean: X = mx + dx[i], Y = my + dy[i]. Fits work on
 * dx, dy so that UTM-size coordinates keep their digits; the differences from the first control
 * are taken first (exact for nearby large numbers), so a translated set gives the same dx, dy.
 */
export function centredMap(c: PreparedControls): { mx: number; my: number; dx: Float64Array; dy: Float64Array } {
  const n = c.length,
    x0 = c.X[0]!,
    y0 = c.Y[0]!;
  const dx = Float64Array.from(c.X, (v) => v - x0),
    dy = Float64Array.from(c.Y, (v) => v - y0);
  let ax = 0,
    ay = 0;
  for (let i = 0; i < n; i++) {
    ax += dx[i]! / n;
    ay += dy[i]! / n;
  }
  for (let i = 0; i < n; i++) {
    dx[i]! -= ax;
    dy[i]! -= ay;
  }
  return { mx: x0 + ax, my: y0 + ay, dx, dy };
}
