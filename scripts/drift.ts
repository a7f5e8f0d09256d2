/**
 * Drift legs measured from two strips against the simulator's exact truth: the figures that
 * docs/accuracy.md reports ("Drift between two passes", npm run accuracy) and
 * tests/tracks/drift-accuracy.test.ts asserts, from one function, so that they cannot drift apart.
 *
 * Each pass is fitted on its own with the default model (flightpath), its floe sightings are
 * projected, and src/tracks makes the tracks and legs. A sighting's time is read off the strip's
 * time marks (linear between them, as a person reads a film); its error estimate is the fit's
 * leave-one-out error interpolated in S between the controls (the app's targets table's rule),
 * taken as a 2-D error, so its 1-sigma per coordinate is that over sqrt(2).
 */
import { fitFlightpath, fitErrors, type Control, type FlightpathOptions } from "../src/geometry";
import { isoInstant } from "../src/sim/instant";
import { stripFrame, type FlightLine } from "../src/strip";
import { twoPass, type Pass, type TwoPass } from "../src/sim/two-pass";
import { pairSpec, type PairOptions } from "../src/sim/two-pass-cases";
import { buildTracks, type Sighting } from "../src/tracks";

/** One strip as a project holds it: its controls, and its floe picks with their times. */
export interface PassObservations {
  readonly id: string;
  readonly controls: readonly Control[];
  readonly targets: readonly { readonly floe: string; readonly S: number; readonly t: number; readonly time: string }[];
}

/** A leg's true displacement (km) and its dt (h). */
export interface TrueLeg {
  readonly floe: string;
  readonly dX: number;
  readonly dY: number;
  readonly dtHours: number;
}

/** A measured leg against its truth. */
export interface LegError {
  readonly floe: string;
  /** Measured minus true displacement (km). */
  readonly eX: number;
  readonly eY: number;
  /** Measured minus true speed (km/day). */
  readonly speed: number;
  /** The leg's stated 1-sigma (km, along any direction). */
  readonly sigmaKm: number;
}

const HOURS_PER_DAY = 24;

/** T at film S from the strip's time marks, linear between them. */
export function markedTime(marks: Pass["marks"], S: number): number {
  let i = 0;
  while (i < marks.length - 2 && marks[i + 1]!.S < S) i++;
  const a = marks[i]!,
    b = marks[i + 1]!;
  return a.T + ((S - a.S) / (b.S - a.S)) * (b.T - a.T);
}

/** A simulated pass as a project would hold it: its controls, and its floes at their exact strip positions with marked times. */
export function observationsOf(p: Pass): PassObservations {
  return {
    id: p.spec.id,
    controls: p.controls.map(({ id, S, t, X, Y }) => ({ id, S, t, X, Y })),
    targets: p.sightings.map((s) => ({
      floe: s.floe,
      S: s.S,
      t: s.t,
      time: isoInstant(p.spec.takeoffMs + 1000 * markedTime(p.marks, s.S), p.spec.zoneMinutes),
    })),
  };
}

/** A strip of the sample's file (sample.json): its line, controls and floe targets, all by pixel. */
export interface SampleStrip {
  readonly id: string;
  readonly line: FlightLine;
  readonly controls: readonly {
    readonly id: string;
    readonly strip: readonly [number, number];
    readonly map: readonly [number, number];
  }[];
  readonly targets: readonly {
    readonly floe: string;
    readonly strip: readonly [number, number];
    readonly time: string;
  }[];
}

/** A strip of the sample's file as a project would hold it: pixels to S and t through its flight line. */
export function observationsOfStrip(s: SampleStrip): PassObservations {
  const frame = stripFrame(s.line);
  return {
    id: s.id,
    controls: s.controls.map((c) => {
      const [S, t] = frame.toST(c.strip[0], c.strip[1]);
      return { id: c.id, S, t, X: c.map[0], Y: c.map[1] };
    }),
    targets: s.targets.map((q) => {
      const [S, t] = frame.toST(q.strip[0], q.strip[1]);
      return { floe: q.floe, S, t, time: q.time };
    }),
  };
}

export const trueLegsOf = (tp: TwoPass): TrueLeg[] =>
  tp.legs.map((l) => ({ floe: l.floe, dX: l.dX, dY: l.dY, dtHours: l.dtSeconds / 3600 }));

/** A pass's sightings: fitted on its own controls (flightpath, `options` its own), projected, with their error estimates. */
export function sightingsOf(p: PassObservations, options: FlightpathOptions = {}): Sighting[] {
  const fit = fitFlightpath(p.controls, options);
  const sd = fitErrors(
    fit.diagnostics,
    p.controls,
    p.targets.map((q) => q.S),
    p.targets.map((q) => q.t),
  );
  return p.targets.map((q, i) => {
    const m = fit.toMap(q.S, q.t);
    return { floe: q.floe, strip: p.id, time: q.time, X: m.X, Y: m.Y, sigma: sd[i]! / Math.SQRT2 };
  });
}

