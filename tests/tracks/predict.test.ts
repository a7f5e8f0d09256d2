// The drift prediction, worked by hand: inverse-distance weighted mean velocity of the legs near the pick.
import { describe, expect, it } from "vitest";
import { planarFrame } from "../../src/crs";
import {
  buildTracks,
  predictDrift,
  PREDICT_NEAR_KM,
  PREDICT_RADIUS_KM,
  type Leg,
  type Sighting,
} from "../../src/tracks";

const H = 3_600_000;
const T0 = Date.UTC(2024, 2, 1);
const iso = (hours: number) => new Date(T0 + hours * H).toISOString();

/** A floe's leg from (x0, y0) at hour h0 to (x1, y1) at hour h1, through buildTracks. */
function leg(floe: string, x0: number, y0: number, h0: number, x1: number, y1: number, h1: number, km = 1): Leg {
  const s: Sighting[] = [
    { floe, strip: "a", time: iso(h0), X: x0, Y: y0 },
    { floe, strip: "b", time: iso(h1), X: x1, Y: y1 },
  ];
  return buildTracks(s, planarFrame(km), false).tracks[0]!.legs[0]!;
}

describe("predictDrift", () => {
  it("one leg carries the pick with its velocity: 12 km east in 6 h is 48 km in a day", () => {
    const legs = [leg("A", 10, 0, 0, 22, 0, 6)];
    // The leg's midpoint (16, 0) is hypot(6, 5) = 7.81 km from the pick.
    const p = predictDrift({ X: 10, Y: 5, ms: T0 }, T0 + 24 * H, legs, 1)!;
    expect(p.X).toBeCloseTo(58, 12);
    expect(p.Y).toBeCloseTo(5, 12);
    expect([p.vXKmPerHour, p.vYKmPerHour]).toEqual([2, 0]);
    expect(p.legs).toBe(1);
    expect(p.nearestKm).toBeCloseTo(Math.sqrt(61), 12);
    expect(p.spreadKm).toBe(0);
  });

  it("two legs weighted 1/d^2: 2 km and 4 km away, (1, 0) and (0, 1) km/h give (0.8, 0.2) km/h", () => {
    // Midpoints at (2, 0) and (0, 4) from a pick at the origin.
    const legs = [leg("A", 0, 0, 0, 4, 0, 4), leg("B", 0, -1, 0, 0, 9, 10)];
    expect(legs[0]!.dXKm / legs[0]!.dtHours).toBe(1);
    expect(legs[1]!.dYKm / legs[1]!.dtHours).toBe(1);
    const p = predictDrift({ X: 0, Y: 0, ms: T0 + 2 * H }, T0 + 12 * H, legs, 1)!;
    // Weights 1/4 and 1/16: (0.25 (1, 0) + 0.0625 (0, 1)) / 0.3125 = (0.8, 0.2); over 10 h, (8, 2) km.
    expect(p.vXKmPerHour).toBeCloseTo(0.8, 14);
    expect(p.vYKmPerHour).toBeCloseTo(0.2, 14);
    expect(p.X).toBeCloseTo(8, 12);
    expect(p.Y).toBeCloseTo(2, 12);
    expect(p.legs).toBe(2);
    expect(p.nearestKm).toBeCloseTo(2, 14);
    // Weighted variance (0.25 * 0.08 + 0.0625 * 1.28) / 0.3125 = 0.32 (km/h)^2; sqrt(0.32) * 10 h.
    expect(p.spreadKm).toBeCloseTo(Math.sqrt(0.32) * 10, 12);
  });

  it("goes back in time as well as forward", () => {
    const legs = [leg("A", 0, 0, 0, 0, 12, 12)]; // 1 km/h north
    const p = predictDrift({ X: 3, Y: 3, ms: T0 + 24 * H }, T0, legs, 1)!;
    expect(p.X).toBeCloseTo(3, 12);
    expect(p.Y).toBeCloseTo(-21, 12);
  });

  it("counts legs whose midpoints are within the radius, and none beyond it", () => {
    // Midpoint (0, 0) exactly PREDICT_RADIUS_KM from the pick: in; one 30 km away: out.
    const edge = leg("A", -1, 0, 0, 1, 0, 2);
    const far = leg("B", 29, 0, 0, 31, 0, 2);
    const pick = { X: PREDICT_RADIUS_KM, Y: 0, ms: T0 };
    expect(predictDrift(pick, T0 + H, [edge], 1)?.legs).toBe(1);
    expect(predictDrift({ X: 0, Y: 0, ms: T0 }, T0 + H, [far], 1)).toBeUndefined();
    expect(predictDrift({ X: 0, Y: 0, ms: T0 }, T0 + H, [], 1)).toBeUndefined();
  });

  it("floors the distance: legs 0.1 km and PREDICT_NEAR_KM away weigh the same", () => {
    expect(PREDICT_NEAR_KM).toBe(0.5);
    // Midpoints (0.1, 0) and (0, 0.5): velocities (0, 1) and (1, 0) km/h, equal weights.
    const legs = [leg("A", 0.1, -1, 0, 0.1, 1, 2), leg("B", -1, 0.5, 0, 1, 0.5, 2)];
    const p = predictDrift({ X: 0, Y: 0, ms: T0 }, T0 + 2 * H, legs, 1)!;
    expect(p.vXKmPerHour).toBeCloseTo(0.5, 14);
    expect(p.vYKmPerHour).toBeCloseTo(0.5, 14);
  });

  it("leaves out legs of zero dt (no velocity): with only those, no prediction", () => {
    const still = leg("A", 0, 0, 5, 1, 0, 5);
    expect(still.dtHours).toBe(0);
    expect(predictDrift({ X: 0, Y: 0, ms: T0 }, T0 + H, [still], 1)).toBeUndefined();
    const moving = leg("B", 0, 0, 0, 2, 0, 2);
    expect(predictDrift({ X: 0, Y: 0, ms: T0 }, T0 + H, [still, moving], 1)?.legs).toBe(1);
  });

  it("works in the map's units: a map in metres, radius and velocity in km", () => {
    const km = 0.001;
    // 6 km east and 8 km north in 5 h: (1.2, 1.6) km/h; midpoint (3000, 4000) m is 17.46 km from the pick.
    const legs = [leg("A", 0, 0, 0, 6000, 8000, 5, km)];
    const p = predictDrift({ X: 20000, Y: 0, ms: T0 }, T0 + 10 * H, legs, km)!;
    expect(p.X).toBeCloseTo(32000, 8);
    expect(p.Y).toBeCloseTo(16000, 8);
    expect(p.nearestKm).toBeCloseTo(Math.hypot(17, 4), 12);
    // 26 km away in metres: out.
    expect(predictDrift({ X: 29000, Y: 4000, ms: T0 }, T0 + H, legs, km)).toBeUndefined();
  });
});
