import { describe, expect, it } from "vitest";
import { invertInto, scanInvert, type InverseState } from "../../src/geometry/flightpath/inverse";
import { nodeRun, nodeRunWind } from "../../src/geometry/flightpath/inverse-node-run";
import { CELL_NUMBERS } from "../../src/geometry/flightpath/inverse-nodes";
import { pathAt } from "../../src/geometry/flightpath/path";
import { seededRng, type Rng } from "../../src/sim";
import { kinds, randomInverse } from "./random-inverse";

/**
 * The inverse's node way on its own (inverse-nodes.ts, inverse-node-run.ts): the points it
 * settles, against the previous inverse (bisection over every interval, which knows nothing of
 * grids or nodes), on random flights of every kind, on and off the swath and past the ends; and
 * that it settles most points of a swath, so the fast way is the one taken.
 */

/** n targets P(S) + t o(S), S over [S0 - before span, S1 + before span], |t| up to `across` of the span. */
function targets(rng: Rng, inv: InverseState, n: number, across: number, before: number) {
  const { S0, S1 } = inv.path,
    span = S1 - S0;
  const X = new Float64Array(n),
    Y = new Float64Array(n);
  for (let i = 0; i < n; i++) {
    pathAt(inv.path, rng.uniform(S0 - before * span, S1 + before * span));
    const t = rng.uniform(-across, across) * span;
    X[i] = inv.path.at[0]! + t * inv.path.at[1]!;
    Y[i] = inv.path.at[2]! + t * inv.path.at[3]!;
  }
  return { X, Y };
}

/** The node loop over all of X, Y: its answers, and which points it left (1). */
function fromNodes(inv: InverseState, X: Float64Array, Y: Float64Array) {
  const n = X.length,
    S = new Float64Array(n).fill(NaN),
    t = new Float64Array(n).fill(NaN),
    left = new Int32Array(n),
    isLeft = new Uint8Array(n);
  const count = (inv.wx === inv.wx ? nodeRunWind : nodeRun)(inv.nodes!, inv, inv.path, X, Y, S, t, 0, n, left);
  for (let j = 0; j < count; j++) isLeft[left[j]!] = 1;
  return { S, t, isLeft, settled: n - count };
}

/**
 * The loop on the one point (X, Y) from a guess Sg of S, through a table of one cell around the
 * point whose corners are all at the guess (zero gradients, no expansion), every test lifted but
 * the steps' limit: S and t, NaN where the loop leaves the point. A limit of Infinity lets any
 * first step end the steps.
 */
function fromGuess(inv: InverseState, X: number, Y: number, Sg: number, limit: number) {
  const table = {
    ...{ x0: X - 0.5, y0: Y - 0.5, perUnit: 1, nx: 1, ny: 1, done: limit, expand: false },
    ...{ nodes: [0, 1, 2, 3].flatMap(() => [Sg, 0, 0]), cells: [Infinity, Infinity, limit, -Infinity, Infinity] },
  };
  const S = new Float64Array(1),
    t = new Float64Array(1);
  const run = inv.wx === inv.wx ? nodeRunWind : nodeRun;
  if (run(table, inv, inv.path, Float64Array.of(X), Float64Array.of(Y), S, t, 0, 1, new Int32Array(1)) > 0)
    return { S: NaN, t: NaN };
  return { S: S[0]!, t: t[0]! };
}

/**
 * The error of one step, in S or t in units of the span, from a guess of S off the answer (S, t)
 * by eps u of the span (the loops guess S alone); NaN where the step leaves it.
 */
function firstStepError(inv: InverseState, S: number, t: number, u: number, eps: number): number {
  const { S0, S1, at } = inv.path,
    span = S1 - S0;
  pathAt(inv.path, S);
  const q = fromGuess(inv, at[0]! + t * at[1]!, at[2]! + t * at[3]!, S + eps * span * u, Infinity);
  return Math.max(Math.abs(q.S - S), Math.abs(q.t - t)) / span;
}

/**
 * A guess of S from which Chebyshev's step on the target P(S) + t o(S), -d (1 + f'' d / 2f') with
 * d = f / f', vanishes though the guess is no root (1 + f'' d / 2f' = 0 there), at least 1e-3 of
 * the span from it: where one step's share of the way to S, taken from guesses ever farther from
 * it, falls through 0. Undefined where none lies within a fifth of the span.
 */