/** Every leg the sightings make (planar km maps), against its truth. */
export function legErrors(sightings: readonly Sighting[], truth: readonly TrueLeg[]): LegError[] {
  const tracks = buildTracks(sightings, { kmPerUnit: 1, fromPlanar: (X, Y) => [X, Y] }, false);
  const byFloe = new Map(truth.map((l) => [l.floe, l]));
  const out: LegError[] = [];
  for (const leg of tracks.tracks.flatMap((t) => t.legs)) {
    const z = byFloe.get(leg.floe);
    if (!z) throw new Error(`floe ${leg.floe}: a measured leg with no true one`);
    const trueSpeed = (Math.hypot(z.dX, z.dY) / z.dtHours) * HOURS_PER_DAY;
    out.push({
      floe: leg.floe,
      eX: leg.dXKm - z.dX,
      eY: leg.dYKm - z.dY,
      speed: leg.speedKmPerDay! - trueSpeed,
      sigmaKm: leg.sigmaKm!,
    });
  }
  if (out.length !== truth.length) throw new Error(`${out.length} legs measured, ${truth.length} true`);
  return out;
}

/** The legs of strips as a project holds them, against their truth. */
export const stripLegErrors = (passes: readonly PassObservations[], truth: readonly TrueLeg[]) =>
  legErrors(
    passes.flatMap((p) => sightingsOf(p)),
    truth,
  );

/** Legs' errors pooled. */
export interface DriftFigures {
  readonly legs: number;
  /** RMS and largest length of the leg vector's error (km). */
  readonly rms: number;
  readonly max: number;
  /** RMS and largest absolute speed error (km/day). */
  readonly speedRms: number;
  readonly speedMax: number;
  /** RMS of |error| / (sqrt(2) sigma): 1 when the stated sigma is right. */
  readonly rmsZ: number;
  /** The share of legs whose error lies within 2.45 sigma (the 2-D 95 % radius). */
  readonly within95: number;
}

export function pooled(errors: readonly LegError[]): DriftFigures {
  const n = errors.length,
    e2 = errors.map((e) => e.eX ** 2 + e.eY ** 2);
  const z2 = errors.map((e, i) => e2[i]! / (2 * e.sigmaKm ** 2));
  return {
    legs: n,
    rms: Math.sqrt(e2.reduce((a, b) => a + b, 0) / n),
    max: Math.sqrt(Math.max(...e2)),
    speedRms: Math.sqrt(errors.reduce((a, e) => a + e.speed ** 2, 0) / n),
    speedMax: Math.max(...errors.map((e) => Math.abs(e.speed))),
    rmsZ: Math.sqrt(z2.reduce((a, b) => a + b, 0) / n),
    within95: z2.filter((z) => 2 * z <= 2.4477 ** 2).length / n,
  };
}

/** Sum of squared distances (km^2) of the sightings from their truth, in order. */
export function positionSS(got: readonly Sighting[], truth: readonly { X: number; Y: number }[]): number {
  return got.reduce((a, s, i) => a + (s.X - truth[i]!.X) ** 2 + (s.Y - truth[i]!.Y) ** 2, 0);
}

/**
 * The band within which flightpath counted a control as on the flight line until it stopped sorting
 * them (0.025 of the controls' S span): the report still groups the pairs by it, to show what changed.
 */
export const LINE_BAND = 0.025;

/** Controls within LINE_BAND of a pass's flight line. */
export function lineControls(p: Pass): number {
  const S = p.controls.map((c) => c.S),
    band = LINE_BAND * (Math.max(...S) - Math.min(...S));
  return p.controls.filter((c) => Math.abs(c.t) <= band).length;
}

/** One seeded pair measured: its legs' errors, each pass's line controls, and each pass's positions' squared errors. */
export interface PairCase {
  readonly seed: number;
  readonly errors: readonly LegError[];
  readonly lineControls: readonly [number, number];
  /** Per pass, the sum of squared position errors (km^2) over its sightings, and how many. */
  readonly positionSS: readonly [number, number];
  readonly positions: readonly [number, number];
}

export function pairCase(seed: number, opts: PairOptions = {}, fit: FlightpathOptions = {}): PairCase {
  const tp = twoPass(pairSpec(seed, opts));
  const sightings = tp.passes.map((p) => sightingsOf(observationsOf(p), fit));
  return {
    seed,
    errors: legErrors(sightings.flat(), trueLegsOf(tp)),
    lineControls: [lineControls(tp.passes[0]), lineControls(tp.passes[1])],
    positionSS: [positionSS(sightings[0]!, tp.passes[0].sightings), positionSS(sightings[1]!, tp.passes[1].sightings)],
    positions: [tp.passes[0].sightings.length, tp.passes[1].sightings.length],
  };
}

/** Pairs' legs pooled, with each pass's positions' RMS (km) and the worst pair. */
export interface PairFigures extends DriftFigures {
  readonly pairs: number;
  readonly positionRms: readonly [number, number];
  readonly worst: { readonly seed: number; readonly rms: number };
}

export function pairFigures(cases: readonly PairCase[]): PairFigures {
  const per = cases.map((c) => ({ seed: c.seed, rms: pooled(c.errors).rms })).sort((a, b) => b.rms - a.rms);
  const rms = (i: 0 | 1) =>
    Math.sqrt(cases.reduce((a, c) => a + c.positionSS[i], 0) / cases.reduce((a, c) => a + c.positions[i], 0));
  return {
    ...pooled(cases.flatMap((c) => c.errors)),
    pairs: cases.length,
    positionRms: [rms(0), rms(1)],
    worst: per[0]!,
  };
}
