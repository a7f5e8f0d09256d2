/**
 * Warnings the models share, each with a kind the front ends can act on: an estimate too loose
 * to use, a control whose leave-one-out error stands far above the rest, a k that does not
 * match the units the controls are in. Pure: numbers in, sentences out.
 */
import type { Control, Interpolation } from "./types";

/**
 * A crab angle's standard deviation above this (degrees) means it is not known: tan 2° moves a
 * target 3.5% of its range along track, about 0.9 km at 25 km, four times the 5 + 4 strip's error.
 */
export const CRAB_SD_BOUND_DEG = 2;
/** k's standard deviation above this fraction of k means it is not known: far targets move by as much of their range. */
export const K_SD_BOUND = 0.05;
/**
 * An inner control's leave-one-out error this many times the RMS of the other controls' is far
 * above the rest. Against the RMS (end controls included), not the median: on exact wandering
 * paths inner leave-one-out errors span 0.001-0.6 km, and a bend one control holds is no fault.
 * Measured (docs/cautions.md): no alarm on 20 clean 5 + 4 strips nor 20 wandering ones; 14 of 20
 * strips with one inner control moved 5 km named it.
 */
export const LOO_FAR = 3;
/** Fewer other controls than this say too little to compare with. */
const LOO_MIN_OTHERS = 3;
/** Leave-one-out errors below this fraction of the controls' extent matter to nobody, whatever their ratio. */
const LOO_FLOOR = 1e-3;
/** k this many times off the controls' own map-per-strip scale (or below its inverse) is a unit mismatch, not the film's. */
export const SCALE_MISMATCH = 4;
/** Above this many controls the scale is taken over neighbours in S only (all pairs cost n²). */
const SCALE_ALL_PAIRS_MAX = 200;

/**
 * The controls fit the map with their t reversed (a similarity of (S, -t)) to this fraction of the
 * residual sum of squares of (S, t) or less: the film reads mirrored. Measured (docs/cautions.md):
 * correct films 1.22 at least over nine families with controls off the line, mirrored ones 0.35
 * at most but for a U-turn's (0.82) and a turn's with controls at 0.3 of the swath (0.63).
 */
export const MIRRORED_RSS = 0.5;
/** Controls whose t spans less than this fraction of their S range show no side (flightpath's ESTIMATE_T_SPREAD too). */
const MIRROR_T_SPREAD = 0.05;

/** What a caution is about, for a front end to say what to do about it with its own controls. */
export type CautionKind =
  | "not-constrained"
  | "loose-k"
  | "loose-crab"
  | "far-leave-one-out"
  | "scale-mismatch"
  | "fixed-contradicts"
  | "mirrored"
  | "zero-residuals";

/** A warning: its kind, its sentence, and the control it names, if one. */
export interface Caution {
  readonly kind: CautionKind;
  readonly text: string;
  readonly id?: string;
  /** What of k and the crab the caution is about, where they were given: "fixed-contradicts", those the controls contradict; "not-constrained", the crab held as given. */
  readonly given?: readonly ("k" | "crab")[];
}

/**
 * The residuals of a fit that passes through every control by construction (Diagnostics.interpolates):
 * zero, however far off a control is, so they say nothing of its accuracy; the leave-one-out
 * errors do, and at the model's fewest controls there are none until a control is added. For the
 * front ends that show residuals (the page's controls table), not the command line, which shows none.
 */
export function zeroResiduals(how: Interpolation): Caution {
  const why =
    how === "fewest"
      ? "with the fewest controls it takes, the model has as many free parameters as they have coordinates"
      : "the fit has as many free parameters as the controls have coordinates";
  const tell =
    how === "fewest"
      ? "add a control: then each can be left out, and the leave-one-out errors (each control against a fit without it) tell it"
      : "the leave-one-out errors (each control against a fit without it) tell it";
  return {
    kind: "zero-residuals",
    text: `the residuals are zero by construction: ${why} and passes through every one, however far off one is, so zero residuals say nothing of the fit's accuracy; ${tell}`,
  };
}

/** x to `digits` significant figures, without an exponent or trailing zeros ("0.00042", "28", "3500"). */
export function sig(x: number, digits = 2): string {
  if (!Number.isFinite(x)) return String(x);
  if (x === 0) return "0";
  const places = Math.max(0, digits - 1 - Math.floor(Math.log10(Math.abs(x))));
  const text =
    places > 0 ? trimZeros(x.toFixed(Math.min(places, 20))) : Math.round(Number(x.toPrecision(digits))).toString();
  return text === "-0" ? "0" : text;
}

