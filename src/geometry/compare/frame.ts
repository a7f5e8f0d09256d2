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

/**
 * The frame of the points (x[i], y[i]). Fails, naming the method, when they all coincide to
 * rounding (spread below COINCIDENT_REL of their distance from the origin): no frame to fit in.
 */
export function frameOf(method: string, where: "strip" | "map", x: Float64Array, y: Float64Array): Frame {
  const n = x.length;
  let cx = 0, cy = 0;
  for (let i = 0; i < n; i++) {
    cx += x[i]!;
    cy += y[i]!;
  }
  cx /= n;
  cy /= n;
  let r2 = 0;
  for (let i = 0; i < n; i++) r2 += (x[i]! - cx) ** 2 + (y[i]! - cy) ** 2;
  const rms = Math.sqrt(r2 / n);
  if (!(rms > COINCIDENT_REL * Math.hypot(cx, cy)) || rms === 0) {
    throw new FitError(`${method}: all enabled controls share one ${where} point (to rounding), so there is nothing to fit`);
  }
  return { cx, cy, scale: rms };
}
