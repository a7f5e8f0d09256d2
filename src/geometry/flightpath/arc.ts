import { arcFrame, type ArcFrame, frameBeam, frameData, frameS, frameXY, mapFit } from "./arc-frame";
import { type ArcFit, refineArcLength } from "./arc-refine";
import { arcSetup } from "./arc-setup";
import { mean, segmentIndex } from "../controls";
import { runoutLength, splineAt, splineSecondDerivatives } from "../spline";

/**
 * Heading knots per interval between the knots of the spline path. The roughness penalty is the
 * prior; the knots only discretise it, and too few of them stiffen it where the controls are far
 * apart. Measured (development seeds 9001-9030, exact targets), 2 / 3 / 4 per interval: realistic
 * 5 + 4 strip RMS 0.230 / 0.227 / 0.226 km; wandering 7, worst per-seed max ratio to ling1978
 * 0.73 / 0.67 / 0.69; U-turn max 0.85 / 0.75 / 0.80 km. Each knot costs a parameter in every
 * Gauss-Newton step of every fit and refit: 3.
 */
export const ARC_KNOT_SUBDIVISION = 3;
/**
 * ... but 2 with a crab linear in S: the off-line controls see the beam's angle, heading less crab,
 * and a crab slope trades against a heading trend the more knots the heading has. Measured on the
 * exact drifting-crab flight of the tests (crab 1 -> 6 deg): max error 0.07 km at 2 (auto keeps the
 * spline there, its leave-one-out error clearly smaller); at 3 the arc's leave-one-out drops enough
 * for auto to take it, and it errs 0.21 km.
 */
export const ARC_KNOT_SUBDIVISION_LINEAR_CRAB = 2;
/**
 * ... and at most this many heading knots in all, the subdivision falling (to 1, a knot at each
 * control) where the controls are many: each fit's Gauss-Newton steps cost the knots' count cubed
 * and the controls' count, and a knot at every control of every interval put 30 controls at 3.3 s
 * with leave-one-out (88 heading knots; 0.26 s when only the line controls carried knots; 0.35 s
 * now). Strips of up to 14 controls keep the full subdivision; the turn in wind's 17 (docs/accuracy.md)
 * take 2 a control interval, and err a little less (exact, max 0.31 -> 0.29 km).
 */
export const ARC_MAX_HEADING_KNOTS = 40;
/**
 * Roughness weights on the heading tried by restricted likelihood: per unit knot spacing, the
 * misfit in units of the strip's length. Measured on the realistic 5 + 4 strip (seeds 2001-2030,
 * exact targets): 0.217 km RMS chosen from this grid (often its top, 0.1: the wander between
 * controls is not resolved, and a stiff heading does best); 0.218 with the grid run on to 10;
 * GCV chose badly (1.5 km). Below 1e-8 the fit's flat valleys make it depend on round-off.
 */
export const ARC_SMOOTHING_GRID = Array.from({ length: 15 }, (_, i) => 10 ** (-8 + i / 2));
/**
 * ... but none stiffer than this where k and the crab are both held (given, or assumed) and the
 * controls all lie near the line: there only the path moves the controls, the likelihood is flat
 * toward the stiff end and ran to it, assuming away the heading's wander between the controls,
 * which targets at range feel. Where controls lie off the line they see the heading, and the bound
 * cost (docs/flightpath-choices.md).
 */
export const ARC_HELD_OFFSETS_MAX_SMOOTHING = 1e-2;
/**
 * ... and where there the controls show picking noise (showsNoise), that weight alone: restricted
 * likelihood's light end is flat with 5-9 noisy controls, and its choice there erred up to 2 x
 * ling1978 at the targets. Exact controls keep the grid (docs/flightpath-choices.md, "Noise").
 * Along-track residuals under this fraction of the path's length are no picking noise (12 m on a
 * 120 km strip; near-line strips with 0.05-0.1 km noise show 3.4e-4 and more, exact ones 2.1e-4 at most) ...
 */
