/**
 * The design's accuracy targets, measured against the simulator's exact truth: the figures that
 * docs/accuracy.md reports (npm run accuracy) and tests/geometry/flightpath-targets.test.ts
 * asserts, from one function each, so the report and the test cannot drift apart.
 *
 * - Realistic strips, 5 controls on the line and 4 at +-15 km: flightpath's RMS error.
 * - Controls on the line only: flightpath's RMS over ling1978's.
 * - No wind, no noise, 7 controls on a wandering path: flightpath's max error over ling1978's.
 *
 * And the near-line aims: controls all on the line with ordinary picking noise (nearLine130km),
 * flightpath's RMS over ling1978's, pooled and per strip.
 */
import {
  fitFlightpath,
  fitModel,
  loadModels,
  type Control,
  type ModelTransform,
  type Transform,
} from "../src/geometry";
import { nearLine130km, realistic130km, wandering7, type Scenario } from "../src/sim";

// ling1978 and tps are fitted below, through the models' names.
await loadModels();

export type MapFn = (S: number, t: number) => { X: number; Y: number };

/** The three headings (rad) at which every realistic case is flown: east, north, 225 deg. */
export const HEADINGS: readonly (readonly [string, number])[] = [
  ["east", 0],
  ["north", Math.PI / 2],
  ["225 deg", (5 * Math.PI) / 4],
];

/**
 * ling1978 at its best: only the controls nearest the flight line (it needs them on one line),
 * in a frame turned so that the flight runs along +X (it needs map x increasing).
 */
export function ling1978Best(controls: readonly Control[]): ModelTransform {
  const ts = controls.map((c) => Math.abs(c.t));
  const line = controls.filter((c, i) => ts[i]! <= Math.min(...ts) + 1);
  const a = line[0]!,
    b = line[line.length - 1]!;
  const ang = Math.atan2(b.Y - a.Y, b.X - a.X),
    cs = Math.cos(ang),
    sn = Math.sin(ang);
  const fit = fitModel(
    "ling1978",
    line.map((c) => ({ ...c, X: c.X * cs + c.Y * sn, Y: -c.X * sn + c.Y * cs })),
  );
  return {
    ...fit,
    toMap(S, t) {
      const p = fit.toMap(S, t);
      return { X: p.X * cs - p.Y * sn, Y: p.X * sn + p.Y * cs, extrapolated: p.extrapolated };
    },
  };
}

/** Sum of squared errors and the largest error of `map` over points against their truth. */
export function errorSums(
  map: MapFn,
  pts: readonly { S: number; t: number }[],
  truth: readonly { X: number; Y: number }[],
) {
  let ss = 0,
    max = 0;
  pts.forEach((p, i) => {
    const q = map(p.S, p.t);
    const e2 = (q.X - truth[i]!.X) ** 2 + (q.Y - truth[i]!.Y) ** 2;
    ss += e2;
    max = Math.max(max, e2);
  });
  return { ss, n: pts.length, max: Math.sqrt(max) };
}

/** Root mean square of a pool of error sums. */
const rmsOf = (sums: readonly { ss: number; n: number }[]) =>
  Math.sqrt(sums.reduce((s, x) => s + x.ss, 0) / sums.reduce((s, x) => s + x.n, 0));
const mapOf =
  (f: Transform): MapFn =>
  (S, t) =>
    f.toMap(S, t);
/** The flight's own mapping fed the picks: the error of a perfect model (the targets' own picking noise). */
export const perfectOf =
  (sc: Scenario): MapFn =>
  (S, t) =>
    sc.flight.toMap(Math.min(Math.max(S, sc.flight.sRange[0]), sc.flight.sRange[1]), t);

/** The 5 + 4 strip at every heading and seed, pooled (km). */
export interface OffLineFigures {
  /** flightpath at the targets as picked (with 0.1 km picking noise): what a user gets. */
  readonly endToEnd: number;
  /** flightpath at the targets' exact strip positions: the model's own error. */
  readonly exact: number;
  /** A perfect model fed the picks: the part of endToEnd no model can remove. */
  readonly floor: number;
  readonly ling1978: number;
  readonly tps: number;
}

export function offLineFigures(seeds: readonly number[]): OffLineFigures {
  const e2e = [],
    exact = [],
    floor = [],
    ling = [],
    tps = [];
  for (const seed of seeds) {
    for (const [, heading] of HEADINGS) {
      const sc = realistic130km({ seed, heading, controlsOffLine: true });
      const f = mapOf(fitModel("flightpath", sc.controls));
      e2e.push(errorSums(f, sc.targets, sc.truth));
      exact.push(errorSums(f, sc.exact.targets, sc.truth));
      floor.push(errorSums(perfectOf(sc), sc.targets, sc.truth));
      ling.push(errorSums(mapOf(ling1978Best(sc.controls)), sc.targets, sc.truth));
      tps.push(errorSums(mapOf(fitModel("tps", sc.controls)), sc.targets, sc.truth));
    }
  }
  return { endToEnd: rmsOf(e2e), exact: rmsOf(exact), floor: rmsOf(floor), ling1978: rmsOf(ling), tps: rmsOf(tps) };
}

