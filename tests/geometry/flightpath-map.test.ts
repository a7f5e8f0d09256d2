import { describe, expect, it } from "vitest";
import { flightpathTransform, piecewiseCubicTransform, splineCoefficients } from "../../src/geometry/flightpath/map";
import type { Diagnostics, Transform } from "../../src/geometry/types";
import { segmentIndex } from "../../src/geometry/controls";
import { splineAt, splineSecondDerivatives } from "../../src/geometry/spline";
import { seededRng, type Rng } from "../../src/sim";

const diagnostics: Diagnostics<"flightpath"> = { model: "flightpath", k: 1, condition: 1, warnings: [], details: {} };

/** A path given as knots and slot coefficients (the layout splineCoefficients writes), with a and b. */
type Path = { knots: Float64Array; cx: Float64Array; cy: Float64Array; a: number; b: number };

/**
 * The mapping written out plainly: the slot by a linear scan, the cubic and its derivative in
 * powers of u, the unit tangent by hypot. Returns X, Y and the scale errors are measured on.
 */
function reference(p: Path, S: number, t: number) {
  const { knots, cx, cy, a, b } = p;
  const m = knots.length;
  let slot = 0,
    base = knots[0]!;
  if (S >= knots[m - 1]!) [slot, base] = [m, knots[m - 1]!];
  else if (S >= knots[0]!) {
    let j = 0;
    while (j + 1 < m - 1 && knots[j + 1]! <= S) j++;
    [slot, base] = [j + 1, knots[j]!];
  }
  const u = S - base,
    c = (q: Float64Array, k: number) => q[4 * slot + k]!;
  const Px = c(cx, 0) + c(cx, 1) * u + c(cx, 2) * u * u + c(cx, 3) * u * u * u;
  const Py = c(cy, 0) + c(cy, 1) * u + c(cy, 2) * u * u + c(cy, 3) * u * u * u;
  const vx = c(cx, 1) + 2 * c(cx, 2) * u + 3 * c(cx, 3) * u * u;
  const vy = c(cy, 1) + 2 * c(cy, 2) * u + 3 * c(cy, 3) * u * u;
  const v = Math.hypot(vx, vy),
    tx = vx / v,
    ty = vy / v;
  return {
    X: Px + t * (-a * ty + b * tx),
    Y: Py + t * (a * tx + b * ty),
    scale: 1 + Math.hypot(Px, Py) + Math.abs(t) * Math.hypot(a, b),
  };
}

/** A smooth random flight: sorted knots with uneven gaps, a wandering track, a crab angle. */
function randomPath(rng: Rng, m: number, tinyGap = 0): Path {
  const knots = new Float64Array(m);
  knots[0] = rng.uniform(-50, 50);
  for (let j = 1; j < m; j++) knots[j] = knots[j - 1]! + (tinyGap && j === 2 ? tinyGap : rng.uniform(0.2, 30));
  const heading = rng.uniform(-Math.PI, Math.PI);
  const px = new Float64Array(m),
    py = new Float64Array(m);
  for (let j = 0; j < m; j++) {
    const d = knots[j]! - knots[0]!,
      h = heading + 0.3 * Math.sin(d / 17);
    px[j] = 1000 + d * Math.cos(h) + rng.uniform(-0.5, 0.5);
    py[j] = -300 + d * Math.sin(h) + rng.uniform(-0.5, 0.5);
  }
  const k = rng.uniform(0.5, 2),
    crab = rng.uniform(-0.2, 0.2);
  return {
    knots,
    cx: splineCoefficients(knots, px),
    cy: splineCoefficients(knots, py),
    a: k * Math.cos(crab),
    b: k * Math.sin(crab),
  };
}

