import { expect } from "vitest";
import fc from "fast-check";
import { loadProjections } from "../src/crs";
import { loadInverse, loadModels } from "../src/geometry";

// The app loads proj4, the models but the default and the default's inverse on demand; the tests have them from the
// start, as the command line does.
await Promise.all([loadProjections(), loadModels(), loadInverse()]);

interface NearPoint {
  X: number;
  Y: number;
}

expect.extend({
  /** Both coordinates within `tol` of the expected point. */
  toBeNearPoint(received: NearPoint, expected: NearPoint, tol: number) {
    const dx = Math.abs(received.X - expected.X);
    const dy = Math.abs(received.Y - expected.Y);
    const pass = dx <= tol && dy <= tol;
    return {
      pass,
      message: () =>
        `expected (${received.X}, ${received.Y}) ${pass ? "not " : ""}within ${tol} of (${expected.X}, ${expected.Y}); off by (${dx}, ${dy})`,
    };
  },
});

declare module "vitest" {
  // eslint-disable-next-line @typescript-eslint/no-explicit-any -- must match vitest's declaration
  interface Matchers<T = any> {
    toBeNearPoint(expected: NearPoint, tol: number): T;
  }
}

// Property tests run on a fixed seed so CI is repeatable; FC_SEED=<n> explores other cases.
fc.configureGlobal({ seed: Number(process.env.FC_SEED ?? 1978) });
