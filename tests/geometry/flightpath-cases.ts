/** Cases and measures shared by the flightpath suites (split by path and crab model). */
import type { Control, FlightpathDetails, ModelTransform, Transform } from "../../src/geometry";
import { CASE_AIRSPEED, makeControls, makeTargets, seededRng, simulateFlight, type Scenario } from "../../src/sim";

export const DEG = Math.PI / 180;

/** A flightpath fit's details; another model's fit fails the test here. */
export function details(f: ModelTransform): FlightpathDetails {
  if (f.diagnostics.model !== "flightpath") throw new Error(`a flightpath fit was expected, not ${f.model}`);
  return f.diagnostics.details;
}

/** Errors against the simulator's exact truth over a case's targets. */
export function errors(f: Transform, sc: Scenario) {
  const e = sc.targets.map((p, i) => {
    const q = f.toMap(p.S, p.t);
    return Math.hypot(q.X - sc.truth[i]!.X, q.Y - sc.truth[i]!.Y);
  });
  return { max: Math.max(...e), rms: Math.sqrt(e.reduce((s, x) => s + x * x, 0) / e.length) };
}

/** A straight flight in a steady crosswind: exact controls on and off the line, exact targets. */
export function crabbedStraight(heading: number, crabDeg: number) {
  const V = 0.1;
  const wind = {
    X: -Math.sin(heading) * V * Math.tan(crabDeg * DEG),
    Y: Math.cos(heading) * V * Math.tan(crabDeg * DEG),
  };
  const flight = simulateFlight({ heading, airspeed: V, wind, manoeuvres: [{ kind: "straight", duration: 1300 }] });
  const at = [
    [5, 0],
    [30, 0],
    [55, 0],
    [80, 0],
    [110, 0],
    [20, 15],
    [45, -15],
    [70, 15],
    [95, -15],
  ] as const;
  const controls: Control[] = at.map(([S, t], i) => ({ id: `C${i}`, S, t, ...flight.toMap(S, t) }));
  return { flight, controls };
}

/** The wandering flight of wandering7 with a film whose scale drifts by `drift` from take-off to landing. */
export function drifting(seed: number, drift: number, wander = true) {
  const flight = simulateFlight({
    heading: 0.4,
    airspeed: CASE_AIRSPEED,
    filmDrift: drift,
    manoeuvres: [{ kind: "straight", duration: 132 / CASE_AIRSPEED }],
    ...(wander ? { wander: { amplitude: 3 * DEG, periods: [500, 1500] as const, seed } } : {}),
  });
  const at = Array.from({ length: 7 }, (_, i) => ({ S: 5 + 20 * i, t: 0 }));
  const cs = makeControls(flight, at, { image: 0, map: 0 }, seededRng(seed, 2));
  const ts = makeTargets(flight, { count: 100, sRange: [5, 125], swath: 25, sigma: 0 }, seededRng(seed, 3));
  return { flight, controls: cs.controls, targets: ts.targets, truth: ts.truth };
}
