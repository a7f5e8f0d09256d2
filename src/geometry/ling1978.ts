import { axesNote, SEGMENT_S_SLACK, STRAIGHT_DM } from "./constants";
import { type PreparedControls, mean, prepareControls, segmentIndex } from "./controls";
import { scaleMismatch, toSpan, type Caution } from "./cautions";
import { nodeSlopes } from "./tangents";
import {
  type Control,
  type Diagnostics,
  type FitOptions,
  FitError,
  type MapPoint,
  type StripPoint,
  type Transform,
} from "./types";

/** One quasi-circular (eqs. 2-4) or straight (eqs. 5-6) piece between two control nodes. */
export interface Ling1978Segment {
  readonly from: string;
  readonly to: string;
  readonly straight: boolean;
  /** The paper's Δm for this segment: the straight-line switch compares it with 2e-4. */
  readonly dm: number;
  readonly centre?: readonly [number, number];
  readonly rA?: number;
  readonly rB?: number;
  readonly alphaA: number;
  readonly alphaB: number;
}

/** The details of a ling1978 fit: the control line, the segments, and each node's tangent slope. */
export interface Ling1978Details {
  /** The control line: the mean t of the enabled controls. */
  readonly tLine: number;
  readonly segments: readonly Ling1978Segment[];
  /** How many segments are straight (eqs. 5-6). */
  readonly straightSegments: number;
  /** The tangent slope m (dY/dX on the map) at each control node, in S order. */
  readonly slopes: readonly number[];
  /** The warnings a front end can act on, by kind (see cautions.ts): k against the units. */
  readonly cautions: readonly Caution[];
}

/** What a ling1978 fit says of itself. */
export type Ling1978Diagnostics = Diagnostics<"ling1978", Ling1978Details>;

/** ling1978's options: k, and the straight-line switch (tests force one form or the other). */
export interface Ling1978Options extends FitOptions {
  /** |Δm| below which a segment is straight (eqs. 5-6). Default STRAIGHT_DM, the paper's 2e-4. */
  readonly straightDm?: number;
}

/**
 * A fitted ling1978 path, struct of arrays by segment (the evaluation loop reads numbers, not
 * objects). Segment i runs from node i to node i + 1; a straight one leaves X0..u at 0.
 */
interface Ling1978Path {
  readonly k: number;
  /** The control line: the mean t of the enabled controls (the paper has t = 0 there). */
  readonly tLine: number;
  /** Nodes: the controls sorted by S, with their map positions. */
  readonly S: Float64Array;
  readonly X: Float64Array;
  readonly Y: Float64Array;
  readonly S0: number;
  readonly S1: number;
  /** Number of segments, one less than of nodes. */
  readonly ns: number;
  readonly straight: Uint8Array;
  readonly X0: Float64Array;
  readonly Y0: Float64Array;
  readonly rA: Float64Array;
  readonly rB: Float64Array;
  readonly aA: Float64Array;
  readonly aB: Float64Array;
  readonly u: Float64Array;
}

/** The segments' arrays as fitSegments fills them, and their report. */
type SegmentArrays = Pick<Ling1978Path, "straight" | "X0" | "Y0" | "rA" | "rB" | "aA" | "aB" | "u">;

/** y(x) must be a function along the flight: map X increases strictly from control to control. */
function checkXIncreases(c: PreparedControls): void {
  for (let j = 1; j < c.length; j++) {
    if (!(c.X[j]! > c.X[j - 1]!)) {
      throw new FitError(
        `control ${c.ids[j]}: map X (${c.X[j]}) does not increase from control ${c.ids[j - 1]} (${c.X[j - 1]}); ` +
          "ling1978 needs y(x) to be a function along the flight: use the default model flightpath",
        c.source[j],
      );
    }
  }
}