function cancellingGuess(inv: InverseState, S: number, t: number) {
  const { S0, S1, at } = inv.path,
    span = S1 - S0;
  pathAt(inv.path, S);
  const X = at[0]! + t * at[1]!,
    Y = at[2]! + t * at[3]!;
  const share = (Sg: number) => (fromGuess(inv, X, Y, Sg, Infinity).S - Sg) / (S - Sg);
  for (const side of [-1, 1])
    for (let k = 1; k < 200; k++) {
      let near = S + side * k * 1e-3 * span,
        far = near + side * 1e-3 * span;
      if (!(share(near) > 0 && share(far) < 0)) continue;
      for (let it = 0; it < 60; it++) {
        const mid = 0.5 * (near + far);
        if (share(mid) > 0) near = mid;
        else far = mid;
      }
      return { X, Y, Sg: near };
    }
  return undefined;
}

/** The median over 100 points of the swath of how much one step's error falls when the guess comes 10 x nearer. */
function stepErrorFall(rng: Rng, inv: InverseState): number {
  const { S0, S1 } = inv.path,
    falls: number[] = [];
  for (let p = 0; p < 100; p++) {
    const S = S0 + rng.uniform(0.05, 0.95) * (S1 - S0),
      t = rng.uniform(-0.2, 0.2) * (S1 - S0),
      u = rng.uniform(-1, 1);
    const coarse = firstStepError(inv, S, t, u, 1e-2),
      fine = firstStepError(inv, S, t, u, 1e-3);
    // Where both steps settle, and above rounding (1e-13 of the span).
    if (coarse === coarse && fine > 1e-13) falls.push(coarse / fine);
  }
  falls.sort((a, b) => a - b);
  return falls[falls.length >> 1]!;
}

/** A random flight of the kind with its grid and nodes built (a batch past the threshold). */
function built(rng: Rng, m: number, turn: number, crab: (typeof kinds)[number][2]) {
  const inv = randomInverse(rng, m, turn, crab);
  const warm = targets(rng, inv, 5000, 0.2, 0);
  invertInto(inv, warm.X, warm.Y, new Float64Array(5000), new Float64Array(5000));
  return inv;
}

