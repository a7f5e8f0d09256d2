import { CHUKCHI_FLIGHT } from "./chukchi";
import { simulateFlight, type FlightSpec, type Manoeuvre, type Vec } from "./flight";
import { seededRng, type Rng } from "./random";

/**
 * Flights for two passes over one coast: the second survey flies the first one's planned track
 * in its own wind, so it is steered (its heading set off the track by its own crab) where the
 * first pass crabbed the other way, and it flies its turns a little differently.
 */

const DEG = Math.PI / 180;
/** True airspeed of the passes (km/s), as the Chukchi flight's: 360 km/h. */
const AIRSPEED = CHUKCHI_FLIGHT.airspeed;

const straight = (km: number): Manoeuvre => ({ kind: "straight", duration: km / AIRSPEED });
const turn = (deg: number, radiusKm: number, rollTime: number): Manoeuvre => ({
  kind: "turn",
  angle: deg * DEG,
  rate: AIRSPEED / radiusKm,
  rollTime,
});

/** The track angle at take-off (rad): the heading turned by the crab, atan2(W . n, V + W . h). */
export function trackAtTakeoff(spec: FlightSpec): number {
  const W = spec.wind ?? { X: 0, Y: 0 },
    c = Math.cos(spec.heading),
    s = Math.sin(spec.heading);
  return spec.heading + Math.atan2(-W.X * s + W.Y * c, spec.airspeed + W.X * c + W.Y * s);
}

/** The heading (rad) that makes good the track angle `track` in the wind W at airspeed V: track - asin(W x track / V). */
export function headingForTrack(track: number, W: Vec, V: number): number {
  return track - Math.asin((Math.cos(track) * W.Y - Math.sin(track) * W.X) / V);
}

/** A point `along` km ahead of and `left` km to the left of `p` on a track at angle `track`. */
const offset = (p: Vec, track: number, along: number, left: number): Vec => ({
  X: p.X + along * Math.cos(track) - left * Math.sin(track),
  Y: p.Y + along * Math.sin(track) + left * Math.cos(track),
});

const PASS_B_WIND: Vec = { X: 0.0035, Y: -0.003 };

/**
 * The Chukchi flight's second pass, a day later: a 4.6 m/s wind from the north-west veering to
 * 5.9 m/s (a 2.5-3.4 deg crab to the right, where the first pass crabbed 3.4-3.6 deg to the
 * left), steered onto the first pass's track at take-off from 0.5 km to seaward of its take-off;
 * turns of 31 deg at radius 95 km and -11 deg at 115 km (the first: 30 at 100, -12 at 110); its
 * own heading wander. Its line stays within 2.6 km of the five islands and the spit's tip that lie
 * near the first pass's line, so they are on its line too (docs/two-pass.md).
 */
export const CHUKCHI_PASS_B: FlightSpec = {
  heading: headingForTrack(trackAtTakeoff(CHUKCHI_FLIGHT), PASS_B_WIND, AIRSPEED),
  airspeed: AIRSPEED,
  start: offset(CHUKCHI_FLIGHT.start ?? { X: 0, Y: 0 }, trackAtTakeoff(CHUKCHI_FLIGHT), 0, 0.5),
  wind: PASS_B_WIND,
  windEnd: { X: 0.0047, Y: -0.0036 },
  wander: { amplitude: 0.5 * DEG, periods: [300, 900], seed: 2024 },
  manoeuvres: [straight(18), turn(31, 95, 15), straight(18.5), turn(-11, 115, 10), straight(17)],
};

/** A pair's wind: 3-12 m/s (km/s here) from any direction, veering by up to 15 deg and changing by up to 15 % over the flight. */
const PAIR_WIND_KMS = [0.003, 0.012] as const;
const PAIR_VEER_DEG = 15;
const PAIR_GUST = 0.15;

/** A flight plan: the track angle at take-off and the legs between two turns, each [deg, radius km]. */
interface Plan {
  readonly track: number;
  readonly legs: readonly [number, number, number];
  readonly turns: readonly [readonly [number, number], readonly [number, number]];
}

/** Arc lengths (km) of a plan's turns are kept to these, so that its straight legs leave room for the last one. */
const MAX_ARC = [50, 25] as const;
/** Film a pass must give (km): the strip image's 125 km and a margin. */
const PAIR_FILM_KM = 127;

/**
 * The plan of a pair, about the Chukchi flight's: legs of 14-22 km, a 20-40 deg left turn at
 * radius 80-120 km and a 5-18 deg right one at 90-130 km (arcs at most MAX_ARC), then straight
 * to 131 km in all.
 */
