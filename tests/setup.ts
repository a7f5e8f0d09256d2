import { expect } from "vitest";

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
  interface Matchers<T = unknown> {
    toBeNearPoint(expected: NearPoint, tol: number): T;
  }
}