describe("the inverse's nodes", () => {
  it("settle only points whose answer is the previous inverse's, to 1e-12 of the scale", () => {
    const rng = seededRng(97, 1);
    for (const [name, turn, crab] of kinds) {
      let worst = 0,
        disagree = 0,
        settled = 0;
      for (let trial = 0; trial < 4; trial++) {
        const inv = built(rng, 6 + 6 * trial, turn, crab);
        expect(inv.nodes).toBeDefined();
        const span = inv.path.S1 - inv.path.S0;
        // On and far off the swath, and past the ends.
        const { X, Y } = targets(rng, inv, 4000, 0.6, 1);
        const q = fromNodes(inv, X, Y);
        settled += q.settled;
        for (let i = 0; i < X.length; i++) {
          if (q.isLeft[i]) continue;
          scanInvert(inv, X[i]!, Y[i]!);
          const e = Math.max(Math.abs(inv.best[0]! - q.S[i]!), Math.abs(inv.best[1]! - q.t[i]!)) / span;
          if (!(e < 1e-6)) disagree++;
          else worst = Math.max(worst, e);
        }
      }
      expect({ name, disagree, worst: worst < 1e-12 ? "< 1e-12" : worst, some: settled > 1000 }).toEqual({
        name,
        disagree: 0,
        worst: "< 1e-12",
        some: true,
      });
    }
  });

  // The bench's flights settle 99.99% or more from the nodes (docs/performance.md); these random
  // ones wiggle enough that the beams' caustic comes within the swath, where cells cannot vouch.
  it("settle most points of a swath, and the batch takes their answers", () => {
    const rng = seededRng(97, 2);
    for (const [name, turn, crab] of kinds.filter(([, turn]) => turn < 2)) {
      const inv = built(rng, 20, turn, crab);
      const { X, Y } = targets(rng, inv, 4000, 0.2, 0);
      const q = fromNodes(inv, X, Y);
      const S = new Float64Array(X.length),
        t = new Float64Array(X.length);
      invertInto(inv, X, Y, S, t);
      let differ = 0;
      for (let i = 0; i < X.length; i++) if (!q.isLeft[i] && !(S[i] === q.S[i] && t[i] === q.t[i])) differ++;
      expect({ name, settled: q.settled > 0.5 * X.length, differ }).toEqual({ name, settled: true, differ: 0 });
    }
  });

  // Chebyshev's method is third order only with the beam's second derivative right, which takes
  // the track's turn's slope per unit of S: on a strip in pixels (|P'| = 0.02) or at 50 ground
  // units per S it was once off by |P'|, and the step second order (C grew tenfold a decade).
  it("take a third-order first step at any ground speed along S: a guess 10 x nearer leaves 1000 x less", () => {
    const rng = seededRng(97, 3);
    for (const [name, turn, crab] of kinds)
      for (const speed of [0.02, 1, 50]) {
        const inv = randomInverse(rng, 12, turn, crab, speed);
        const fall = stepErrorFall(rng, inv);
        // A third-order step's error falls 1000 x, a second-order one's 100 x.
        expect({ name, speed, third: fall > 400 }).toEqual({ name, speed, third: true });
      }
  });

  // The bilinear guess errs by the second derivatives times a cell squared; half the corners'
  // first-order expansions, blended alike, err by as much the other way, so the mean's error is
  // third order (docs/performance.md). Seen through one step, whose error is the cube of the guess's.
  it("start from the corners' expansions where they help: one step then leaves far less", () => {
    const rng = seededRng(97, 4);
    for (const [name, turn, crab] of kinds.filter(([, , crab]) => crab !== "constant")) {
      const inv = built(rng, 12, turn, crab);
      const table = inv.nodes!;
      const { X, Y } = targets(rng, inv, 2000, 0.2, 0);
      const oneStep = (expand: boolean) => {
        const tb = {
          ...table,
          expand,
          done: Infinity,
          cells: table.cells.map((c, i) => (i % CELL_NUMBERS === 2 ? Infinity : c)),
        };
        const n = X.length,
          S = new Float64Array(n).fill(NaN),
          t = new Float64Array(n).fill(NaN);
        (crab === "wind" ? nodeRunWind : nodeRun)(tb, inv, inv.path, X, Y, S, t, 0, n, new Int32Array(n));
        const errors: number[] = [];
        for (let i = 0; i < n; i++) {
          if (!(S[i] === S[i])) continue;
          scanInvert(inv, X[i]!, Y[i]!);
          errors.push(Math.max(Math.abs(inv.best[0]! - S[i]!), Math.abs(inv.best[1]! - t[i]!)));
        }
        errors.sort((a, b) => a - b);
        return errors[Math.floor(0.9 * errors.length)]!;
      };
      const [bilinear, expanded] = [oneStep(false), oneStep(true)];
      expect({ name, expand: table.expand, better: expanded < bilinear / 100 }).toEqual({
        name,
        expand: true,
        better: true,
      });
    }
  });

  // Chebyshev's step vanishes at the root and also where its curvature term cancels its Newton
  // part, away from any root: a small step there says nothing of how near the root is, so the
  // steps end on the Newton part f / f' under the limit. Real tables have such starts on curves
  // through a few vouching cells, where the beams draw together (docs/performance.md, "On S alone").
  it("settle no point from a guess where the step cancels itself away from the root", () => {
    const rng = seededRng(97, 5);
    for (const [name, turn, crab] of kinds) {
      let found = 0,
        wrong = 0;
      for (let trial = 0; trial < 4; trial++) {
        const inv = randomInverse(rng, 12, turn, crab);
        const { S0, S1, at } = inv.path,
          span = S1 - S0;
        for (let p = 0; p < 20; p++) {
          const S = S0 + rng.uniform(0.1, 0.9) * span,
            t = rng.uniform(-0.5, 0.5) * span;
          const g = cancellingGuess(inv, S, t);
          if (!g) continue;
          found++;
          // A limit as a table's done (1e-6 of the span); a point settled must lie on the beam of its S, at its t.
          const q = fromGuess(inv, g.X, g.Y, g.Sg, 1e-6 * span);
          pathAt(inv.path, q.S);
          const miss = Math.hypot(at[0]! + q.t * at[1]! - g.X, at[2]! + q.t * at[3]! - g.Y);
          if (q.S === q.S && !(miss <= 1e-9 * span)) wrong++;
        }
      }
      expect({ name, found: found > 5, wrong }).toEqual({ name, found: true, wrong: 0 });
    }
  });
});