const NOISE_ALONG = 1e-4;
/** ... measured at this weight (on the grid) ... */
const NOISE_PROBE = 1e-4;
/** ... and kept to this fraction of their size at the bound (noise 0.93-1.02, a sharp turn's misfit 0.26-0.4). */
const NOISE_KEPT = 0.8;

/** The spline path a refinement starts from, and what the refinement may change. */
export interface ArcSeed {
  readonly knots: Float64Array;
  readonly px: Float64Array;
  readonly py: Float64Array;
  readonly k: number;
  readonly crab: number;
  readonly freeK: boolean;
  readonly freeCrab: boolean;
  /** The spline path's linear crab, where it has one: its b slope per unit S about ref. */
  readonly linear?: { readonly ref: number; readonly slope: number } | undefined;
  /** Whether every control lies near the line (their t spread under ESTIMATE_T_SPREAD of the S span). */
  readonly nearLine: boolean;
  /** The spline path's steady wind (a fraction of the airspeed, map axes), where it has one: the crab then turns with the track. */
  readonly wind?: { readonly wx: number; readonly wy: number } | undefined;
  /** Whether the film scale may drift along the strip (ArcStart's drift, from 0): FlightpathOptions' arcDrift. */
  readonly drift?: boolean;
  readonly S: Float64Array;
  readonly t: Float64Array;
  readonly X: Float64Array;
  readonly Y: Float64Array;
}

/** An arc fit with the roughness weight and knot subdivision it was made with. */
export type ArcPath = ArcFit & {
  readonly smoothing: number;
  readonly subdivision: number;
  /** The weight the controls' t were drawn to their mean with (lineWeightOf), 1 where they were not. */
  readonly lineWeight: number;
  /** The picking noise (σ², in t's units squared) they were drawn against, where they were (lineNoiseOf). */
  readonly lineNoise: number | undefined;
};

/**
 * The arc-length path seeded from a spline path: heading knots at the spline's knots and between
 * them, headings, start point and speed read off the spline; the heading's roughness weight
 * `smoothing` as given, else chosen by restricted likelihood. Undefined when it does not converge.
 * Fitted in the path's own frame (see ArcFrame), so that it is the same at any heading, position
 * and scale, and returned in map terms.
 */
export function arcFromSpline(
  seed: ArcSeed,
  smoothing?: number,
  subdivision?: number,
  lineNoise?: number,
): ArcPath | undefined {
  const frame = arcFrame(seed.knots, seed.px, seed.py, seed.X, seed.Y),
    t2 = frame.sUnit * frame.sUnit;
  const fit = arcInFrame(frameSeed(frame, seed), smoothing, subdivision, lineNoise && lineNoise / t2);
  return fit && { ...mapFit(frame, fit), lineNoise: fit.lineNoise && fit.lineNoise * t2 };
}

/** The seed in the frame: knots, path and controls moved, κ and the linear crab's slope rescaled. */
function frameSeed(f: ArcFrame, seed: ArcSeed): ArcSeed {
  const m = seed.knots.length;
  const px = new Float64Array(m),
    py = new Float64Array(m);
  for (let j = 0; j < m; j++) [px[j], py[j]] = frameXY(f, seed.px[j]!, seed.py[j]!);
  const data = frameData(f, seed);
  return {
    ...seed,
    ...data,
    knots: seed.knots.map((s) => frameS(f, s)),
    px,
    py,
    k: frameBeam(f, seed.k),
    // b per unit S: a beam length per unit t (frameBeam), per unit S (sUnit).
    linear: seed.linear && { ref: frameS(f, seed.linear.ref), slope: frameBeam(f, seed.linear.slope) * f.sUnit },
    // A ratio of speeds: only turned.
    wind: seed.wind && {
      wx: f.cos * seed.wind.wx + f.sin * seed.wind.wy,
      wy: -f.sin * seed.wind.wx + f.cos * seed.wind.wy,
    },
  };
}

/**
 * The arc path's parameters its roughness leaves free: the heading's line in S (the roughness
 * matrix's null space, 2), the start point and the speed (3), and the offsets it estimates.
 */
