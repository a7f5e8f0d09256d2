/** An axis-aligned box [x0, x1] x [y0, y1]. */
export interface Box {
  readonly x0: number;
  readonly x1: number;
  readonly y0: number;
  readonly y1: number;
}

/** Margin added around the content, as a fraction of its larger side. */
const MARGIN = 0.08;

/** The box around the points (x, y), widened by a margin; a degenerate side gets the other's span. */
export function boxAround(points: readonly (readonly [number, number])[]): Box {
  let x0 = Infinity,
    x1 = -Infinity,
    y0 = Infinity,
    y1 = -Infinity;
  for (const [x, y] of points) {
    if (!Number.isFinite(x) || !Number.isFinite(y)) continue;
    x0 = Math.min(x0, x);
    x1 = Math.max(x1, x);
    y0 = Math.min(y0, y);
    y1 = Math.max(y1, y);
  }
  if (x0 > x1) return { x0: -1, x1: 1, y0: -1, y1: 1 };
  // All points on one line: give the box some height so the grid and the fit stay visible.
  const span = Math.max(x1 - x0, y1 - y0, 1);
  const m = span * MARGIN;
  return { x0: x0 - m, x1: x1 + m, y0: y0 - m, y1: y1 + m };
}