/** Each segment from the node slopes m: its centre (eq. 2) and radii, or straight (eqs. 5-6). */
function fitSegments(
  c: PreparedControls,
  m: Float64Array,
  straightDm: number,
): { arrays: SegmentArrays; segments: Ling1978Segment[] } {
  const ns = c.length - 1;
  const arrays: SegmentArrays = {
    straight: new Uint8Array(ns),
    X0: new Float64Array(ns),
    Y0: new Float64Array(ns),
    rA: new Float64Array(ns),
    rB: new Float64Array(ns),
    aA: new Float64Array(ns),
    aB: new Float64Array(ns),
    u: new Float64Array(ns),
  };
  const { straight, X0, Y0, rA, rB, aA, aB, u } = arrays;
  const segments: Ling1978Segment[] = [];
  for (let i = 0; i < ns; i++) {
    const xa = c.X[i]!,
      ya = c.Y[i]!,
      xb = c.X[i + 1]!,
      yb = c.Y[i + 1]!;
    const ma = m[i]!,
      mb = m[i + 1]!;
    const dX = xb - xa,
      dY = yb - ya,
      d2 = dX * dX + dY * dY;
    const dm = ((mb - ma) * d2) / ((dX + mb * dY) * (dX + ma * dY));
    aA[i] = Math.atan(ma);
    aB[i] = Math.atan(mb);
    const from = c.ids[i]!,
      to = c.ids[i + 1]!;
    // Near-equal slopes put the centre far away and eq. (4) loses precision: eqs. (5)-(6).
    // Eq. (2): the normals at A and B meet at the centre.
    const x0 = (mb * (ma * ya + xa) - ma * (mb * yb + xb)) / (mb - ma);
    const y0 = (mb * yb + xb - (ma * ya + xa)) / (mb - ma);
    // Equal (or subnormally different) slopes have no usable centre, whatever the switch says.
    if (!(Math.abs(dm) >= straightDm) || !Number.isFinite(x0) || !Number.isFinite(y0)) {
      straight[i] = 1;
      segments.push({ from, to, straight: true, dm, alphaA: aA[i]!, alphaB: aB[i]! });
      continue;
    }
    X0[i] = x0;
    Y0[i] = y0;
    rA[i] = Math.hypot(xa - x0, ya - y0);
    rB[i] = Math.hypot(xb - x0, yb - y0);
    u[i] = aB[i]! > aA[i]! ? 1 : -1;
    segments.push({
      from,
      to,
      straight: false,
      dm,
      centre: [x0, y0],
      rA: rA[i]!,
      rB: rB[i]!,
      alphaA: aA[i]!,
      alphaB: aB[i]!,
    });
  }
  return { arrays, segments };
}

/**
 * Eq. (4) or eqs. (5)-(6) at each (S, t), into (X, Y), flagging S beyond the controls. The hot
 * loop: the path's arrays are read into locals once, not per point.
 */
function mapInto(
  p: Ling1978Path,
  Sa: ArrayLike<number>,
  ta: ArrayLike<number>,
  Xa: Float64Array,
  Ya: Float64Array,
  flags?: Uint8Array,
): void {
  const { S, X: Xn, Y: Yn, straight, X0, Y0, rA, rB, aA, aB, u, k, tLine, S0, S1 } = p;
  for (let q = 0; q < Sa.length; q++) {
    const Sv = Sa[q]!,
      i = segmentIndex(S, Sv);
    const s = (Sv - S[i]!) / (S[i + 1]! - S[i]!);
    const kt = k * (ta[q]! - tLine);
    if (straight[i] === 1) {
      const dX = Xn[i + 1]! - Xn[i]!,
        dY = Yn[i + 1]! - Yn[i]!;
      const v = kt / Math.hypot(dX, dY);
      Xa[q] = Xn[i]! + s * dX - v * dY;
      Ya[q] = Yn[i]! + s * dY + v * dX;
    } else {
      const rs = (1 - s) * rA[i]! + s * rB[i]!;
      const as = (1 - s) * aA[i]! + s * aB[i]!;
      const w = u[i]! * rs - kt;
      Xa[q] = X0[i]! + w * Math.sin(as);
      Ya[q] = Y0[i]! - w * Math.cos(as);
    }
    if (flags) flags[q] = Sv < S0 || Sv > S1 ? 1 : 0;
  }
}

/**
 * Closed-form inverse on segment i: writes s and k(t - t_line) for each admissible reading.
 * Returns the best (s, kt) by the rule: s inside [0, 1] first, then the smallest |kt|.
 */