/** x to three significant figures of `span` (the range it is read in): t = -16.0123 in a 32 wide range, "-16". */
export function toSpan(x: number, span: number, figures = 3): string {
  if (!(span > 0)) return sig(x, figures + 1);
  const places = Math.max(0, figures - 1 - Math.floor(Math.log10(span)));
  const text = trimZeros(x.toFixed(Math.min(places, 20)));
  return text === "-0" ? "0" : text;
}

/** "0.0400" -> "0.04", "2.50" -> "2.5", "3.0" -> "3". */
const trimZeros = (s: string) => (s.includes(".") ? s.replace(/0+$/, "").replace(/\.$/, "") : s);

/**
 * A value with its standard deviation, the value rounded to the sd's two significant figures
 * ("3 ± 63", "0.998 ± 0.022"); the value alone to 4 figures when the sd is not known.
 */
export function withSd(value: number, sd: number | undefined, unit = ""): string {
  if (sd === undefined || !Number.isFinite(sd) || sd <= 0) return `${sig(value, 4)}${unit}`;
  const places = Math.min(20, Math.max(0, 1 - Math.floor(Math.log10(sd))));
  const v = value.toFixed(places);
  return `${Number(v) === 0 ? v.replace("-", "") : v}${unit} ± ${sd.toFixed(places)}${unit}`;
}

/** The estimates' spread as a fit reports it. */
export interface Spread {
  readonly k: number;
  readonly kSd: number;
  readonly kEstimated: boolean;
  readonly crabDegrees: number;
  readonly crabSdDegrees: number;
  readonly crabEstimated: boolean;
}

/** k or the crab estimated with a standard deviation beyond its bound: the controls do not constrain it. */
export function looseEstimates(s: Spread): Caution[] {
  const out: Caution[] = [];
  if (s.crabEstimated && s.crabSdDegrees > CRAB_SD_BOUND_DEG) {
    out.push({
      kind: "loose-crab",
      text: `the crab angle is not constrained by these controls: ${withSd(s.crabDegrees, s.crabSdDegrees, "°")}, and an uncertainty above ${CRAB_SD_BOUND_DEG}° moves far-range targets along track by more than ${sig(100 * Math.tan((CRAB_SD_BOUND_DEG * Math.PI) / 180))}% of their range; add controls far off the flight line, on both sides of it and spread along the strip`,
    });
  }
  if (s.kEstimated && s.kSd > K_SD_BOUND * s.k) {
    out.push({
      kind: "loose-k",
      text: `k is not constrained by these controls: ${withSd(s.k, s.kSd)}, more than ${100 * K_SD_BOUND}% uncertain, which moves far-range targets across track by as much of their range; add controls far off the flight line, or measure k`,
    });
  }
  return out;
}

/** The range of some numbers, largest less smallest. */
const span = (xs: readonly number[]) => Math.max(...xs) - Math.min(...xs);

const median = (v: number[]) => {
  const s = [...v].sort((a, b) => a - b),
    h = s.length >> 1;
  return s.length % 2 ? s[h]! : (s[h - 1]! + s[h]!) / 2;
};

/**
 * The inner control whose leave-one-out error (`loo`, per control in `controls`' order, NaN where
 * none) stands farthest above the RMS of the other enabled controls', where it is LOO_FAR times
 * it. The first and last control in S are not judged: their leave-one-out extrapolates (the
 * controls table marks it so), and on a curving path it runs 10-40 times the inner ones'.
 */
export function farLeaveOneOut(controls: readonly Control[], loo: ArrayLike<number>): Caution | undefined {
  const on = controls.flatMap((c, i) => (c.enabled !== false && Number.isFinite(loo[i]) ? [{ c, e: loo[i]! }] : []));
  if (on.length < LOO_MIN_OTHERS + 1) return undefined;
  const lo = Math.min(...on.map((p) => p.c.S)),
    hi = Math.max(...on.map((p) => p.c.S));
  const extent = Math.max(span(on.map((p) => p.c.X)), span(on.map((p) => p.c.Y)));
  const total = on.reduce((sum, p) => sum + p.e * p.e, 0);
  let worst: { c: Control; e: number; ratio: number; rms: number } | undefined;
  for (const p of on) {
    if (p.c.S === lo || p.c.S === hi || !(p.e > LOO_FLOOR * extent)) continue;
    const rms = Math.sqrt(Math.max(0, total - p.e * p.e) / (on.length - 1));
    const ratio = p.e / rms;
    if (ratio >= LOO_FAR && (!worst || ratio > worst.ratio)) worst = { ...p, ratio, rms };
  }
  if (!worst) return undefined;
  const { c, e, ratio, rms } = worst;
  return {
    kind: "far-leave-one-out",
    id: c.id,
    text:
      `control ${c.id}'s leave-one-out error (${sig(e)} map units) is ${sig(ratio)} times the other controls' (RMS ${sig(rms)}): ` +
      "the path near it rests on it alone, and the targets near it carry that error; check its strip and map positions, or add a control near it",
  };
}

