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
 * The error of one step, in S or t in units of the span, from a guess of S off the answer (S, t)
 * by eps u of the span (the loops guess S alone); NaN where the step leaves it. A table of one cell
 * around the point, its corners all at the guess with zero gradients, lets any first step end the steps.
 */
function firstStepError(inv: InverseState, S: number, t: number, u: number, eps: number): number {
  const { S0, S1, at } = inv.path,
    span = S1 - S0;
  pathAt(inv.path, S);
  const X = new Float64Array([at[0]! + t * at[1]!]),
    Y = new Float64Array([at[2]! + t * at[3]!]);
  const Sg = S + eps * span * u;
  const table = {
    ...{ x0: X[0]! - 0.5, y0: Y[0]! - 0.5, perUnit: 1, nx: 1, ny: 1, done: 0, expand: false },
    ...{
      nodes: [0, 1, 2, 3].flatMap(() => [Sg, 0, 0]),
      cells: [Infinity, Infinity, Infinity, -Infinity, Infinity],
    },
  };
  const So = new Float64Array(1),
    to = new Float64Array(1);
  const run = inv.wx === inv.wx ? nodeRunWind : nodeRun;
  if (run(table, inv, inv.path, X, Y, So, to, 0, 1, new Int32Array(1)) > 0) return NaN;
  return Math.max(Math.abs(So[0]! - S), Math.abs(to[0]! - t)) / span;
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
});