function invertSegment(p: Ling1978Path, i: number, Xv: number, Yv: number, out: Float64Array): void {
  const Xn = p.X,
    Yn = p.Y;
  if (p.straight[i] === 1) {
    const dX = Xn[i + 1]! - Xn[i]!,
      dY = Yn[i + 1]! - Yn[i]!,
      d2 = dX * dX + dY * dY;
    const px = Xv - Xn[i]!,
      py = Yv - Yn[i]!;
    out[0] = (px * dX + py * dY) / d2;
    out[1] = ((py * dX - px * dY) / d2) * Math.sqrt(d2);
    return;
  }
  const aA = p.aA[i]!,
    rA = p.rA[i]!,
    rB = p.rB[i]!,
    u = p.u[i]!;
  const dx = Xv - p.X0[i]!,
    dy = Yv - p.Y0[i]!;
  const rho = Math.hypot(dx, dy);
  const da = p.aB[i]! - aA;
  let bestS = NaN,
    bestKt = NaN,
    bestScore = Infinity;
  // sigma is the sign of (u r_s - kt): u on the near side of the centre, -u beyond it.
  for (const sigma of [u, -u]) {
    const as = Math.atan2(sigma * dx, -sigma * dy);
    const s = (as - aA) / da;
    const rs = (1 - s) * rA + s * rB;
    const kt = u * rs - sigma * rho;
    const outside = Math.max(0, -s, s - 1);
    const score = outside * 1e6 + Math.abs(kt) / Math.max(rA, rB);
    if (score < bestScore) {
      bestScore = score;
      bestS = s;
      bestKt = kt;
    }
  }
  out[0] = bestS;
  out[1] = bestKt;
}

/** Scratch for one segment's inverse: toImageAt runs to completion, so one buffer serves every path. */
const inv = new Float64Array(2);

/** The strip point of map point (Xv, Yv): the segment whose reading fits best. Returns whether it extrapolates. */
function toImageAt(p: Ling1978Path, Xv: number, Yv: number, out: Float64Array, o: number): boolean {
  const { S, ns } = p;
  let bestI = 0,
    bestS = NaN,
    bestKt = NaN,
    bestOut = Infinity,
    bestAbs = Infinity;
  for (let i = 0; i < ns; i++) {
    invertSegment(p, i, Xv, Yv, inv);
    const s = inv[0]!,
      kt = inv[1]!;
    // End segments extend beyond the controls; interior ones only cover [0, 1].
    const lo = i === 0 ? -Infinity : -SEGMENT_S_SLACK;
    const hi = i === ns - 1 ? Infinity : 1 + SEGMENT_S_SLACK;
    const outside = Math.max(0, lo - s, s - hi);
    const abs = Math.abs(kt);
    if (outside < bestOut || (outside === bestOut && abs < bestAbs)) {
      bestI = i;
      bestS = s;
      bestKt = kt;
      bestOut = outside;
      bestAbs = abs;
    }
  }
  const Sv = S[bestI]! + bestS * (S[bestI + 1]! - S[bestI]!);
  out[o] = Sv;
  out[o + 1] = bestKt / p.k + p.tLine;
  return Sv < p.S0 || Sv > p.S1;
}

