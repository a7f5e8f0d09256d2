import { readFileSync, writeFileSync } from "node:fs";
import { fileURLToPath } from "node:url";
import { describe, expect, it } from "vitest";
import { fitLing1978 } from "../../src/geometry";
import { parabola } from "../../src/sim";

// The paper's synthetic test: y = 0.1 x^2, controls at x = 0, 0.5, 1; x = 0.1..1, t = 0..1.
// The whole error table is a golden file; regenerate with `npm run golden` (REGEN=1), never by hand.
const golden = fileURLToPath(new URL("../fixtures/parabola-errors.json", import.meta.url));

function errorTable() {
  const p = parabola(0.1);
  const fit = fitLing1978(p.controls([0, 0.5, 1]), { k: 1 });
  const rows: { x: number; t: number; error: number }[] = [];
  for (let i = 1; i <= 10; i++) {
    for (let j = 0; j <= 5; j++) {
      const x = i / 10,
        t = (2 * j) / 10;
      const truth = p.point(x, t);
      const q = fit.toMap(p.arcLength(x), t);
      rows.push({ x, t, error: Math.hypot(q.X - truth.X, q.Y - truth.Y) });
    }
  }
  return rows;
}

describe("ling1978 on the paper's parabola", () => {
  const rows = errorTable();
  const max = (f: (r: (typeof rows)[number]) => boolean) => Math.max(...rows.filter(f).map((r) => r.error));

  it("max error <= 6e-4 (the equations give 5.3e-4 at t = 1, not the paper's 1e-4)", () => {
    expect(max(() => true)).toBeLessThanOrEqual(6e-4);
    expect(max(() => true)).toBeGreaterThan(4e-4);
  });
  it("error <= 3e-5 on the path (t = 0) and <= 2.5e-4 for t <= 0.4", () => {
    expect(max((r) => r.t === 0)).toBeLessThanOrEqual(3e-5);
    expect(max((r) => r.t <= 0.4 + 1e-12)).toBeLessThanOrEqual(2.5e-4);
  });
  it("matches the golden error table", () => {
    if (process.env.REGEN === "1") {
      writeFileSync(golden, JSON.stringify(rows, null, 1) + "\n");
    }
    const stored = JSON.parse(readFileSync(golden, "utf8")) as typeof rows;
    expect(stored).toHaveLength(rows.length);
    rows.forEach((r, i) => {
      expect(stored[i]!.x).toBe(r.x);
      expect(stored[i]!.t).toBe(r.t);
      expect(Math.abs(stored[i]!.error - r.error)).toBeLessThanOrEqual(1e-12);
    });
  });
});
