import { segmentIndex } from "../controls";
import { BATCH_CHUNK, STRIDE, mapRun } from "./map-run";
import { splineAt, splineSecondDerivatives } from "../spline";
import type { Diagnostics, MapPoint, StripPoint, Transform } from "../types";

/** Inverse search: samples per knot interval when bracketing the along-track root. */
const INVERSE_SAMPLES_PER_INTERVAL = 8;
/** Inverse search: samples over each extension beyond the end knots (one S range each side; past
 * that the path is straight and the root is solved for directly). */
const INVERSE_SAMPLES_BEYOND = 32;
/**
 * Lookup cells per knot interval for finding the interval of S in constant time. Only a cell
 * holding a knot needs the comparison with it, whose branch mispredicts on random S: 32 cells an
 * interval (not 8) took the bench's arc path from 91 to 110 M points/s (best of 31, a scratch
 * harness; the table as an array of numbers in both). At most LOOKUP_CELLS_MAX cells
 * (a 256 KB table), at least LOOKUP_CELLS_MIN an interval, for long paths.
 */
const LOOKUP_CELLS_PER_INTERVAL = 32;
const LOOKUP_CELLS_MIN = 8;
const LOOKUP_CELLS_MAX = 1 << 16;
/** Secant steps on the root beyond the sampled extensions (a linear crab; they converge in a few). */
const END_SECANT_STEPS = 30;
/** Bisection steps: 2^-80 of a sample step is far below double precision of S. */
const INVERSE_BISECTIONS = 80;

/**
 * Coefficients of the spline through values p on the knots, by slot: slot j + 1 holds interval j
 * as c0 + c1 u + c2 u^2 + c3 u^3 in u = S - knots[j]; slots 0 and m the straight lines beyond
 * the first and last knots (u from the end knot).
 */
export function splineCoefficients(knots: Float64Array, p: Float64Array): Float64Array {
  const m = knots.length;
  const g = splineSecondDerivatives(knots, p);
  const coef = new Float64Array(4 * (m + 1));
  const scratch = new Float64Array(2);
  for (let j = 0; j < m - 1; j++) {
    const h = knots[j + 1]! - knots[j]!;
    splineAt(knots, p, g, j, knots[j]!, scratch, 0);
    coef[4 * (j + 1)] = p[j]!;
    coef[4 * (j + 1) + 1] = scratch[1]!;
    coef[4 * (j + 1) + 2] = g[j]! / 2;
    coef[4 * (j + 1) + 3] = (g[j + 1]! - g[j]!) / (6 * h);
  }
  splineAt(knots, p, g, 0, knots[0]!, scratch, 0);
  coef[0] = p[0]!;
  coef[1] = scratch[1]!;
  splineAt(knots, p, g, m - 2, knots[m - 1]!, scratch, 0);
  coef[4 * m] = p[m - 1]!;
  coef[4 * m + 1] = scratch[1]!;
  return coef;
}

/** The spline flight path through values px, py at the knots: see piecewiseCubicTransform. */
export function flightpathTransform(
  knots: Float64Array,
  px: Float64Array,
  py: Float64Array,
  a: number,
  b: number,
  diagnostics: Diagnostics,
  wind?: Wind,
  linear?: LinearCrab,
): Transform {
  return piecewiseCubicTransform(
    knots,
    splineCoefficients(knots, px),
    splineCoefficients(knots, py),
    a,
    b,
    diagnostics,
    wind,
    linear,
  );
}

/** A crab that changes along track: the beam's b is b + slope (S - ref) (a, k cos crab, held). */
export interface LinearCrab {
  readonly ref: number;
  readonly slope: number;
}

/**
 * A steady wind as a fraction of the airspeed: the crab then turns with the track τ,
 * sin c = (wx, wy) · n(τ), and the beam is k (cos c n + sin c τ) with k = a (b unused).
 */
export interface Wind {
  readonly wx: number;
  readonly wy: number;
}

/**
 * A flight path given as piecewise cubics (coefficients by slot, as splineCoefficients writes
 * them) as a Transform: a target at P(S) + t (a n + b τ), τ the unit track direction, n its left
 * normal. a = k cos(crab), b = k sin(crab): the beam is square to the heading, not to the track.
 */
