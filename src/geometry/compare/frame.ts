import { COINCIDENT_REL } from "../constants";
import { FitError } from "../types";

/**
 * A centring and one isotropic scale for a 2-D point set: u = (x - cx) / scale. One scale for
 * both axes keeps the geometry (a nearly collinear set stays nearly collinear), so the
 * condition number of a design built on it says how well the points span the plane; scaling
 * each axis to unit spread would hide exactly that.
 */
export interface Frame {
  readonly cx: number;
  readonly cy: number;
  /** RMS distance of the points from their centroid. */
  readonly scale: number;
}

/** The centroid of the points (x[i], y[i]) and their RMS distance from it; never throws. */
export function spreadOf(x: Float64Array, y: Float64Array): Frame {
  const n = x.length;
  let cx = 0,
    cy = 0;
  for (let i = 0; i < n; i++) {
    cx += x[i]!;
    cy += y[i]!;
  }
  cx /= n;
  cy /= n;
  let r2 = 0;
  for (let i = 0; i < n; i++) r2 += (x[i]! - cx) ** 2 + (y[i]! - cy) ** 2;
  return { cx, cy, scale: Math.sqrt(r2 / n) };
}

/**
 * Below this distance two of the points count as one: COINCIDENT_REL of their spread or of the
 * centroid's distance from the origin, whichever is larger (rounding grows with both).
 */
export function coincidentBelow(f: Frame): number {
  return COINCIDENT_REL * Math.max(f.scale, Math.hypot(f.cx, f.cy));
}

/**
 * The frame of the points (x[i], y[i]). Fails, naming the method, when they all coincide to
 * rounding (spread below COINCIDENT_REL of their distance from the origin): no frame to fit in.
 */
export function frameOf(method: string, where: "strip" | "map", x: Float64Array, y: Float64Array): Frame {
  const f = spreadOf(x, y);
  if (!(f.scale > COINCIDENT_REL * Math.hypot(f.cx, f.cy)) || f.scale === 0) {
    throw new FitError(
      `${method}: all enabled controls share one ${where} point (to rounding), so there is nothing to fit`,
    );
  }
  return f;
}