/** Strip points over and beyond the range: uniform, exactly at the knots, far out each side. */
function stripPoints(rng: Rng, knots: Float64Array, n: number) {
  const S0 = knots[0]!,
    S1 = knots[knots.length - 1]!,
    span = S1 - S0;
  const S = new Float64Array(n),
    t = new Float64Array(n);
  for (let i = 0; i < n; i++) {
    const r = i % 10;
    S[i] =
      r === 0
        ? knots[i % knots.length]!
        : r === 1
          ? S0 - rng.uniform(0, 1e4)
          : r === 2
            ? S1 + rng.uniform(0, 1e4)
            : rng.uniform(S0 - 0.5 * span, S1 + 0.5 * span);
    t[i] = rng.uniform(-40, 40);
  }
  return { S, t };
}

const transformOf = (p: Path) => piecewiseCubicTransform(p.knots, p.cx, p.cy, p.a, p.b, diagnostics);

function batch(f: Transform, S: Float64Array, t: Float64Array) {
  const X = new Float64Array(S.length),
    Y = new Float64Array(S.length),
    flags = new Uint8Array(S.length).fill(7);
  f.toMapInto(S, t, X, Y, flags);
  return { X, Y, flags };
}

/** Largest error of the batch form against the reference, relative to the point's scale. */
function worstAgainstReference(p: Path, S: Float64Array, t: Float64Array) {
  const { X, Y } = batch(transformOf(p), S, t);
  let worst = 0;
  for (let i = 0; i < S.length; i++) {
    const r = reference(p, S[i]!, t[i]!);
    worst = Math.max(worst, Math.hypot(X[i]! - r.X, Y[i]! - r.Y) / r.scale);
  }
  return worst;
}

describe("piecewiseCubicTransform: batch against a plain evaluation of the cubics", () => {
  it("agrees to 1e-12 relative over and beyond the range, for many paths", () => {
    const rng = seededRng(41, 1);
    for (let trial = 0; trial < 40; trial++) {
      const p = randomPath(rng, 2 + (trial % 12) + (trial > 30 ? 60 : 0));
      const { S, t } = stripPoints(rng, p.knots, 2001);
      expect(worstAgainstReference(p, S, t)).toBeLessThan(1e-12);
    }
  });

  it("agrees where knots crowd into one lookup cell (a 1e-3 gap)", () => {
    const rng = seededRng(41, 2);
    for (let trial = 0; trial < 10; trial++) {
      const p = randomPath(rng, 6, 1e-3);
      const { S, t } = stripPoints(rng, p.knots, 2000);
      for (let i = 0; i < 200; i++) S[i] = p.knots[1]! + rng.uniform(-1e-3, 2e-3);
      expect(worstAgainstReference(p, S, t)).toBeLessThan(1e-12);
    }
  });

  it("agrees on arrays that are views into larger buffers", () => {
    const rng = seededRng(41, 3);
    const p = randomPath(rng, 9);
    const all = stripPoints(rng, p.knots, 1200);
    expect(worstAgainstReference(p, all.S.subarray(100, 1100), all.t.subarray(100, 1100))).toBeLessThan(1e-12);
  });
});

