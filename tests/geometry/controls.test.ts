import { describe, expect, it } from "vitest";
import { type Control, FitError } from "../../src/geometry";
import { prepareControls } from "../../src/geometry/controls";
import { seededRng } from "../../src/sim";

/** The first coincidence as the check over every pair names it: the first control (by S) within tol of an earlier one. */
function bruteForce(controls: Control[]): string | undefined {
  const sorted = [...controls].sort((a, b) => a.S - b.S);
  let extent = 0;
  for (const c of sorted) extent = Math.max(extent, Math.abs(c.X - sorted[0]!.X), Math.abs(c.Y - sorted[0]!.Y));
  const tol = 1e-12 * extent;
  for (let j = 0; j < sorted.length; j++) {
    for (let i = 0; i < j; i++) {
      if (Math.hypot(sorted[j]!.X - sorted[i]!.X, sorted[j]!.Y - sorted[i]!.Y) <= tol) {
        return `control ${sorted[j]!.id}: map point coincides with control ${sorted[i]!.id}`;
      }
    }
  }
  return undefined;
}

describe("prepareControls: coincident map points", () => {
  it("names the pair every-pair comparison names, with points planted near, on, and just outside each other", () => {
    const rng = seededRng(91, 0);
    for (let trial = 0; trial < 200; trial++) {
      const n = 2 + Math.floor(rng.next() * 60),
        offset = trial % 3 === 0 ? 1e7 : 0;
      const controls: Control[] = Array.from({ length: n }, (_, i) => ({
        id: `C${i}`,
        S: rng.uniform(0, 100),
        t: 0,
        X: offset + rng.uniform(0, 100),
        Y: (trial % 5 === 0 ? 0 : 1) * rng.uniform(-50, 50),
      }));
      // Copies of earlier points, moved by 0, by about the tolerance, or by a little more than it.
      for (let k = 0; k < trial % 4; k++) {
        const src = controls[Math.floor(rng.next() * controls.length)]!,
          d = [0, 0.5e-10, 2e-10, 1e-9][k]!;
        controls.push({ id: `D${trial}-${k}`, S: rng.uniform(0, 100), t: 0, X: src.X + d, Y: src.Y - d });
      }
      const want = bruteForce(controls);
      let got: string | undefined;
      try {
        prepareControls(controls, 2, false);
      } catch (e) {
        expect(e).toBeInstanceOf(FitError);
        got = (e as Error).message;
      }
      expect(got, `trial ${trial}`).toBe(want);
    }
  });
});
