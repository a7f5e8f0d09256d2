import type { Control, Transform } from "./types";

/** Samples of the flight path per segment between controls: chord error ~ (L/n)^2 / 8R, far below picking. */
export const PATH_SAMPLES_PER_SEGMENT = 64;

/** One circle of the paper's Fig. 1b construction. */
export interface EnvelopeCircle {
  readonly id: string;
  readonly X: number;
  readonly Y: number;
  /** k * l_i: the control's image distance from the flight line, in map units. */
  readonly radius: number;
  /** Distance from the circle's centre to the fitted flight path, minus the radius. 0 = tangent. */
  readonly tangencyError: number;
}

/** The envelope-of-circles construction: the fitted flight path and each control's circle. */
export interface Envelope {
  /** The flight path (t = 0) on the map, interleaved X, Y. */
  readonly path: Float64Array;
  readonly circles: readonly EnvelopeCircle[];
}

/** Sample fit.toMap(S, t) over [S0, S1], through every node S (so controls lie on a vertex). */
export function samplePath(
  fit: Transform,
  nodes: readonly number[],
  t: number,
  perSegment = PATH_SAMPLES_PER_SEGMENT,
): Float64Array {
  const S = [...nodes].sort((a, b) => a - b);
  const n = (S.length - 1) * perSegment + 1;
  const Sa = new Float64Array(n),
    ta = new Float64Array(n).fill(t);
  for (let i = 0; i < S.length - 1; i++) {
    for (let j = 0; j < perSegment; j++) Sa[i * perSegment + j] = S[i]! + ((S[i + 1]! - S[i]!) * j) / perSegment;
  }
  Sa[n - 1] = S[S.length - 1]!;
  const X = new Float64Array(n),
    Y = new Float64Array(n);
  fit.toMapInto(Sa, ta, X, Y);
  const out = new Float64Array(2 * n);
  for (let i = 0; i < n; i++) {
    out[2 * i] = X[i]!;
    out[2 * i + 1] = Y[i]!;
  }
  return out;
}

/** Shortest distance from (x, y) to a polyline given as interleaved X, Y. */
export function distanceToPolyline(line: Float64Array, x: number, y: number): number {
  let best = Infinity;
  for (let i = 0; i + 3 < line.length; i += 2) {
    const ax = line[i]!,
      ay = line[i + 1]!,
      bx = line[i + 2]!,
      by = line[i + 3]!;
    const dx = bx - ax,
      dy = by - ay,
      L2 = dx * dx + dy * dy;
    const u = L2 === 0 ? 0 : Math.min(1, Math.max(0, ((x - ax) * dx + (y - ay) * dy) / L2));
    best = Math.min(best, Math.hypot(x - ax - u * dx, y - ay - u * dy));
  }
  return best;
}

/**
 * The paper's Fig. 1 construction for a fit: circles of radius k * |t_i| (t = 0 is the flight
 * line) about each enabled control's map position, and how far each is from tangent to the path.
 */
export function envelope(fit: Transform, controls: readonly Control[]): Envelope {
  const k = fit.diagnostics.k;
  const enabled = controls.filter((c) => c.enabled !== false);
  const path = samplePath(
    fit,
    [...new Set([...enabled.map((c) => c.S), ...fit.range])].filter((S) => S >= fit.range[0] && S <= fit.range[1]),
    0,
  );
  const circles = enabled.map((c) => {
    const radius = k * Math.abs(c.t);
    return { id: c.id, X: c.X, Y: c.Y, radius, tangencyError: distanceToPolyline(path, c.X, c.Y) - radius };
  });
  return { path, circles };
}