/** Controls on the line only, at one heading: flightpath's RMS over ling1978's, pooled over the seeds. */
export interface OnLineFigures {
  readonly heading: string;
  readonly flightpath: number;
  readonly ling1978: number;
  /** flightpath / ling1978, targets as picked. */
  readonly ratio: number;
  /** The largest ratio of one seed's RMS errors. */
  readonly worstSeed: number;
}

export function onLineFigures(seeds: readonly number[]): OnLineFigures[] {
  return HEADINGS.map(([name, heading]) => {
    const ours = [],
      theirs = [];
    let worstSeed = 0;
    for (const seed of seeds) {
      const sc = realistic130km({ seed, heading, controlsOffLine: false });
      const a = errorSums(mapOf(fitModel("flightpath", sc.controls)), sc.targets, sc.truth);
      const b = errorSums(mapOf(ling1978Best(sc.controls)), sc.targets, sc.truth);
      ours.push(a);
      theirs.push(b);
      worstSeed = Math.max(worstSeed, Math.sqrt(a.ss / b.ss));
    }
    const flightpath = rmsOf(ours),
      ling1978 = rmsOf(theirs);
    return { heading: name, flightpath, ling1978, ratio: flightpath / ling1978, worstSeed };
  });
}

/** The wandering flight over the seeds (exact controls, so picked and exact targets are one). */
export interface WanderingFigures {
  /** The largest error over every seed's targets. */
  readonly flightpathMax: number;
  readonly ling1978Max: number;
  /** flightpathMax / ling1978Max. */
  readonly ratio: number;
  /** Per seed, flightpath's max error over ling1978's: the median, the largest and where, and how many exceed 0.7. */
  readonly medianSeedRatio: number;
  readonly worstSeedRatio: number;
  readonly worstSeed: number;
  readonly seedsAbove: number;
  readonly seeds: number;
}

export function wanderingFigures(seeds: readonly number[], threshold = 0.7): WanderingFigures {
  let flightpathMax = 0,
    ling1978Max = 0;
  const ratios: [number, number][] = [];
  for (const seed of seeds) {
    const sc = wandering7({ seed });
    const a = errorSums(mapOf(fitModel("flightpath", sc.controls)), sc.targets, sc.truth).max;
    const b = errorSums(mapOf(ling1978Best(sc.controls)), sc.targets, sc.truth).max;
    flightpathMax = Math.max(flightpathMax, a);
    ling1978Max = Math.max(ling1978Max, b);
    ratios.push([a / b, seed]);
  }
  ratios.sort((p, q) => p[0] - q[0]);
  const h = ratios.length >> 1;
  const worst = ratios[ratios.length - 1]!;
  return {
    flightpathMax,
    ling1978Max,
    ratio: flightpathMax / ling1978Max,
    medianSeedRatio: ratios.length % 2 ? ratios[h]![0] : 0.5 * (ratios[h - 1]![0] + ratios[h]![0]),
    worstSeedRatio: worst[0],
    worstSeed: worst[1],
    seedsAbove: ratios.filter(([r]) => r > threshold).length,
    seeds: ratios.length,
  };
}

/** flightpath's RMS error over ling1978's on a set of strips: pooled, and the spread of the per-strip ratio. */
export interface RatioFigures {
  readonly strips: number;
  /** Pooled RMS over every strip's targets (km). */
  readonly flightpath: number;
  readonly ling1978: number;
  /** flightpath / ling1978, pooled. */
  readonly ratio: number;
  /** Per strip: the mean ratio, its 95th percentile (nearest rank), the largest and its seed. */
  readonly mean: number;
  readonly p95: number;
  readonly worst: number;
  readonly worstSeed: number;
}

/** Pooled and per-strip ratios of `ours` to `theirs`, the error sums of each strip. */
function ratioFigures(ours: ErrorSum[], theirs: ErrorSum[], seeds: readonly number[]): RatioFigures {
  const per = ours.map((a, i) => [Math.sqrt(a.ss / theirs[i]!.ss), seeds[i]!] as const).sort((p, q) => p[0] - q[0]);
  const flightpath = rmsOf(ours),
    ling1978 = rmsOf(theirs);
  const worst = per[per.length - 1]!;
  return {
    strips: per.length,
    flightpath,
    ling1978,
    ratio: flightpath / ling1978,
    mean: per.reduce((s, p) => s + p[0], 0) / per.length,
    p95: per[Math.ceil(0.95 * per.length) - 1]![0],
    worst: worst[0],
    worstSeed: worst[1],
  };
}

type ErrorSum = ReturnType<typeof errorSums>;

/** Controls all on the line (nearLine130km), each variant over the same seeds. */
export interface NearLineFigures {
  readonly still: RatioFigures;
  readonly wind: RatioFigures;
  /** Still air, the controls' t set to exactly 0: their true t, which ling1978 takes (their mean) and flightpath cannot know. */
  readonly exactLine: RatioFigures;
  /**
   * In the wind, the exact track with the beam square to it over ling1978: the path known, the crab
   * not, which controls on the line cannot show. No model fed only these controls does better.
   */
  readonly windTrack: RatioFigures;
}