export function piecewiseCubicTransform(
  knots: Float64Array,
  cx: Float64Array,
  cy: Float64Array,
  a: number,
  b: number,
  diagnostics: Diagnostics,
  wind?: Wind,
  linear?: LinearCrab,
): Transform {
  const m = knots.length;
  const S0 = knots[0]!,
    S1 = knots[m - 1]!;
  const sx = new Float64Array(2),
    sy = new Float64Array(2);
  // Knot values, for the chord of an interval where the path stands still.
  const px = new Float64Array(m),
    py = new Float64Array(m);
  // Slot j + 1 starts at knot j (slot m, the line beyond the last knot, at knot m - 1).
  for (let j = 0; j < m; j++) {
    px[j] = cx[4 * (j + 1)]!;
    py[j] = cy[4 * (j + 1)]!;
  }

  // The evaluation table, slot by slot (0 below the first knot, j + 1 interval j, m above the
  // last), then a NaN slot: where the slot's u starts, where the slot ends (the next knot;
  // Infinity for the last interval and beyond), the x and the y cubic.
  const co = new Float64Array(STRIDE * (m + 2)).fill(NaN);
  for (let s = 0; s <= m; s++) {
    const o = STRIDE * s;
    co[o] = s === 0 ? S0 : s === m ? S1 : knots[s - 1]!;
    co[o + 1] = s === 0 || s >= m - 1 ? Infinity : knots[s]!;
    for (let k = 0; k < 4; k++) {
      co[o + 2 + k] = cx[4 * s + k]!;
      co[o + 6 + k] = cy[4 * s + k]!;
    }
  }
  // A uniform grid over [S0, S1] whose cells know the slot at their left edge: the slot of any
  // S is then a lookup and one comparison, not a search. Cells are taken a hundredth of a cell
  // wider each side, so rounding in the cell index never lands past the cell's knot.
  const slotAt = (S: number) => 1 + Math.min(segmentIndex(knots, S), m - 2);
  const cells =
    (m - 1) * Math.max(LOOKUP_CELLS_MIN, Math.min(LOOKUP_CELLS_PER_INTERVAL, Math.floor(LOOKUP_CELLS_MAX / (m - 1))));
  const perCell = cells / (S1 - S0);
  const cell = new Int32Array(cells + 1);
  for (let c = 0; c <= cells; c++) {
    const s = slotAt(S0 + (c - 0.01) / perCell),
      knotsIn = slotAt(S0 + (c + 1.01) / perCell) - s;
    cell[c] = knotsIn === 0 ? STRIDE * s : knotsIn === 1 ? ~(STRIDE * s) : STRIDE * (m + 1);
  }
  // The hot loop's copy of the table as an array of numbers: V8 loads its elements without a typed
  // array's base-pointer arithmetic (97 -> 106 M points/s on a 17-knot path, best of 41, scratch A/B).
  const coList = Array.from(co);
  /** Table offset of the slot of S. */
  const slotOffset = (S: number): number => {
    if (!(S >= S0)) return 0;
    if (S >= S1) return STRIDE * m;
    const o = cell[((S - S0) * perCell) | 0]!;
    if (o === STRIDE * (m + 1)) return STRIDE * slotAt(S);
    return o >= 0 ? o : S >= co[~o + 1]! ? ~o + STRIDE : ~o;
  };

  /** P(S) and the offset direction a n + b τ at S into sx/sy: [Px, ox] and [Py, oy]. */
  function pathAt(S: number): void {
    const o = slotOffset(S);
    const u = S - co[o]!;
    const x1 = co[o + 3]!,
      x2 = co[o + 4]!,
      x3 = co[o + 5]!;
    const y1 = co[o + 7]!,
      y2 = co[o + 8]!,
      y3 = co[o + 9]!;
    sx[0] = co[o + 2]! + u * (x1 + u * (x2 + u * x3));
    sy[0] = co[o + 6]! + u * (y1 + u * (y2 + u * y3));
    let vx = x1 + u * (2 * x2 + 3 * u * x3),
      vy = y1 + u * (2 * y2 + 3 * u * y3);
    let v = Math.sqrt(vx * vx + vy * vy);
    // Squares underflow below ~1e-154: hypot (slow, so only here) keeps the direction.
    if (!(v > 1e-150)) v = Math.hypot(vx, vy);
    if (!(v > 0)) {
      // A standing path (zero speed) has no direction: take the interval's chord instead.
      const j = Math.min(Math.max(o / STRIDE - 1, 0), m - 2);
      vx = px[j + 1]! - px[j]!;
      vy = py[j + 1]! - py[j]!;
      v = Math.hypot(vx, vy);
    }
    const tx = vx / v,
      ty = vy / v;
    if (wind) {
      // The crab of a steady wind at this track: sin c = w · n(τ), n = (-ty, tx).
      const sc = Math.min(1, Math.max(-1, -wind.wx * ty + wind.wy * tx));
      const A = a * Math.sqrt(1 - sc * sc),
        B = a * sc;
      sx[1] = -A * ty + B * tx;
      sy[1] = A * tx + B * ty;
      return;
    }
    const B = linear ? b + linear.slope * (S - linear.ref) : b;
    sx[1] = -a * ty + B * tx;
    sy[1] = a * tx + B * ty;
  }

  function toMap(S: number, t: number): MapPoint {
    pathAt(S);
    return { X: sx[0]! + t * sx[1]!, Y: sy[0]! + t * sy[1]!, extrapolated: S < S0 || S > S1 };
  }
  function toMapInto(Sa: Float64Array, ta: Float64Array, Xa: Float64Array, Ya: Float64Array, flags?: Uint8Array): void {
    const n = Sa.length;
    for (let i = 0; i < n;) {
      const end = Math.min(n, i + BATCH_CHUNK);
      // The fast loop knows one fixed crab; a wind's crab turns with the track, a linear one
      // along it: point by point.
      i = wind || linear ? i : mapRun(coList, cell, Sa, ta, Xa, Ya, i, end, S0, S1, perCell, STRIDE * m, a, b);
      if (i === end) continue;
      pathAt(Sa[i]!);
      Xa[i] = sx[0]! + ta[i]! * sx[1]!;
      Ya[i] = sy[0]! + ta[i]! * sy[1]!;
      i++;
    }
    if (flags) for (let i = 0; i < n; i++) flags[i] = Sa[i]! < S0 || Sa[i]! > S1 ? 1 : 0;
  }

  const k2 = a * a + b * b;
  /** Along-track condition: the target lies on the beam through P(S) when this is zero. */
  const beamCross = (X: number, Y: number, S: number) => {
    pathAt(S);
    return (X - sx[0]!) * sy[1]! - (Y - sy[0]!) * sx[1]!;
  };
  const beamT = (X: number, Y: number, S: number) => {
    pathAt(S);
    // |beam|² is k² but for a linear crab, whose b changes along track.
    return ((X - sx[0]!) * sx[1]! + (Y - sy[0]!) * sy[1]!) / (linear ? sx[1]! * sx[1]! + sy[1]! * sy[1]! : k2);
  };

  // The bracketing samples do not depend on the target: their S, P(S) and beam direction, once
  // (5 numbers a sample: S, Px, ox, Py, oy), and only when an inverse is first asked for (the
  // leave-one-out refits never ask).
  let table: Float64Array | undefined;
  const inverseTable = (): Float64Array => {
    if (table) return table;
    const span = S1 - S0,
      sampleS = [S0 - span];
    for (let i = 1; i <= INVERSE_SAMPLES_BEYOND; i++) sampleS.push(S0 - span + (span * i) / INVERSE_SAMPLES_BEYOND);
    for (let j = 0; j < m - 1; j++) {
      for (let i = 1; i <= INVERSE_SAMPLES_PER_INTERVAL; i++)
        sampleS.push(knots[j]! + ((knots[j + 1]! - knots[j]!) * i) / INVERSE_SAMPLES_PER_INTERVAL);
    }
    for (let i = 1; i <= INVERSE_SAMPLES_BEYOND; i++) sampleS.push(S1 + (span * i) / INVERSE_SAMPLES_BEYOND);
    const built = new Float64Array(5 * sampleS.length);
    sampleS.forEach((S, k) => {
      pathAt(S);
      built.set([S, sx[0]!, sx[1]!, sy[0]!, sy[1]!], 5 * k);
    });
    return (table = built);
  };

  const out = new Float64Array(2);
  /** Every root of the along-track condition, bracketed on the samples then bisected; the smallest |t| wins. */
  function invert(X: number, Y: number): void {
    const samples = inverseTable();
    let bestS = NaN,
      bestT = NaN;
    let prevS = samples[0]!,
      prevF = (X - samples[1]!) * samples[4]! - (Y - samples[3]!) * samples[2]!;
    for (let k = 5; k < samples.length; k += 5) {
      const S = samples[k]!,
        f = (X - samples[k + 1]!) * samples[k + 4]! - (Y - samples[k + 3]!) * samples[k + 2]!;
      if (prevF === 0 || prevF < 0 !== f < 0) {
        let lo = prevS,
          hi = S,
          flo = prevF;
        for (let it = 0; it < INVERSE_BISECTIONS && flo !== 0; it++) {
          const mid = 0.5 * (lo + hi);
          if (mid === lo || mid === hi) break;
          const fm = beamCross(X, Y, mid);
          if (fm < 0 === flo < 0) {
            lo = mid;
            flo = fm;
          } else hi = mid;
        }
        const root = flo === 0 ? lo : 0.5 * (lo + hi);
        const t = beamT(X, Y, root);
        if (Number.isNaN(bestT) || Math.abs(t) < Math.abs(bestT)) {
          bestS = root;
          bestT = t;
        }
      }
      prevS = S;
      prevF = f;
    }
    // Beyond the outermost samples the path runs straight, so the along-track condition is linear
    // in S there: its root, from the two end samples of each side, where it lies past them.
    for (const [a, b] of [
      [0, 5],
      [samples.length - 5, samples.length - 10],
    ] as const) {
      const Sa = samples[a]!,
        Sb = samples[b]!;
      const fa = (X - samples[a + 1]!) * samples[a + 4]! - (Y - samples[a + 3]!) * samples[a + 2]!;
      const fb = (X - samples[b + 1]!) * samples[b + 4]! - (Y - samples[b + 3]!) * samples[b + 2]!;
      if (!(fa !== fb)) continue;
      let root = Sa - (fa * (Sb - Sa)) / (fb - fa);
      if (!(a === 0 ? root < Sa : root > Sa)) continue;
      // A linear crab keeps turning the beam out there, so the condition is not quite linear: secant steps.
      for (let it = 0, s1 = Sa, f1 = fa; linear && it < END_SECANT_STEPS; it++) {
        const f2 = beamCross(X, Y, root);
        if (f2 === 0 || f2 === f1) break;
        const next = root - (f2 * (root - s1)) / (f2 - f1);
        s1 = root;
        f1 = f2;
        root = next;
        if (Math.abs(root - s1) <= 1e-15 * Math.abs(root)) break;
      }
      const t = beamT(X, Y, root);
      if (Number.isNaN(bestT) || Math.abs(t) < Math.abs(bestT)) {
        bestS = root;
        bestT = t;
      }
    }
    out[0] = bestS;
    out[1] = bestT;
  }

  function toImage(X: number, Y: number): StripPoint {
    invert(X, Y);
    const S = out[0]!;
    return { S, t: out[1]!, extrapolated: !(S >= S0 && S <= S1) };
  }
  function toImageInto(
    Xa: Float64Array,
    Ya: Float64Array,
    Sa: Float64Array,
    ta: Float64Array,
    flags?: Uint8Array,
  ): void {
    for (let i = 0; i < Xa.length; i++) {
      invert(Xa[i]!, Ya[i]!);
      Sa[i] = out[0]!;
      ta[i] = out[1]!;
      if (flags) flags[i] = out[0]! >= S0 && out[0]! <= S1 ? 0 : 1;
    }
  }

  return Object.freeze({
    model: "flightpath",
    range: [S0, S1] as const,
    diagnostics,
    toMap,
    toMapInto,
    toImage,
    toImageInto,
  });
}
