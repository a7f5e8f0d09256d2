import { CHUKCHI_FLIGHT, CHUKCHI_SWATH, chukchiSceneSpec } from "./chukchi";
import { CHUKCHI_PASS_B, pairFlights } from "./pass-flights";
import { seededRng } from "./random";
import type { SceneSpec } from "./scene";
import type { TwoPassSpec } from "./two-pass";

/**
 * The two-pass cases: the Chukchi sample's (its first pass is the Synthetic Chukchi strip's
 * flight over the same scene) and seeded pairs for the accuracy report.
 */

/** The seed of the Chukchi scene, as the single-strip sample's. */
export const CHUKCHI_TWO_PASS_SEED = 1978;
/** Picking noise on the controls' map positions (km per coordinate): the single-strip sample's. */
export const TWO_PASS_MAP_NOISE_KM = 0.07;
/** The strip images show film S 0-125 km, as the single-strip sample's. */
const IMAGE_S = [0, 125] as const;
const MS_PER_MINUTE = 60_000;
/** Alaska Daylight Time, UTC-8, in which the sample's times are written. */
const AKDT = -8 * 60;

/**
 * The sample: the first pass off at 10:20 AKDT on 16 April 2024, the second at 11:05 the next
 * day (24.75 h later); the pack ice drifting 9 km/day north-east along the fast-ice edge, with
 * the speed rising over 4 km (1 - 1/e of it) seaward of the edge.
 */
export function chukchiTwoPassSpec(snap?: SceneSpec["snap"]): TwoPassSpec {
  return {
    seed: CHUKCHI_TWO_PASS_SEED,
    passes: [
      { id: "A", flight: CHUKCHI_FLIGHT, takeoffMs: Date.UTC(2024, 3, 16, 18, 20), zoneMinutes: AKDT },
      { id: "B", flight: CHUKCHI_PASS_B, takeoffMs: Date.UTC(2024, 3, 17, 19, 5), zoneMinutes: AKDT },
    ],
    scene: chukchiSceneSpec(CHUKCHI_TWO_PASS_SEED, snap),
    drift: { speedKmPerDay: 9, shearKm: 4 },
    swathKm: CHUKCHI_SWATH,
    imageS: IMAGE_S,
    mapNoiseKm: TWO_PASS_MAP_NOISE_KM,
    sharedMapPicks: true,
  };
}

/** Options of a seeded pair. */
export interface PairOptions {
  /** One map pick per landmark for both strips (default), or each strip its own. */
  readonly sharedMapPicks?: boolean;
}

/**
 * A seeded pair over the Chukchi scene's layout: both passes over one plan (pass-flights.ts),
 * 20-30 h apart (to the minute), written in UTC or AKDT; the drift 4-12 km/day along the edge
 * either way, its shear over 2-8 km.
 */
export function pairSpec(seed: number, opts: PairOptions = {}): TwoPassSpec {
  const rng = seededRng(seed, 23);
  const [a, b] = pairFlights(seed);
  const takeoff = Date.UTC(2024, 3, 1) + Math.round(rng.uniform(0, 60 * 24 * 30)) * MS_PER_MINUTE;
  const later = takeoff + Math.round(rng.uniform(20 * 60, 30 * 60)) * MS_PER_MINUTE;
  const zone = () => (rng.next() < 0.5 ? 0 : AKDT);
  const speed = rng.uniform(4, 12) * (rng.next() < 0.5 ? -1 : 1);
  return {
    seed,
    passes: [
      { id: "A", flight: a, takeoffMs: takeoff, zoneMinutes: zone() },
      { id: "B", flight: b, takeoffMs: later, zoneMinutes: zone() },
    ],
    scene: chukchiSceneSpec(seed),
    drift: { speedKmPerDay: speed, shearKm: rng.uniform(2, 8) },
    swathKm: CHUKCHI_SWATH,
    imageS: IMAGE_S,
    mapNoiseKm: TWO_PASS_MAP_NOISE_KM,
    sharedMapPicks: opts.sharedMapPicks ?? true,
  };
}
