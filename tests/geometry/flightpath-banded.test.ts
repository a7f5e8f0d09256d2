import { describe, expect, it } from "vitest";
import { type Control, fitFlightpath, type FlightpathOptions } from "../../src/geometry";
import { denseSystem } from "../../src/geometry/flightpath/system-dense";
import { makeControls, realistic130km, seededRng, turnInWindOffLine, wandering7 } from "../../src/sim";

/**
 * The banded solver and its warm-started leave-one-out refits against the dense cardinal-basis
 * solver with full refits (the code before them, kept as `solver: denseSystem`): the same fit to 1e-9
 * of the case's extent, on every size both can run, in every offset mode.
 */
const REL = 1e-9;

function expectSameFit(controls: readonly Control[], options: FlightpathOptions = {}) {
  const banded = fitFlightpath(controls, options),
    dense = fitFlightpath(controls, { ...options, solver: denseSystem });
  const db = banded.diagnostics.details,
    dd = dense.diagnostics.details;
  const X = controls.map((c) => c.X),
    Y = controls.map((c) => c.Y);
  const extent = Math.hypot(Math.max(...X) - Math.min(...X), Math.max(...Y) - Math.min(...Y));
  const tol = REL * extent;
  // The same choices ...
  expect([db.path, db.crabModel, db.smoothing, db.knots, db.k.sdFrom]).toEqual([
    dd.path,
    dd.crabModel,
    dd.smoothing,
    dd.knots,
    dd.k.sdFrom,
  ]);
  expect(banded.diagnostics.warnings.map((w) => w.replace(/\(condition number [^)]*\)/, ""))).toEqual(
    dense.diagnostics.warnings.map((w) => w.replace(/\(condition number [^)]*\)/, "")),
  );
  // ... the same k and crab, with the same uncertainty (covariance or jackknife) ...
  expect(Math.abs(db.k.value - dd.k.value)).toBeLessThan(REL);
  expect(Math.abs(db.crab.radians - dd.crab.radians)).toBeLessThan(REL);
  for (const [b, d] of [
    [db.k.sd, dd.k.sd],
    [db.crab.sdDegrees, dd.crab.sdDegrees],
  ] as const) {
    if (Number.isNaN(d)) expect(b).toBeNaN();
    else expect(Math.abs(b - d)).toBeLessThan(REL * Math.max(1, Math.abs(d)));
  }
  // ... the same residual and leave-one-out error per control ...
  db.controls.forEach((p, i) => {
    const q = dd.controls[i]!;
    expect(Math.abs(p.residual - q.residual), `residual of ${p.id}`).toBeLessThan(tol);
    if (Number.isNaN(q.leaveOneOut)) expect(p.leaveOneOut).toBeNaN();
    else expect(Math.abs(p.leaveOneOut - q.leaveOneOut), `leave-one-out of ${p.id}`).toBeLessThan(tol);
  });
  // ... and the same mapping over the strip and beyond its ends.
  const S = controls.map((c) => c.S),
    lo = Math.min(...S),
    hi = Math.max(...S);
  let worst = 0;
  for (let k = -2; k <= 22; k++) {
    for (const t of [-25, -5, 0, 12, 25]) {
      const s = lo + ((hi - lo) * k) / 20;
      const p = banded.toMap(s, t),
        q = dense.toMap(s, t);
      worst = Math.max(worst, Math.hypot(p.X - q.X, p.Y - q.Y));
    }
  }
  expect(worst).toBeLessThan(tol);
  return { banded, dense, db };
}

/** n controls on the realistic strip's flight, a third on the line and the rest 15 km either side, 0.1 km picking noise. */
function denseStrip(n: number, seed: number): Control[] {
  const sc = realistic130km({ seed, heading: 0.4, controlsOffLine: true, targets: 0 });
  const at = Array.from({ length: n }, (_, i) => ({ S: 5 + (120 * (i + 0.5)) / n, t: [0, 15, -15][i % 3]! }));
  return makeControls(sc.flight, at, { image: 0.1, map: 0.1 }, seededRng(seed, 2)).controls;
}

describe("flightpath: the banded solver gives the dense solver's fit", () => {
  it("on the realistic 5 + 4 strip (arc path, constant or linear crab by leave-one-out)", () => {
    for (const seed of [3, 4])
      expectSameFit(realistic130km({ seed, heading: 0.4, controlsOffLine: true, targets: 0 }).controls);
  });

  it("with a crab that drifts along track (linear crab, jackknife uncertainty) and a steady wind on a turn", () => {
    const drift = realistic130km({ seed: 5, heading: 1, controlsOffLine: true, crabDeg: 1, crabEndDeg: 6, targets: 0 });
    expect(expectSameFit(drift.controls, { path: "spline", crabModel: "linear" }).db.k.sdFrom).toBe("jackknife");
    const wind = turnInWindOffLine({ seed: 8, noiseKm: 0.1, targets: 0 });
    expect(expectSameFit(wind.controls).db.crabModel).toBe("wind");
  });

  it("with k or the crab given, both given, and controls on the line only", () => {
    const { controls } = realistic130km({ seed: 6, heading: 2, controlsOffLine: true, targets: 0 });
    expectSameFit(controls, { k: 1.01, path: "spline" });
    expectSameFit(controls, { crab: 0.05, path: "spline" });
    expectSameFit(controls, { k: 1, crab: 0.05, path: "spline" });
    expectSameFit(wandering7({ seed: 2, noiseKm: 0.05 }).controls);
  });

  it("with two and three knots, and a disabled control", () => {
    const { flight, controls } = realistic130km({ seed: 7, heading: 0.4, controlsOffLine: true, targets: 0 });
    // Cross-track pairs (a control on the line and one 15 km off it, at one S): a knot each pair.
    const pairs = (S: readonly number[]) =>
      makeControls(
        flight,
        S.flatMap((s, i) => [
          { S: s, t: 0 },
          { S: s, t: i % 2 === 0 ? 15 : -15 },
        ]),
        { image: 0, map: 0.1 },
        seededRng(7, 3),
      ).controls;
    expect(expectSameFit(pairs([10, 110]), { path: "spline" }).db.knots).toBe(2);
    expect(expectSameFit(pairs([10, 60, 110]), { path: "spline" }).db.knots).toBe(3);
    expectSameFit(controls.map((c, i) => (i === 3 ? { ...c, enabled: false } : c)));
  });

  // With a knot at every control the dense solver's order is twice the controls: 60 with leave-one-out
  // and 300 without took 33 s here; 40 and 150 take 4 s.
  it("on 40 noisy controls with leave-one-out, and 150 without", () => {
    expectSameFit(denseStrip(40, 11));
    expectSameFit(denseStrip(150, 12), { skipLeaveOneOut: true });
  }, 600_000);
});