/** Map distance over strip distance between enabled controls: the controls' own map units per strip unit (median). */
export function controlScale(controls: readonly Control[]): number {
  const on = controls.filter((c) => c.enabled !== false).sort((a, b) => a.S - b.S);
  const ratios: number[] = [];
  const add = (a: Control, b: Control) => {
    const strip = Math.hypot(b.S - a.S, b.t - a.t);
    if (strip > 0) ratios.push(Math.hypot(b.X - a.X, b.Y - a.Y) / strip);
  };
  if (on.length > SCALE_ALL_PAIRS_MAX) for (let i = 1; i < on.length; i++) add(on[i - 1]!, on[i]!);
  else for (let i = 0; i < on.length; i++) for (let j = i + 1; j < on.length; j++) add(on[i]!, on[j]!);
  return ratios.length ? median(ratios) : NaN;
}

/**
 * k assumed (not estimated, not given) while the controls run at a map-per-strip scale
 * SCALE_MISMATCH times away from it: the strip's units are not the map's (a strip in pixels
 * against a map in km), and every target off the control line lands that far out of place.
 */
export function scaleMismatch(controls: readonly Control[], k: number): Caution | undefined {
  const scale = controlScale(controls);
  if (!(scale > 0) || !(k > 0)) return undefined;
  const r = k / scale;
  if (r < SCALE_MISMATCH && r > 1 / SCALE_MISMATCH) return undefined;
  return {
    kind: "scale-mismatch",
    text: `k = ${sig(k, 4)} is assumed, but between the controls the map runs ${sig(scale)} map units per strip unit: the strip's units do not match the map's (a strip in pixels against a map in km?), so targets off the control line land ${sig(Math.max(r, 1 / r))} times too far from it or too near; give k (about ${sig(scale)} if the strip's scale across track is the same as along), or put S and t in the map's units`,
  };
}

/** Residual sum of squares of the least-squares similarity taking S + i·side·t to X + i·Y. */
function similarityRss(on: readonly Control[], side: 1 | -1): number {
  const n = on.length;
  let mS = 0,
    mt = 0,
    mX = 0,
    mY = 0;
  for (const c of on) {
    mS += c.S / n;
    mt += (side * c.t) / n;
    mX += c.X / n;
    mY += c.Y / n;
  }
  let zz = 0,
    ww = 0,
    re = 0,
    im = 0;
  for (const c of on) {
    const a = c.S - mS,
      b = side * c.t - mt,
      x = c.X - mX,
      y = c.Y - mY;
    zz += a * a + b * b;
    ww += x * x + y * y;
    // conj(z) w, summed: the similarity's factor is this over zz.
    re += a * x + b * y;
    im += a * y - b * x;
  }
  return zz > 0 ? Math.max(0, ww - (re * re + im * im) / zz) : ww;
}

/**
 * The film read mirrored: the enabled controls' t spreads across the line (MIRROR_T_SPREAD of their S range) and
 * they fit a similarity far better with t reversed (MIRRORED_RSS), or the fit's own crab (`crabRadians`, where it
 * has one angle) turned past a right angle, which puts the beam on the other side of the track. Every target off
 * the line then lands on the wrong side of the path, or the path bends to make up for it.
 */
export function mirroredFilm(controls: readonly Control[], crabRadians?: number): Caution | undefined {
  const on = controls.filter((c) => c.enabled !== false);
  if (on.length < 3) return undefined;
  if (!(span(on.map((c) => c.t)) >= MIRROR_T_SPREAD * span(on.map((c) => c.S)))) return undefined;
  const direct = similarityRss(on, 1),
    reversed = similarityRss(on, -1);
  const byFit = reversed <= MIRRORED_RSS * direct;
  const byCrab = crabRadians !== undefined && Math.abs(crabRadians) > Math.PI / 2;
  if (!byFit && !byCrab) return undefined;
  const why = byFit
    ? `the controls off the flight line fit the map ${sig(Math.sqrt(direct / Math.max(reversed, Number.MIN_VALUE)))} times better with their t reversed`
    : `the fit's crab angle is ${sig((crabRadians! * 180) / Math.PI, 3)}°, which turns the beam to the other side of the track`;
  return {
    kind: "mirrored",
    text: `the film looks mirrored: ${why}, so targets off the line are put on the wrong side of the path, or the path bends to make up for it; flip the film's mirroring (t then runs the other way)`,
  };
}