/** The exact track of a flight with the beam square to it: a model that knows the path but not the crab. */
const trackOf =
  (sc: Scenario): MapFn =>
  (S, t) => {
    const f = sc.flight;
    const T = f.timeAt(Math.min(Math.max(S, f.sRange[0]), f.sRange[1]));
    const p = f.positionAt(T),
      v = f.groundVelocityAt(T),
      g = Math.hypot(v.X, v.Y);
    return { X: p.X - (t * v.Y) / g, Y: p.Y + (t * v.X) / g };
  };

/** flightpath (or the exact track) over ling1978 on the near-line strips, one condition. */
export function nearLineRatios(
  seeds: readonly number[],
  condition: { wind: boolean; exactLine: boolean; track?: boolean },
): RatioFigures {
  const a: ErrorSum[] = [],
    b: ErrorSum[] = [];
  seeds.forEach((seed, i) => {
    const { wind, exactLine } = condition;
    const sc = nearLine130km({ seed, heading: HEADINGS[i % HEADINGS.length]![1], wind, exactLine });
    const ours = condition.track ? trackOf(sc) : mapOf(fitModel("flightpath", sc.controls));
    a.push(errorSums(ours, sc.targets, sc.truth));
    b.push(errorSums(mapOf(ling1978Best(sc.controls)), sc.targets, sc.truth));
  });
  return ratioFigures(a, b, seeds);
}

export function nearLineFigures(seeds: readonly number[]): NearLineFigures {
  return {
    still: nearLineRatios(seeds, { wind: false, exactLine: false }),
    wind: nearLineRatios(seeds, { wind: true, exactLine: false }),
    exactLine: nearLineRatios(seeds, { wind: false, exactLine: true }),
    windTrack: nearLineRatios(seeds, { wind: true, exactLine: false, track: true }),
  };
}

/** In the wind, what the crab alone costs on the near-line strips: flightpath given a crab, each of CRAB_GIVEN and the flight's own. */
export interface CrabFigures {
  /** The crabs given (deg), then NaN for the flight's own at mid-strip. */
  readonly crabDeg: readonly number[];
  /** RMS distance (km) from each control to where the fit puts it, pooled, per crab given. */
  readonly controls: readonly number[];
  /** RMS error at the targets (km), pooled, per crab given; and ling1978's. */
  readonly targets: readonly number[];
  readonly ling1978: number;
  /**
   * The default model as a person runs it with the crab from the flight's log (the page's "crab from
   * the log", `--crab`; everything else its own): RMS error at the targets (km), pooled, given the
   * flight's own crab at mid-strip and that crab 1 degree off.
   */
  readonly logged: { readonly own: number; readonly offByOne: number };
}

/** The crabs (deg) given to flightpath in crabFigures: none, and a steady wind's up to about twice NEAR_LINE_WIND_KMS's. */
export const CRAB_GIVEN = [-6, -3, 0, 3, 6] as const;

/**
 * flightpath on the near-line strips in the wind, the arc path with k = 1 and the crab given: the
 * controls fit equally well whatever the crab (they lie on the line, where the beam's angle does not
 * move them), while the targets at range do not. With the flight's own crab it shows what the crab costs.
 */
export function crabFigures(seeds: readonly number[]): CrabFigures {
  const n = CRAB_GIVEN.length + 1;
  const ctl = new Float64Array(n),
    tgt = new Float64Array(n);
  let ling = 0,
    nc = 0,
    nt = 0,
    logOwn = 0,
    logOff = 0;
  seeds.forEach((seed, i) => {
    const sc = nearLine130km({ seed, heading: HEADINGS[i % HEADINGS.length]![1], wind: true });
    const f = sc.flight;
    const own = f.crabAt(f.timeAt(0.5 * (sc.meta.sRange[0] + sc.meta.sRange[1])));
    const logged = (crab: number) =>
      errorSums(mapOf(fitModel("flightpath", sc.controls, { crab })), sc.targets, sc.truth).ss;
    logOwn += logged(own);
    logOff += logged(own + Math.PI / 180);
    [...CRAB_GIVEN.map((d) => (d * Math.PI) / 180), own].forEach((crab, k) => {
      const fit = fitFlightpath(sc.controls, { k: 1, crab, path: "arc", skipLeaveOneOut: true });
      const c = errorSums(mapOf(fit), sc.controls, sc.controls);
      ctl[k]! += c.ss;
      tgt[k]! += errorSums(mapOf(fit), sc.targets, sc.truth).ss;
    });
    ling += errorSums(mapOf(ling1978Best(sc.controls)), sc.targets, sc.truth).ss;
    nc += sc.controls.length;
    nt += sc.targets.length;
  });
  return {
    crabDeg: [...CRAB_GIVEN, NaN],
    controls: Array.from(ctl, (s) => Math.sqrt(s / nc)),
    targets: Array.from(tgt, (s) => Math.sqrt(s / nt)),
    ling1978: Math.sqrt(ling / nt),
    logged: { own: Math.sqrt(logOwn / nt), offByOne: Math.sqrt(logOff / nt) },
  };
}