describe("piecewiseCubicTransform: batch against the scalar toMap", () => {
  it("matches toMap to 1e-12 relative and sets the flags exactly outside [S0, S1]", () => {
    const rng = seededRng(43, 1);
    for (let trial = 0; trial < 20; trial++) {
      // Some with a 1e-9 knot gap: too ill-conditioned to meet a plain evaluation, but the
      // batch form must still meet toMap there.
      const p = randomPath(rng, 2 + trial, trial % 4 === 3 ? 1e-9 : 0);
      const f = transformOf(p);
      // Odd, and longer than the batch's chunk of points.
      const { S, t } = stripPoints(rng, p.knots, 5001);
      for (let i = 0; i < 300; i++) S[2 + i] = p.knots[1]! + rng.uniform(-1e-8, 2e-8);
      S[0] = p.knots[0]!;
      S[1] = p.knots[p.knots.length - 1]!;
      const { X, Y, flags } = batch(f, S, t);
      let worst = 0,
        wrongFlags = 0,
        notFinite = 0;
      for (let i = 0; i < S.length; i++) {
        const q = f.toMap(S[i]!, t[i]!),
          scale = reference(p, S[i]!, t[i]!).scale;
        worst = Math.max(worst, Math.hypot(X[i]! - q.X, Y[i]! - q.Y) / scale);
        const outside = S[i]! < p.knots[0]! || S[i]! > p.knots[p.knots.length - 1]!;
        if (flags[i] !== (q.extrapolated ? 1 : 0) || flags[i] !== (outside ? 1 : 0)) wrongFlags++;
        if (!Number.isFinite(X[i]!) || !Number.isFinite(Y[i]!)) notFinite++;
      }
      expect({ worst: worst < 1e-12 ? "< 1e-12" : worst, wrongFlags, notFinite }).toEqual({
        worst: "< 1e-12",
        wrongFlags: 0,
        notFinite: 0,
      });
    }
  });

  it("extrapolates as straight lines beyond the end knots", () => {
    const p = randomPath(seededRng(43, 2), 7);
    const f = transformOf(p),
      m = p.knots.length;
    const S = Float64Array.of(
      p.knots[0]! - 10,
      p.knots[0]! - 20,
      p.knots[0]! - 30,
      p.knots[m - 1]! + 10,
      p.knots[m - 1]! + 20,
      p.knots[m - 1]! + 30,
    );
    const { X, Y } = batch(f, S, new Float64Array(6).fill(5));
    for (const k of [0, 3]) {
      expect(Math.abs(X[k]! - 2 * X[k + 1]! + X[k + 2]!)).toBeLessThan(1e-9);
      expect(Math.abs(Y[k]! - 2 * Y[k + 1]! + Y[k + 2]!)).toBeLessThan(1e-9);
    }
  });

  it("takes the chord where the path stands still, in batch as in toMap", () => {
    // x = u^3, y = 0 on [0, 1] and its continuation: zero speed at the first knot.
    const knots = Float64Array.of(0, 1, 2);
    const cx = Float64Array.of(0, 0, 0, 0, 0, 0, 0, 1, 1, 3, 3, 1, 8, 12, 0, 0);
    const cy = new Float64Array(16);
    const f = piecewiseCubicTransform(knots, cx, cy, 1, 0, diagnostics);
    const S = Float64Array.of(0, 0.5, 0, 1.5, 0),
      t = Float64Array.of(2, 2, -3, 2, 0);
    const { X, Y } = batch(f, S, t);
    for (let i = 0; i < S.length; i++) {
      const q = f.toMap(S[i]!, t[i]!);
      expect([X[i], Y[i]]).toEqual([q.X, q.Y]);
    }
    expect([X[0], Y[0]]).toEqual([0, 2]);
  });

  it("gives NaN for NaN input, as toMap does, and goes on with the next points", () => {
    const p = randomPath(seededRng(43, 3), 5);
    const f = transformOf(p);
    const S = Float64Array.of(p.knots[1]!, NaN, p.knots[2]!),
      t = Float64Array.of(1, 1, NaN);
    const { X, Y } = batch(f, S, t);
    expect([Number.isNaN(X[1]!), Number.isNaN(Y[1]!), Number.isNaN(X[2]!)]).toEqual([true, true, true]);
    expect(X[0]).toBe(f.toMap(S[0]!, 1).X);
  });
});

describe("piecewiseCubicTransform: batch against toMap on random input with bad values", () => {
  it("matches toMap point for point, NaN and infinities at every place in the loop's eight-point steps", () => {
    const rng = seededRng(53, 1);
    for (let trial = 0; trial < 12; trial++) {
      const p = randomPath(rng, 2 + 3 * trial);
      const f = transformOf(p);
      // Longer than a chunk and not a multiple of eight: the loop's tail and chunk ends are taken too.
      const { S, t } = stripPoints(rng, p.knots, 9001 + trial);
      const bad = [NaN, Infinity, -Infinity];
      // Each kind of bad value, in S and in t, at each of the eight places of a step.
      for (let k = 0; k < 48; k++) {
        const i = 8 * Math.floor(rng.uniform(0, S.length / 8 - 1)) + (k % 8);
        if (Math.floor(k / 8) % 2) S[i] = bad[Math.floor(k / 16) % 3]!;
        else t[i] = bad[Math.floor(k / 16) % 3]!;
      }
      const { X, Y } = batch(f, S, t);
      // Non-finite results (from NaN or infinite input) must be the very same value.
      let worst = 0,
        mismatched = 0;
      for (let i = 0; i < S.length; i++) {
        const q = f.toMap(S[i]!, t[i]!);
        if (Number.isFinite(q.X) && Number.isFinite(q.Y)) {
          worst = Math.max(worst, Math.hypot(X[i]! - q.X, Y[i]! - q.Y) / reference(p, S[i]!, t[i]!).scale);
        } else if (!Object.is(q.X, X[i]) || !Object.is(q.Y, Y[i])) mismatched++;
      }
      expect({ worst: worst < 1e-12 ? "< 1e-12" : worst, mismatched }).toEqual({ worst: "< 1e-12", mismatched: 0 });
    }
  });
});

