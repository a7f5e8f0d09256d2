/** Where a floe picked on one strip is at another strip's time, from the drift of the floes tracked near it. */
import type { Leg } from "./types";

/**
 * Legs whose midpoints lie within this many grid km of the pick are used: about a strip's
 * half-swath (DESIGN.md: +-25 km), near enough for pack ice to drift together, far enough to
 * find tracked floes on the same pair of strips.
 */
export const PREDICT_RADIUS_KM = 25;
/**
 * Inverse-distance weights 1 / d^p with Shepard's usual p = 2: the nearest legs dominate, so a
 * shear (the fast-ice edge) is followed rather than averaged across.
 */
export const PREDICT_POWER = 2;
/**
 * Distances below this (km) count as this: twice a floe's position error on one strip (0.25 km,
 * DESIGN.md), within which a leg's midpoint is no nearer in any sense that matters, so no leg
 * takes all the weight by being at the pick.
 */
export const PREDICT_NEAR_KM = 0.5;

const MS_PER_HOUR = 3_600_000;

/** Where a floe was picked: its planar map position (map frame units) and the instant of its strip (ms). */
export interface DriftPick {
  readonly X: number;
  readonly Y: number;
  readonly ms: number;
}

/** A predicted position and how it was made. */
export interface DriftPrediction {
  /** Planar map position at the asked time, map frame units. */
  readonly X: number;
  readonly Y: number;
  /** The weighted mean velocity, grid km per hour (east, north on a planar map). */
  readonly vXKmPerHour: number;
  readonly vYKmPerHour: number;
  /** How many legs it is made from (>= 1). */
  readonly legs: number;
  /** The nearest of them: its midpoint's grid distance from the pick, km. */
  readonly nearestKm: number;
  /**
   * The legs' disagreement carried to the asked time: the weighted RMS deviation of their
   * velocities from the mean, times |dt|, grid km (0 from one leg).
   */
  readonly spreadKm: number;
}

/** A leg's velocity (grid km/h) and its midpoint's distance from the pick (km), or undefined when it has no speed. */
function legVelocity(leg: Leg, pick: DriftPick, kmPerUnit: number) {
  if (!(leg.dtHours > 0)) return undefined; // zero dt: the two strips' disagreement, not a drift
  const mX = (leg.from.X + leg.to.X) / 2,
    mY = (leg.from.Y + leg.to.Y) / 2;
  const d = Math.hypot(mX - pick.X, mY - pick.Y) * kmPerUnit;
  return { vX: leg.dXKm / leg.dtHours, vY: leg.dYKm / leg.dtHours, d };
}

/**
 * The floe picked at `pick` carried to the instant `atMs` by the inverse-distance weighted mean
 * velocity (weights 1 / max(d, PREDICT_NEAR_KM)^PREDICT_POWER) of the legs whose midpoints are
 * within PREDICT_RADIUS_KM of it (grid km, so a planar and a geographic map's projected frame
 * alike). Steady drift is assumed: the mean velocity times the time between, forward or back.
 * Legs of zero dt have no velocity and are left out. Undefined when no leg is near enough.
 *
 * @example predictDrift({ X: 0, Y: 0, ms: 0 }, 12 * 3_600_000, legs, 1)
 *   // one leg 2 km away moving 1 km/h east: { X: 12, Y: 0, legs: 1, ... }
 */
export function predictDrift(
  pick: DriftPick,
  atMs: number,
  legs: readonly Leg[],
  kmPerUnit: number,
  radiusKm = PREDICT_RADIUS_KM,
): DriftPrediction | undefined {
  let w = 0,
    vX = 0,
    vY = 0,
    n = 0,
    nearest = Infinity;
  const near: { vX: number; vY: number; w: number }[] = [];
  for (const leg of legs) {
    const v = legVelocity(leg, pick, kmPerUnit);
    if (!v || !(v.d <= radiusKm)) continue;
    const wi = 1 / Math.max(v.d, PREDICT_NEAR_KM) ** PREDICT_POWER;
    near.push({ vX: v.vX, vY: v.vY, w: wi });
    w += wi;
    vX += wi * v.vX;
    vY += wi * v.vY;
    n++;
    nearest = Math.min(nearest, v.d);
  }
  if (n === 0) return undefined;
  vX /= w;
  vY /= w;
  const hours = (atMs - pick.ms) / MS_PER_HOUR;
  const variance = near.reduce((s, l) => s + l.w * ((l.vX - vX) ** 2 + (l.vY - vY) ** 2), 0) / w;
  return {
    X: pick.X + (vX * hours) / kmPerUnit,
    Y: pick.Y + (vY * hours) / kmPerUnit,
    vXKmPerHour: vX,
    vYKmPerHour: vY,
    legs: n,
    nearestKm: nearest,
    spreadKm: Math.sqrt(variance) * Math.abs(hours),
  };
}