function planOf(rng: Rng): Plan {
  const a1 = rng.uniform(20, 40),
    a2 = -rng.uniform(5, 18);
  const r1 = Math.min(rng.uniform(80, 120), MAX_ARC[0] / (a1 * DEG)),
    r2 = Math.min(rng.uniform(90, 130), MAX_ARC[1] / (-a2 * DEG));
  const l0 = rng.uniform(14, 22),
    l1 = rng.uniform(14, 22);
  return {
    track: rng.uniform(20, 45) * DEG,
    legs: [l0, l1, 131 - l0 - l1 - a1 * DEG * r1 + a2 * DEG * r2],
    turns: [
      [a1, r1],
      [a2, r2],
    ],
  };
}

/** The spec with its last leg lengthened, where its wind shortens the film below `km`. */
function fillFilm(spec: FlightSpec, km: number): FlightSpec {
  const f = simulateFlight(spec),
    short = km - f.sRange[1];
  if (short <= 0) return spec;
  const v = f.groundVelocityAt(f.duration),
    last = spec.manoeuvres[spec.manoeuvres.length - 1]!;
  if (last.kind !== "straight") throw new RangeError("a pass's plan ends on a straight leg");
  const longer = { kind: "straight", duration: last.duration + short / Math.hypot(v.X, v.Y) } as const;
  return { ...spec, manoeuvres: [...spec.manoeuvres.slice(0, -1), longer] };
}

/**
 * One pass over a plan: its own wind (changing linearly over the flight), steered leg by leg
 * onto the plan's track (each heading set off the track by the crab the wind gives at the leg's
 * middle, as a pilot holds a track), off up to 1 km early or late and 1 km to either side; the
 * middle leg's track up to 2 deg off the plan and the last up to 1 deg; turn radii within 15 %,
 * legs within 1 km; a heading wander of 0.2-0.6 deg.
 */
function passOver(plan: Plan, rng: Rng, seed: number): FlightSpec {
  const wind = (speed: number, toward: number): Vec => ({ X: speed * Math.cos(toward), Y: speed * Math.sin(toward) });
  const speed = rng.uniform(...PAIR_WIND_KMS),
    toward = rng.uniform(0, 2 * Math.PI);
  const W0 = wind(speed, toward),
    W1 = wind(
      speed * rng.uniform(1 - PAIR_GUST, 1 + PAIR_GUST),
      toward + rng.uniform(-PAIR_VEER_DEG, PAIR_VEER_DEG) * DEG,
    );
  const misses = [0, rng.uniform(-2, 2) * DEG, rng.uniform(-1, 1) * DEG];
  const [[a1, r1], [a2, r2]] = plan.turns;
  const radii = [r1 * rng.uniform(0.85, 1.15), r2 * rng.uniform(0.85, 1.15)];
  const legs = plan.legs.map((km) => km + rng.uniform(-1, 1));
  // Leg k's middle, in flight time (the air distance flown over V): where its heading is set.
  const arcs = [a1 * DEG * radii[0]!, -a2 * DEG * radii[1]!];
  const mids = [
    legs[0]! / 2,
    legs[0]! + arcs[0]! + legs[1]! / 2,
    legs[0]! + arcs[0]! + legs[1]! + arcs[1]! + legs[2]! / 2,
  ];
  const total = legs.reduce((a, b) => a + b, 0) + arcs[0]! + arcs[1]!;
  const tracks = [plan.track, plan.track + a1 * DEG, plan.track + (a1 + a2) * DEG];
  const headings = tracks.map((tr, k) => {
    const f = mids[k]! / total;
    const W = { X: W0.X + f * (W1.X - W0.X), Y: W0.Y + f * (W1.Y - W0.Y) };
    return headingForTrack(tr + misses[k]!, W, AIRSPEED);
  });
  const turnTo = (k: 1 | 2, roll: number) => turn((headings[k]! - headings[k - 1]!) / DEG, radii[k - 1]!, roll);
  return fillFilm(
    {
      heading: headings[0]!,
      airspeed: AIRSPEED,
      start: offset({ X: 0, Y: 0 }, plan.track, rng.uniform(-1, 1), rng.uniform(-1, 1)),
      wind: W0,
      windEnd: W1,
      wander: { amplitude: rng.uniform(0.2, 0.6) * DEG, periods: [300, 900], seed },
      manoeuvres: [straight(legs[0]!), turnTo(1, 15), straight(legs[1]!), turnTo(2, 10), straight(legs[2]!)],
    },
    PAIR_FILM_KM,
  );
}

/** Two passes over one seeded plan, each with its own wind, crab, curvature and wander. */
export function pairFlights(seed: number): readonly [FlightSpec, FlightSpec] {
  const plan = planOf(seededRng(seed, 20));
  return [passOver(plan, seededRng(seed, 21), seed * 2 + 1), passOver(plan, seededRng(seed, 22), seed * 2 + 2)];
}