export function arcUnpenalised(seed: Pick<ArcSeed, "freeK" | "freeCrab" | "wind" | "linear" | "drift">): number {
  const offsets =
    (seed.freeK ? 1 : 0) + (seed.wind ? 2 : seed.freeCrab ? 1 : 0) + (seed.linear ? 1 : 0) + (seed.drift ? 1 : 0);
  return 5 + offsets;
}

/** arcFromSpline in the frame. */
function arcInFrame(seed: ArcSeed, smoothing?: number, subdivision?: number, lineNoise?: number): ArcPath | undefined {
  const { knots, px, py } = seed;
  const m = knots.length;
  const hk: number[] = [];
  const sub =
    subdivision ??
    Math.max(
      1,
      Math.min(
        seed.linear ? ARC_KNOT_SUBDIVISION_LINEAR_CRAB : ARC_KNOT_SUBDIVISION,
        Math.floor(ARC_MAX_HEADING_KNOTS / (m - 1)),
      ),
    );
  for (let j = 0; j < m - 1; j++) {
    for (let i = 0; i < sub; i++) hk.push(knots[j]! + ((knots[j + 1]! - knots[j]!) * i) / sub);
  }
  hk.push(knots[m - 1]!);
  const gx = splineSecondDerivatives(knots, px),
    gy = splineSecondDerivatives(knots, py);

  const out = new Float64Array(2);
  const theta = new Float64Array(hk.length);
  let speed = 0;
  hk.forEach((s, i) => {
    const j = Math.min(segmentIndex(knots, s), m - 2);
    splineAt(knots, px, gx, j, s, out, 0);
    const vx = out[1]!;
    splineAt(knots, py, gy, j, s, out, 0);
    let th = Math.atan2(out[1]!, vx);
    // Unwrapped, so a U-turn's heading runs on through ±π.
    if (i > 0) th += 2 * Math.PI * Math.round((theta[i - 1]! - th) / (2 * Math.PI));
    theta[i] = th;
    speed += Math.hypot(vx, out[1]!) / hk.length;
  });
  // The roughness weight in map units: the dimensionless grid times the strip's length squared.
  const length2 = (speed * (knots[m - 1]! - knots[0]!)) ** 2;
  const data = { S: seed.S, t: seed.t, X: seed.X, Y: seed.Y },
    hkArr = Float64Array.from(hk);
  // The heading's run-outs beyond the end knots, as long as the spline path's (spline.ts).
  const d = runoutLength(knots);
  const setup = arcSetup(data, hkArr, [d, d]);
  /** A refinement at weight mu, from the spline's path or from a neighbouring weight's solution. */
  const run = (mu: number, from?: ArcFit, d = data) =>
    refineArcLength(
      d,
      {
        knots: hkArr,
        theta: from?.theta ?? theta,
        P0: from?.P0 ?? [px[0]!, py[0]!],
        lambda: from?.lambda ?? speed,
        kappa: from?.kappa ?? seed.k,
        crab: from?.crab ?? seed.crab,
        freeKappa: seed.freeK,
        freeCrab: seed.freeCrab,
        smoothing: mu * length2,
        ...(seed.linear
          ? { linear: { ref: seed.linear.ref, slope: from?.slope ?? seed.linear.slope * setup.half } }
          : {}),
        ...(seed.wind ? { wind: from?.wind ?? seed.wind } : {}),
        ...(seed.drift ? { drift: from?.drift ?? 0 } : {}),
      },
      setup,
    );
  if (smoothing !== undefined) {
    // The full fit's noise, and this fit's own t: a control moved across the track keeps its offset.
    const { w, t } = drawnToMean(data.t, lineNoise);
    return withSmoothing(physical(run(smoothing, undefined, { ...data, t })), smoothing, sub, w, lineNoise);
  }
  // Restricted (marginal) likelihood with the noise variance profiled out (Wood 2011):
  // (N - p0) log(rss + μ θᵀKθ) + log det(JᵀJ + μK) - rank(K) log μ, p0 the unpenalised count.
  const n = seed.S.length,
    rank = hk.length - 2;
  const p0 = arcUnpenalised(seed);
  let best: ArcPath | undefined,
    bestScore = Infinity,
    prev: ArcFit | undefined;
  // From the stiffest weight down, each fit started from the last: neighbouring weights' solutions
  // are close, so each takes a few steps instead of a dozen from the spline.
  const bounded = seed.nearLine && !(seed.freeK || seed.freeCrab || seed.wind);
  const grid = bounded ? ARC_SMOOTHING_GRID.filter((mu) => mu <= ARC_HELD_OFFSETS_MAX_SMOOTHING) : ARC_SMOOTHING_GRID;
  const tried: { mu: number; f: ArcFit; score: number }[] = [];
  let lowest = Infinity;
  for (let g = grid.length - 1; g >= 0; g--) {
    const mu = grid[g]!;
    const f = physical(run(mu, prev) ?? (prev ? run(mu) : undefined));
    if (!f || !Number.isFinite(f.logDet)) continue;
    prev = f;
    const w = mu * length2;
    // θᵀKθ >= 0, but round-off takes it below on a heading in K's null space (a circle): log(< 0) is NaN.
    const score = (2 * n - p0) * Math.log(f.rss + w * Math.max(f.roughness, 0)) + f.logDet - rank * Math.log(w);
    tried.push({ mu, f, score });
    lowest = Math.min(lowest, score);
    // Past the noise probe, a score this far above the lowest ends the descent (lighter weights'
    // fits are the slow ones, ill-conditioned, and never chosen: docs/flightpath-choices.md).
    if (mu <= NOISE_PROBE * (1 + ROUNDING) && score > lowest + SCORE_STOP) break;
  }
  // Where the controls show picking noise, the bound itself: the likelihood cannot tell noise from wander.
  const noisy = bounded && showsNoise(tried, n),
    floor = noisy ? ARC_HELD_OFFSETS_MAX_SMOOTHING : 0;
  for (const x of tried) {
    if (x.mu < floor * (1 - ROUNDING)) continue;
    if (x.score < bestScore) {
      bestScore = x.score;
      best = withSmoothing(x.f, x.mu, sub, 1, undefined);
    }
  }
  // ... and there the picked t, as much noise as offset, drawn to their mean, and the bound fitted again.
  return noisy && best ? onTheLine(best, data.t, (t) => run(best.smoothing, best, { ...data, t })) : best;
}