describe("flightpathTransform: the inverse", () => {
  it("toImageInto matches toImage, and round-trips toMap", () => {
    const rng = seededRng(47, 1);
    for (let trial = 0; trial < 5; trial++) {
      const m = 3 + trial;
      const knots = new Float64Array(m),
        px = new Float64Array(m),
        py = new Float64Array(m);
      for (let j = 0; j < m; j++) {
        knots[j] = 20 * j + rng.uniform(0, 5);
        px[j] = knots[j]! + rng.uniform(-1, 1);
        py[j] = 0.1 * knots[j]! + rng.uniform(-1, 1);
      }
      const f = flightpathTransform(knots, px, py, 0.99, 0.05, diagnostics);
      const { S, t } = stripPoints(rng, knots, 200);
      for (let i = 0; i < S.length; i++) {
        S[i] = rng.uniform(knots[0]! - 5, knots[m - 1]! + 5);
        t[i] = rng.uniform(-8, 8);
      }
      const { X, Y } = batch(f, S, t);
      const S2 = new Float64Array(S.length),
        t2 = new Float64Array(S.length),
        flags = new Uint8Array(S.length);
      f.toImageInto(X, Y, S2, t2, flags);
      for (let i = 0; i < S.length; i++) {
        const q = f.toImage(X[i]!, Y[i]!);
        expect([S2[i], t2[i], flags[i]]).toEqual([q.S, q.t, q.extrapolated ? 1 : 0]);
        expect(Math.abs(q.S - S[i]!)).toBeLessThan(1e-9);
        expect(Math.abs(q.t - t[i]!)).toBeLessThan(1e-9);
      }
    }
  });
});

describe("flightpathTransform: the spline path's run-outs", () => {
  it("is spline.ts's spline (the fit's) over and beyond the knots, run-outs and lines past them included", () => {
    const rng = seededRng(47, 1);
    for (let trial = 0; trial < 20; trial++) {
      const m = 3 + (trial % 9),
        p = randomPath(rng, m);
      // The values at the knots, from the path's own table.
      const px = Float64Array.from({ length: m }, (_, j) => p.cx[4 * (j + 1)]!),
        py = Float64Array.from({ length: m }, (_, j) => p.cy[4 * (j + 1)]!);
      const f = flightpathTransform(p.knots, px, py, 1, 0, diagnostics);
      const gx = splineSecondDerivatives(p.knots, px),
        gy = splineSecondDerivatives(p.knots, py),
        at = new Float64Array(2);
      const span = p.knots[m - 1]! - p.knots[0]!;
      let worst = 0;
      for (let k = 0; k < 400; k++) {
        const S = rng.uniform(p.knots[0]! - 0.5 * span, p.knots[m - 1]! + 0.5 * span);
        const j = segmentIndex(p.knots, S);
        splineAt(p.knots, px, gx, j, S, at, 0);
        const X = at[0]!;
        splineAt(p.knots, py, gy, j, S, at, 0);
        const q = f.toMap(S, 0);
        worst = Math.max(worst, Math.hypot(q.X - X, q.Y - at[0]!) / (1 + Math.hypot(X, at[0]!)));
      }
      expect(worst).toBeLessThan(1e-12);
    }
  });
});