/** The published method as a Transform over a fitted path. */
function ling1978Transform(p: Ling1978Path, diagnostics: Ling1978Diagnostics): Transform<Ling1978Diagnostics> {
  const { S0, S1 } = p;
  // One point through the batch loop: (S, t) in, (X, Y) out.
  const one = new Float64Array(2),
    x = new Float64Array(1),
    y = new Float64Array(1),
    back = new Float64Array(2);
  return Object.freeze({
    model: "ling1978",
    range: [S0, S1] as const,
    diagnostics,
    toMap(Sv: number, tv: number): MapPoint {
      one[0] = Sv;
      one[1] = tv;
      mapInto(p, one.subarray(0, 1), one.subarray(1, 2), x, y);
      return { X: x[0]!, Y: y[0]!, extrapolated: Sv < S0 || Sv > S1 };
    },
    toMapInto(Sa: Float64Array, ta: Float64Array, Xa: Float64Array, Ya: Float64Array, flags?: Uint8Array) {
      mapInto(p, Sa, ta, Xa, Ya, flags);
    },
    toImage(Xv: number, Yv: number): StripPoint {
      const extrapolated = toImageAt(p, Xv, Yv, back, 0);
      return { S: back[0]!, t: back[1]!, extrapolated };
    },
    toImageInto(Xa: Float64Array, Ya: Float64Array, Sa: Float64Array, ta: Float64Array, flags?: Uint8Array) {
      for (let q = 0; q < Xa.length; q++) {
        const e = toImageAt(p, Xa[q]!, Ya[q]!, back, 0);
        Sa[q] = back[0]!;
        ta[q] = back[1]!;
        if (flags) flags[q] = e ? 1 : 0;
      }
    },
  });
}

/**
 * What the fit reports: k, the off-line warning, a k assumed against the controls' units, and the
 * segments as the paper describes them.
 */
function ling1978Diagnostics(
  c: PreparedControls,
  p: Ling1978Path,
  segments: readonly Ling1978Segment[],
  m: Float64Array,
  mismatch: Caution | undefined,
): Ling1978Diagnostics {
  const { k, tLine } = p;
  const nStraight = p.straight.reduce((a, b) => a + b, 0);
  const tLo = Math.min(...c.t),
    tHi = Math.max(...c.t);
  const t = (x: number) => toSpan(x, tHi - tLo);
  const offLine =
    tHi > tLo
      ? [
          `controls are not on one line parallel to the flight (t from ${t(tLo)} to ${t(tHi)}); ling1978 uses their mean t = ${t(tLine)}`,
        ]
      : [];
  return Object.freeze({
    model: "ling1978",
    k,
    condition: 1,
    warnings: Object.freeze([...offLine, ...(mismatch ? [mismatch.text] : [])]),
    // Every control a node of the path, on the control line: the path passes through them all.
    ...(tHi === tLo ? { interpolates: c.length === 2 ? ("fewest" as const) : ("every" as const) } : {}),
    notes: Object.freeze([LING1978_AXES]),
    details: Object.freeze({
      tLine,
      segments,
      straightSegments: nStraight,
      slopes: Array.from(m),
      cautions: Object.freeze(mismatch ? [mismatch] : []),
    }),
  });
}

/**
 * Fit the published method of Ling, Rasmussen & Campbell (1978). Controls should lie on one line
 * parallel to the flight (their mean t is taken as the control line); map x must increase
 * strictly along them.
 *
 * @example
 * const f = fitLing1978(controls, { k: 1 });
 * f.toMap(40.7, 3.45); // { X: 55.26.., Y: 4.20.., extrapolated: false }
 */
export function fitLing1978(
  controls: readonly Control[],
  options: Ling1978Options = {},
): Transform<Ling1978Diagnostics> {
  const k = options.k ?? 1;
  const straightDm = options.straightDm ?? STRAIGHT_DM;
  if (!Number.isFinite(k) || k <= 0) throw new FitError(`k must be a positive number, got ${k}`);
  const c = prepareControls(controls);
  checkXIncreases(c);
  const m = nodeSlopes(c.X, c.Y);
  const { arrays, segments } = fitSegments(c, m, straightDm);
  const n = c.length;
  const path: Ling1978Path = {
    k,
    tLine: mean(c.t),
    S: c.S,
    X: c.X,
    Y: c.Y,
    S0: c.S[0]!,
    S1: c.S[n - 1]!,
    ns: n - 1,
    ...arrays,
  };
  // k = 1 taken without a word is the paper's own case (map units on both); against pixels it is not.
  const mismatch = options.k === undefined ? scaleMismatch(controls, k) : undefined;
  return ling1978Transform(path, ling1978Diagnostics(c, path, segments, m, mismatch));
}

/** ling1978's note: the paper's equations are in the map's own x and y. */
const LING1978_AXES = axesNote(
  "ling1978",
  "the paper's equations take the map's y as a function of x (tangent slopes dy/dx, x increasing along the controls)",
);