/** The bound's fit again with the controls' t drawn to their mean (lineWeightOf), where they are; else as it was. */
function onTheLine(best: ArcPath, t: Float64Array, refit: (t: Float64Array) => ArcFit | undefined): ArcPath {
  const noise = lineNoiseOf(best.alongRss, t.length, best.kappa),
    { w, t: drawn } = drawnToMean(t, noise);
  const again = w < 1 ? physical(refit(drawn)) : undefined;
  return again ? withSmoothing(again, best.smoothing, best.subdivision, w, noise)! : best;
}

/**
 * The picking noise in t's units, σ²: the along-track residuals' mean square (the part the heading
 * barely moves; n - 2 degrees of freedom for the along-track position and speed), on the ground,
 * over κ², the ground per unit t. Its t spread is thus judged by what it moves on the ground, as
 * the map's noise and the strip's alike (on the sim's strips and Chukchi's, S and t have one scale).
 */
function lineNoiseOf(alongRss: number, n: number, kappa: number): number | undefined {
  const sigma2 = n > 2 && kappa !== 0 ? alongRss / (n - 2) / (kappa * kappa) : NaN;
  return sigma2 > 0 ? sigma2 : undefined;
}

/**
 * How far the controls' t keep from their mean where they all lie near the line and show picking
 * noise (an empirical Bayes weight, as James and Stein's): W = τ² / (τ² + σ²), τ² = max(0, s² - σ²),
 * s² the t's sample variance and σ² the noise (lineNoiseOf). A spread no larger than the noise
 * gives W = 0: every control at the controls' mean t, as ling1978 takes them on one line; a control
 * truly off the line by many σ keeps nearly all of its offset.
 * Near-line strips of seeds 1-200 in still air, flightpath over ling1978, pooled / 95th percentile /
 * largest: 0.892 / 1.14 / 1.31 with the picked t, 0.860 / 1.05 / 1.15 with this (docs/flightpath-choices.md).
 */
