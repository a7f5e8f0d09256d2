import { simulateFlight, type Flight, type FlightSpec } from "./flight";
import { buildScene, type LandmarkSpec, type Scene, type SceneSpec } from "./scene";

/**
 * The "Synthetic Chukchi strip": a survey flight north-east along a Chukchi Sea coast (in the
 * spirit of Ling, Rasmussen & Campbell's site in Alaska), the sea to its left, land to its right.
 * Map frame: km, X east, Y north, take-off at the origin. Strip: S and t in km.
 */

const DEG = Math.PI / 180;
/** True airspeed (km/s): 360 km/h. */
const AIRSPEED = 0.1;
const straight = (km: number) => ({ kind: "straight", duration: km / AIRSPEED }) as const;
const turn = (deg: number, radiusKm: number, rollTime: number) =>
  ({ kind: "turn", angle: deg * DEG, rate: AIRSPEED / radiusKm, rollTime }) as const;

/**
 * About 129 km: 18 km at heading 30 deg (from east, counterclockwise), a 30 deg left turn at
 * radius 100 km, 18 km, a 12 deg right turn at radius 110 km, 15 km; heading wander +-0.4 deg.
 * A 6.2 m/s wind from the south-east blows square to the mean heading: a 3.4-3.6 deg crab.
 */
export const CHUKCHI_FLIGHT: FlightSpec = {
  heading: 30 * DEG,
  airspeed: AIRSPEED,
  start: { X: 0, Y: 0 },
  wind: { X: -0.0044, Y: 0.0044 },
  wander: { amplitude: 0.4 * DEG, periods: [250, 700], seed: 1978 },
  manoeuvres: [straight(18), turn(30, 100, 15), straight(18), turn(-12, 110, 10), straight(15)],
};

/** Half the swath (km): the strip shows |t| <= 25. */
export const CHUKCHI_SWATH = 25;

/**
 * Landmarks for controls: five within 3 km of the flight line (islands off the fast-ice edge, a
 * spit's tip), four 12-19 km off it (thaw lakes inland, islands out at sea), spread along S.
 */
export const CHUKCHI_LANDMARKS: readonly LandmarkSpec[] = [
  { id: "C1", kind: "island", S: 7.5, t: 1.8, size: 0.45 },
  { id: "C2", kind: "lake", S: 19, t: -16, size: 0.9 },
  { id: "C3", kind: "spit", S: 34, t: -2.2, size: 7 },
  { id: "C4", kind: "island", S: 46, t: 15, size: 0.6 },
  { id: "C5", kind: "island", S: 61, t: 2.6, size: 0.4 },
  { id: "C6", kind: "lake", S: 73, t: -19, size: 1.1 },
  { id: "C7", kind: "island", S: 88, t: -1.4, size: 0.5 },
  { id: "C8", kind: "island", S: 100, t: 18, size: 0.55 },
  { id: "C9", kind: "island", S: 113, t: 1.2, size: 0.45 },
];

/** The scene's layout; `snap` moves chosen strip positions (e.g. onto a pixel grid). */
export function chukchiSceneSpec(seed: number, snap?: SceneSpec["snap"]): SceneSpec {
  return {
    seed,
    coastOffset: -6.5,
    coastWiggle: [1.8, 0.6, 0.15],
    fastIceWidth: 4,
    landmarks: CHUKCHI_LANDMARKS,
    floes: { count: 36, S: [11, 110], t: [0.5, 24], radius: [0.5, 2.2] },
    lakes: 70,
    extent: 40,
    ...(snap ? { snap } : {}),
  };
}

/** The flight and its scene. */
export function chukchi(seed: number, snap?: SceneSpec["snap"]): { flight: Flight; scene: Scene } {
  const flight = simulateFlight(CHUKCHI_FLIGHT);
  return { flight, scene: buildScene(flight, chukchiSceneSpec(seed, snap)) };
}
