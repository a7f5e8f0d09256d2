/**
 * What moves a simulated aircraft (flight.ts integrates it): the manoeuvres as phases of the
 * heading, the seeded wander added to it, and the wind, linear in time; from them the heading, the
 * turn rate, the ground velocity and the crab at any time. Units and angles as in flight.ts.
 */
import type { Manoeuvre, Vec, Wander } from "./flight";
import { seededRng } from "./random";
import { floorIndex } from "./roots";

/** Shorter roll-ins (s) count as instant: the path moves < V rate MIN_ROLL^2 ~ 1e-15 km, and rate / roll cannot overflow. */
const MIN_ROLL = 1e-6;
/** A turn's hold (angle / rate - roll) may round below 0 by this fraction of the roll when the ramps take it all. */
const HOLD_SLACK = 1e-12;
/** Wander weights are drawn from [WANDER_MIN_WEIGHT, 1) before scaling to the amplitude: no term is negligible. */
const WANDER_MIN_WEIGHT = 0.5;

/** A piece of the manoeuvre heading: psi = psi0 + rate0 tau + accel tau^2 / 2, tau = T - t0. */
type Phase = { readonly t0: number; readonly psi0: number; readonly rate0: number; readonly accel: number };

/** The manoeuvres as phases of the heading from take-off (at heading 0), and the flight time; a RangeError names a bad manoeuvre. */
export function buildPhases(ms: readonly Manoeuvre[]): { phases: Phase[]; duration: number } {
  const phases: Phase[] = [];
  let t = 0,
    psi = 0;
  const push = (dur: number, rate0: number, accel: number) => {
    phases.push({ t0: t, psi0: psi, rate0, accel });
    psi += rate0 * dur + 0.5 * accel * dur * dur;
    t += dur;
  };
  ms.forEach((m, i) => {
    const bad = (what: string) => new RangeError(`manoeuvre ${i} (${m.kind}): ${what}`);
    if (m.kind === "straight") {
      if (!(m.duration > 0)) throw bad(`duration must be > 0, got ${m.duration}`);
      return push(m.duration, 0, 0);
    }
    const r = Math.sign(m.angle) * m.rate;
    if (!(m.rate > 0) || !((m.rollTime ?? 0) >= 0) || !(r !== 0)) {
      throw bad(`needs angle != 0, rate > 0, rollTime >= 0; got ${m.angle}, ${m.rate}, ${m.rollTime}`);
    }
    const roll = (m.rollTime ?? 0) < MIN_ROLL ? 0 : m.rollTime!;
    // The two roll ramps turn rate * roll between them; the hold at full rate does the rest.
    const hold = Math.abs(m.angle) / m.rate - roll;
    // Tolerate rounding in angle / rate when the roll ramps take the whole turn.
    if (hold < -HOLD_SLACK * roll)
      throw bad(`${m.angle} rad at ${m.rate} rad/s is too short for ${roll} s roll-in and out`);
    if (roll > 0) push(roll, 0, r / roll);
    if (hold > 0) push(hold, r, 0);
    if (roll > 0) push(roll, r, -r / roll);
  });
  if (phases.length === 0) throw new RangeError("a flight needs at least one manoeuvre");
  return { phases, duration: t };
}

/** One wander term, a sin(w T + phi), taken relative to take-off. */
interface WanderTerm {
  readonly a: number;
  readonly w: number;
  readonly phi: number;
}

/** What moves the aircraft: the spec resolved to numbers, its phases and its wander. Immutable. */
export interface Motion {
  readonly heading: number;
  readonly V: number;
  readonly W0: Vec;
  readonly W1: Vec;
  readonly filmScale: number;
  readonly drift: number;
  readonly k: number;
  readonly duration: number;
  readonly phases: readonly Phase[];
  /** Each phase's start time, for floorIndex. */
  readonly starts: readonly number[];
  readonly wander: readonly WanderTerm[];
}

/** Wander terms a sin(w T + phi), seeded; the amplitudes sum to `amplitude`. None without a wander. */
export function wanderTerms(wv: Wander | undefined): WanderTerm[] {
  const terms = wv ? (wv.terms ?? 3) : 0,
    rng = seededRng(wv?.seed ?? 0);
  if (wv && !(Number.isInteger(terms) && terms >= 1 && wv.periods[0] > 0 && wv.periods[1] >= wv.periods[0])) {
    throw new RangeError(`wander needs terms >= 1 and 0 < periods[0] <= periods[1], got ${terms}, [${wv.periods}]`);
  }
  const weights = Array.from({ length: terms }, () => rng.uniform(WANDER_MIN_WEIGHT, 1));
  const total = weights.reduce((a, b) => a + b, 0);
  return weights.map((u) => {
    const w = (2 * Math.PI) / rng.uniform(wv!.periods[0], wv!.periods[1]);
    return { a: (wv!.amplitude * u) / total, w, phi: rng.uniform(0, 2 * Math.PI) };
  });
}

/** The wind at time T (linear between take-off and landing). */
export function windAt(m: Motion, T: number): Vec {
  const { W0, W1, duration } = m;
  return {
    X: W0.X + ((W1.X - W0.X) * T) / duration,
    Y: W0.Y + ((W1.Y - W0.Y) * T) / duration,
  };
}

/** The heading at T (rad): its phase's, plus the wander. */
export function headingAt(m: Motion, T: number): number {
  const p = m.phases[floorIndex(m.starts, T, m.phases.length)]!;
  const tau = T - p.t0;
  let psi = m.heading + p.psi0 + p.rate0 * tau + 0.5 * p.accel * tau * tau;
  for (const { a, w, phi } of m.wander) psi += a * (Math.sin(w * T + phi) - Math.sin(phi));
  return psi;
}

/** d heading / dT at T (rad/s): its phase's, plus the wander's. */
export function turnRateAt(m: Motion, T: number): number {
  const p = m.phases[floorIndex(m.starts, T, m.phases.length)]!;
  let rate = p.rate0 + p.accel * (T - p.t0);
  for (const { a, w, phi } of m.wander) rate += a * w * Math.cos(w * T + phi);
  return rate;
}

/** The ground velocity at T (km/s): the airspeed along the heading, plus the wind. */
export function groundVelocityAt(m: Motion, T: number): Vec {
  const psi = headingAt(m, T),
    W = windAt(m, T);
  return { X: m.V * Math.cos(psi) + W.X, Y: m.V * Math.sin(psi) + W.Y };
}

/** Track angle minus heading at T (rad): atan2(W . n, V + W . h) for heading h, left normal n. */
export function crabAt(m: Motion, T: number): number {
  const psi = headingAt(m, T),
    c = Math.cos(psi),
    s = Math.sin(psi),
    W = windAt(m, T);
  return Math.atan2(-W.X * s + W.Y * c, m.V + W.X * c + W.Y * s);
}