function lineWeightOf(t: Float64Array, sigma2: number): number {
  const n = t.length;
  if (n < 3 || !(sigma2 > 0)) return 1;
  const m = mean(t);
  let s2 = 0;
  for (const v of t) s2 += (v - m) ** 2 / (n - 1);
  const tau2 = Math.max(0, s2 - sigma2);
  return tau2 / (tau2 + sigma2);
}

/** The t drawn to their mean against the noise σ² (lineWeightOf), each keeping the fraction w of its offset; as they are without it. */
function drawnToMean(t: Float64Array, sigma2: number | undefined): { w: number; t: Float64Array } {
  const w = sigma2 === undefined ? 1 : lineWeightOf(t, sigma2);
  if (!(w < 1)) return { w: 1, t };
  const m = mean(t);
  return { w, t: t.map((v) => m + w * (v - m)) };
}

/**
 * How far above the lowest restricted-likelihood score (-2 log likelihood) a weight's may lie before
 * the descent to lighter weights stops: a likelihood ratio of e^5, about 150. Over the accuracy
 * cases the score, once this far above its lowest, never came back below it.
 */
const SCORE_STOP = 10;

/** Grid weights are compared to this relative rounding. */
const ROUNDING = 1e-9;

/**
 * Whether the controls show picking noise where k and the crab are held near the line: the along-track
 * residuals, which the heading barely moves, are at least NOISE_ALONG of the path's length at the
 * weight NOISE_PROBE, and at least NOISE_KEPT of what they are at the bound (a stiff heading's misfit
 * on a sharp turn goes when the heading is freed; noise stays). The fits are in the frame (unit length).
 */
function showsNoise(tried: readonly { mu: number; f: ArcFit }[], n: number): boolean {
  const at = (mu: number) => tried.find((x) => Math.abs(x.mu / mu - 1) < ROUNDING)?.f;
  const bound = at(ARC_HELD_OFFSETS_MAX_SMOOTHING),
    probe = at(NOISE_PROBE);
  if (!bound || !probe) return false;
  const a = Math.sqrt(bound.alongRss / n),
    b = Math.sqrt(probe.alongRss / n);
  return b > NOISE_ALONG && b > NOISE_KEPT * a;
}

/**
 * A steady wind is at most this fraction of the airspeed (a crab of 30 degrees): SLAR aircraft fly
 * at 100 m/s and more. Past it the arc path is refused (the spline path serves), and the spline
 * path's wind gives way to one crab angle (fit.ts): a control dragged 15 km across the Chukchi
 * sample took the arc path's wind, at the full fit's weights, to the airspeed itself (crab +-90
 * degrees, k 0.18), then the spline path's (k 0.56), and the rectified strip folded over itself.
 */
export const WIND_MAX = 0.5;

/** The fit, unless its wind is past WIND_MAX. */
const physical = (f: ArcFit | undefined): ArcFit | undefined =>
  f && (!f.wind || Math.hypot(f.wind.wx, f.wind.wy) <= WIND_MAX) ? f : undefined;

const withSmoothing = (
  f: ArcFit | undefined,
  smoothing: number,
  subdivision: number,
  lineWeight: number,
  lineNoise: number | undefined,
) => f && { ...f, smoothing, subdivision, lineWeight, lineNoise };

/** The arc fit's linear crab as the transform takes it (b slope per unit S about ref), if any. */
export function arcLinear(seed: ArcSeed, fit: ArcFit): { ref: number; slope: number } | undefined {
  return (
    seed.linear && {
      ref: seed.linear.ref,
      slope: fit.slope / (0.5 * (seed.knots[seed.knots.length - 1]! - seed.knots[0]!)),
    }
  );
}
