/**
 * Two passes over drifting ice, a day apart, from the simulator: exact image <-> map truth for
 * the controls and for floes (which drift with a known field), each pass with its own
 * heading wander and wind (so its own curvature and crab), time marks along each strip from the
 * simulator's clock. The truth of every leg is known: dX, dY and dt.
 */
import { simulateFlight, type Flight, type FlightSpec } from "../../src/sim";
import { addStrip, type Project, type Strip } from "../../src/state";

const DEG = Math.PI / 180;
/** Pixel size (km): 0.05 along and across, the Chukchi sample's. */
const PX = 0.05;
/** The flight line's row: t = (ROW - row) * PX. */
const ROW = 600;

/** Pass A's start, and the day between the passes. */
export const T0 = Date.UTC(2024, 2, 1, 6, 0, 0);
const DAY_MS = 86_400_000;

/** A floe's drift (km/s): a mean of 8 km/day to the north-east, with shear across X (more to the east). */
const drift = (X: number, _Y: number) => {
  const perDay = { X: 5 + 0.04 * X, Y: 6 - 0.01 * X };
  return { X: perDay.X / 86_400, Y: perDay.Y / 86_400 };
};

/** Where the floes are at T0 (km), in the swath of both passes. */
const FLOES = [
  [20, 8],
  [35, -12],
  [50, 15],
  [62, -5],
  [75, 18],
  [88, -15],
  [100, 6],
  [110, -9],
] as const;
/**
 * The controls of each pass, in its strip frame (S, t km): on the flight line and 15 km either
 * side in turn, every 12 km, as the realistic simulated case has them (src/sim, realistic130km);
 * their map positions are the pass's exact truth.
 */
const CONTROLS_AT = Array.from({ length: 11 }, (_, i) => ({ S: 8 + 12 * i, t: [0, 15, 0, -15][i % 4]! }));

const pass = (heading: number, wind: { X: number; Y: number }, seed: number): Flight =>
  simulateFlight({
    heading,
    airspeed: 0.1,
    start: { X: -5, Y: 0 },
    manoeuvres: [{ kind: "straight", duration: 1500 }],
    wind,
    wander: { amplitude: 2 * DEG, periods: [400, 1500], seed },
  } satisfies FlightSpec);

/** Strip pixel of strip (S, t). */
const pixel = (S: number, t: number) => [S / PX, ROW - t / PX] as const;

export interface Leg {
  readonly floe: string;
  readonly dXKm: number;
  readonly dYKm: number;
  readonly dtHours: number;
}

/** One pass as a strip: the coast controls, the floes where they are when imaged, time marks every 20 km. */
function strip(id: string, flight: Flight, start: number, floes: readonly string[]) {
  const seen = new Map<string, { X: number; Y: number; ms: number }>();
  const targets = FLOES.flatMap(([x, y], i) => {
    // The floe moves while the aircraft flies: find where it is when it is abeam (a fixed point).
    let X: number = x,
      Y: number = y,
      at = flight.toImage(X, Y)!;
    for (let k = 0; k < 5; k++) {
      const ms = start + at.T * 1000;
      const v = drift(x, y);
      X = x + v.X * ((ms - T0) / 1000);
      Y = y + v.Y * ((ms - T0) / 1000);
      at = flight.toImage(X, Y)!;
    }
    if (!floes.includes(`F${i + 1}`)) return [];
    seen.set(`F${i + 1}`, { X, Y, ms: start + at.T * 1000 });
    return [{ id: `T${i + 1}`, floe: `F${i + 1}`, strip: pixel(at.S, at.t) }];
  });
  const controls = CONTROLS_AT.map(({ S, t }, i) => {
    const { X, Y } = flight.toMap(S, t);
    return { id: `C${i + 1}`, strip: pixel(S, t), map: [X, Y] as const, enabled: true };
  });
  const marks = [];
  for (let S = flight.sRange[0]; S <= flight.sRange[1]; S += 20)
    marks.push({ S, time: new Date(start + flight.timeAt(S) * 1000).toISOString() });
  const s: Strip = {
    model: "flightpath",
    strip: {
      id,
      name: `pass ${id}`,
      line: { p0: pixel(0, 0), p1: pixel(130, 0), mirrored: false, pixelAlong: PX, pixelAcross: PX },
      time: { marks },
    },
    controls,
    targets,
  };
  return { strip: s, seen };
}

/** The project (two strips, A then B; B current) and the true legs of the floes seen on both. */
export function twoPasses(): { project: Project; legs: Leg[]; onlyA: string[] } {
  const a = strip("A", pass(0, { X: 0.004, Y: 0.008 }, 3), T0, ["F1", "F2", "F3", "F4", "F5", "F6", "F7"]);
  const b = strip("B", pass(0.05, { X: -0.006, Y: -0.01 }, 8), T0 + DAY_MS, ["F2", "F3", "F4", "F5", "F6", "F7", "F8"]);
  const first: Project = {
    name: "Two passes",
    map: { kind: "planar", kmPerUnit: 1, units: "km" },
    ...a.strip,
  };
  const project = addStrip(b.strip)(first);
  const legs = [...a.seen].flatMap(([floe, from]) => {
    const to = b.seen.get(floe);
    return to ? [{ floe, dXKm: to.X - from.X, dYKm: to.Y - from.Y, dtHours: (to.ms - from.ms) / 3_600_000 }] : [];
  });
  return { project, legs, onlyA: [...a.seen.keys()].filter((f) => !b.seen.has(f)) };
}
