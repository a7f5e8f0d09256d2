/** Each leg against the truth, where both of its sightings have a true position (a simulated sample). */
import { measureLeg } from "./leg";
import type { Fix, Leg, TrackFrame, Tracks } from "./types";

/** A sighting's true planar position (map frame units), as the simulator knows it. */
export interface TrueSighting {
  readonly floe: string;
  readonly strip: string;
  readonly X: number;
  readonly Y: number;
}

/** How far a leg is from the true one. */
export interface LegError {
  /** Length of the displacement's error, grid km: |(dX, dY) - (dX, dY)_true|. */
  readonly displacementKm: number;
  /** Speed minus the true speed, km/day (undefined for a leg of zero dt). */
  readonly speedKmPerDay?: number;
}

const key = (floe: string, strip: string) => `${floe}\u0000${strip}`;

/**
 * The error of every leg whose two sightings have a true position: the true leg is measured by
 * the same arithmetic as the leg (measureLeg, between the true positions at the same times), so
 * the speed error compares like with like on a geographic map too. Legs without both truths are
 * absent from the map.
 *
 * @example legErrors(tracks, [{ floe: "F1", strip: "a", X: 0, Y: 0 }, { floe: "F1", strip: "b", X: 12, Y: 0 }], frame)
 */
export function legErrors(
  tracks: Tracks,
  truth: readonly TrueSighting[],
  frame: TrackFrame,
): ReadonlyMap<Leg, LegError> {
  const at = new Map<string, TrueSighting>();
  for (const t of truth) if (Number.isFinite(t.X) && Number.isFinite(t.Y)) at.set(key(t.floe, t.strip), t);
  const out = new Map<Leg, LegError>();
  const moved = (f: Fix, t: TrueSighting): Fix => {
    if (!tracks.geographic) return { ...f, X: t.X, Y: t.Y };
    const [lon, lat] = frame.fromPlanar(t.X, t.Y);
    return { ...f, X: t.X, Y: t.Y, lon, lat };
  };
  for (const track of tracks.tracks) {
    for (const leg of track.legs) {
      const a = at.get(key(leg.floe, leg.from.strip)),
        b = at.get(key(leg.floe, leg.to.strip));
      if (!a || !b) continue;
      const truthLeg = measureLeg(leg.index, moved(leg.from, a), moved(leg.to, b), frame, tracks.geographic);
      const displacementKm = Math.hypot(leg.dXKm - truthLeg.dXKm, leg.dYKm - truthLeg.dYKm);
      const speed =
        leg.speedKmPerDay !== undefined && truthLeg.speedKmPerDay !== undefined
          ? leg.speedKmPerDay - truthLeg.speedKmPerDay
          : undefined;
      out.set(leg, { displacementKm, ...(speed !== undefined ? { speedKmPerDay: speed } : {}) });
    }
  }
  return out;
}
