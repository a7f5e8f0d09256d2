import fc from "fast-check";
import { describe, expect, it } from "vitest";
import { FitError, fitFlightpath, fitLing1978, type Control, type Transform } from "../../src/geometry";
import { circle, realistic130km, simulateFlight, turnInWindOffLine, wandering7, type Scenario } from "../../src/sim";
import { table1Controls, table1Tests } from "../fixtures/ling1978";

const DEG = Math.PI / 180;
type Details = {
  k: { value: number; sd: number; source: string };
  crab: { degrees: number; sdDegrees: number; source: string };
  controls: { id: string; residual: number; leaveOneOut: number }[];
};
const details = (f: Transform) => f.diagnostics.details as unknown as Details;

/** Errors against the simulator's exact truth over a case's targets. */
function errors(f: Transform, sc: Scenario) {
  const e = sc.targets.map((p, i) => {
    const q = f.toMap(p.S, p.t);
    return Math.hypot(q.X - sc.truth[i]!.X, q.Y - sc.truth[i]!.Y);
  });
  return { max: Math.max(...e), rms: Math.sqrt(e.reduce((s, x) => s + x * x, 0) / e.length) };
}

/** A straight flight in a steady crosswind: exact controls on and off the line, exact targets. */
function crabbedStraight(heading: number, crabDeg: number) {
  const V = 0.1;
  const wind = { X: -Math.sin(heading) * V * Math.tan(crabDeg * DEG), Y: Math.cos(heading) * V * Math.tan(crabDeg * DEG) };
  const flight = simulateFlight({ heading, airspeed: V, wind, manoeuvres: [{ kind: "straight", duration: 1300 }] });
  const at = [[5, 0], [30, 0], [55, 0], [80, 0], [110, 0], [20, 15], [45, -15], [70, 15], [95, -15]] as const;
  const controls: Control[] = at.map(([S, t], i) => ({ id: `C${i}`, S, t, ...flight.toMap(S, t) }));
  return { flight, controls };
}

describe("flightpath: exact cases", () => {
  it("is exact (1e-9 relative) on a straight crabbed flight and recovers k and the crab", () => {
    for (const heading of [0, 1, Math.PI / 2, 2.5, -2]) {
      const { flight, controls } = crabbedStraight(heading, 3.4);
      const f = fitFlightpath(controls);
      const d = details(f);
      expect(d.k.source).toBe("estimated");
      expect(Math.abs(d.k.value - 1)).toBeLessThan(1e-9);
      // The simulator's crab: track minus heading, atan(W/V) for a square crosswind.
      expect(Math.abs(d.crab.degrees * DEG - flight.crabAt(0))).toBeLessThan(1e-9);
      for (const [S, t] of [[10, 25], [60, -25], [100, 12]] as const) {
        const q = f.toMap(S, t), truth = flight.toMap(S, t);
        expect(Math.hypot(q.X - truth.X, q.Y - truth.Y) / 130).toBeLessThan(1e-9);
      }
    }
  });

  it("with controls on the line only, says k and crab are not constrained", () => {
    const { controls } = crabbedStraight(0, 3.4);
    const f = fitFlightpath(controls.filter((c) => c.t === 0));
    expect(details(f).k.source).toBe("assumed");
    expect(f.diagnostics.warnings.join(" ")).toMatch(/not constrained/);
  });

  it("on the paper's Table 1 stays within 0.1 units of ling1978", () => {
    const f = fitFlightpath(table1Controls), g = fitLing1978(table1Controls);
    for (const p of table1Tests) {
      const a = f.toMap(p.S, p.t), b = g.toMap(p.S, p.t);
      expect(Math.hypot(a.X - b.X, a.Y - b.Y)).toBeLessThan(0.1);
    }
  });

  it("on the constant-bank circle errs far less than 1 km where ling1978 cannot fit at all", () => {
    const sc = circle({ seed: 3 });
    expect(() => fitLing1978(sc.controls)).toThrow(/does not increase/);
    // Measured: max 0.085-0.089 km over seeds 1-4 (target swath +-25 km, radius 58 km).
    expect(errors(fitFlightpath(sc.controls), sc).max).toBeLessThan(0.15);
  });

  it("beats ling1978 on wandering flights without wind or noise (7 controls)", () => {
    // Measured over seeds 1-3 (development): max-error ratios 0.47, 0.73, 0.12. Here other seeds.
    for (const seed of [5, 6, 7, 8]) {
      const sc = wandering7({ seed });
      const ours = errors(fitFlightpath(sc.controls), sc), theirs = errors(fitLing1978(sc.controls), sc);
      expect(ours.max).toBeLessThan(theirs.max);
    }
  });

  it("estimates the crab on a realistic 130 km strip with 4 controls off the line", () => {
    for (const seed of [31, 32, 33]) {
      const sc = realistic130km({ seed, heading: 0.7, controlsOffLine: true });
      const f = fitFlightpath(sc.controls);
      const d = details(f);
      expect(d.crab.source).toBe("estimated");
      expect(Math.abs(d.crab.degrees - 3.4)).toBeLessThan(1);
      expect(Math.abs(d.k.value - 1)).toBeLessThan(0.03);
      const online = sc.controls.filter((c) => Math.abs(c.t) < 1);
      const rotated = online.map((c) => ({ ...c, X: c.X * Math.cos(0.7) + c.Y * Math.sin(0.7), Y: -c.X * Math.sin(0.7) + c.Y * Math.cos(0.7) }));
      const ling = fitLing1978(rotated);
      const lingErr = errors(
        { ...ling, toMap: (S: number, t: number) => { const p = ling.toMap(S, t); return { X: p.X * Math.cos(0.7) - p.Y * Math.sin(0.7), Y: p.X * Math.sin(0.7) + p.Y * Math.cos(0.7), extrapolated: p.extrapolated }; } },
        sc,
      );
      expect(errors(f, sc).rms).toBeLessThan(0.6 * lingErr.rms);
    }
  });
});

/** The simulator's turn in wind with controls off the line, and its wind as a fraction of the airspeed. */
function turnInWindOffLineCase(seed: number, noiseKm: number, heading: number) {
  const sc = turnInWindOffLine({ seed, noiseKm, heading, targets: 200 });
  return { ...sc, wind: { X: sc.meta.wind.X / sc.meta.airspeed, Y: sc.meta.wind.Y / sc.meta.airspeed } };
}

describe("flightpath: a crab that turns with the flight (steady wind)", () => {
  it("estimates the wind on a turn and beats one crab angle several times over", () => {
    // Measured on seeds 1-10 (development): RMS 0.21 km with the wind, 1.09 km with one crab; here others.
    let windSq = 0, constSq = 0;
    for (const seed of [301, 302, 303]) {
      const sc = turnInWindOffLineCase(seed, 0, seed);
      const f = fitFlightpath(sc.controls, { skipLeaveOneOut: true });
      const w = (f.diagnostics.details as { wind?: { ratio: number; towardDegrees: number } }).wind!;
      expect(w).toBeDefined();
      expect(Math.abs(w.ratio - Math.hypot(sc.wind.X, sc.wind.Y))).toBeLessThan(0.02);
      const toward = (Math.atan2(sc.wind.Y, sc.wind.X) * 180) / Math.PI;
      expect(Math.abs(((w.towardDegrees - toward + 540) % 360) - 180)).toBeLessThan(10);
      windSq += errors(f, sc).rms ** 2;
      constSq += errors(fitFlightpath(sc.controls, { skipLeaveOneOut: true, crabModel: "constant" }), sc).rms ** 2;
    }
    expect(Math.sqrt(windSq)).toBeLessThan(0.4 * Math.sqrt(constSq));
  });

  it("keeps one crab angle on a straight flight, and the wind model inverts", () => {
    const { controls } = crabbedStraight(0.4, 3);
    expect((fitFlightpath(controls, { skipLeaveOneOut: true }).diagnostics.details as { wind?: unknown }).wind).toBeUndefined();
    const sc = turnInWindOffLineCase(7, 0.1, 2);
    const f = fitFlightpath(sc.controls, { skipLeaveOneOut: true });
    for (const p of sc.targets.slice(0, 20)) {
      const q = f.toMap(p.S, p.t), back = f.toImage(q.X, q.Y);
      expect(Math.abs(back.S - p.S) / 130).toBeLessThan(1e-9);
      expect(Math.abs(back.t - p.t) / 130).toBeLessThan(1e-9);
    }
    // The batch form takes the same wind.
    const S = Float64Array.from(sc.targets, (p) => p.S), t = Float64Array.from(sc.targets, (p) => p.t);
    const X = new Float64Array(S.length), Y = new Float64Array(S.length);
    f.toMapInto(S, t, X, Y);
    sc.targets.forEach((p, i) => expect({ X: X[i]!, Y: Y[i]! }).toBeNearPoint(f.toMap(p.S, p.t), 1e-12));
  });
});

describe("flightpath: the arc-length path", () => {
  it("is exact on a straight crabbed flight and recovers k and the crab", () => {
    for (const heading of [0, 2.2, -1]) {
      const { flight, controls } = crabbedStraight(heading, 3.4);
      const f = fitFlightpath(controls, { path: "arc", skipLeaveOneOut: true });
      expect(details(f).k.value).toBeCloseTo(1, 9);
      expect(Math.abs(details(f).crab.degrees * DEG - flight.crabAt(0))).toBeLessThan(1e-9);
      for (const [S, t] of [[10, 25], [60, -25], [100, 12]] as const) {
        const q = f.toMap(S, t), truth = flight.toMap(S, t);
        expect(Math.hypot(q.X - truth.X, q.Y - truth.Y) / 130).toBeLessThan(1e-9);
      }
    }
  });

  it("follows a constant-bank circle to a few metres (S is distance flown, and the heading is linear in it)", () => {
    // Measured: max 1.5e-6 km on seed 3; the spline path gives 0.088 km there.
    const sc = circle({ seed: 4 });
    const f = fitFlightpath(sc.controls, { path: "arc", skipLeaveOneOut: true });
    expect(errors(f, sc).max).toBeLessThan(1e-3);
  });

  it("auto picks by leave-one-out: the arc on exact cases, and never much worse than the spline on noisy ones", () => {
    let arcs = 0, autoMax = 0, splineMax = 0;
    for (const seed of [251, 252, 253, 254, 255, 256]) {
      const sc = wandering7({ seed });
      const auto = fitFlightpath(sc.controls);
      if ((auto.diagnostics.details as { path: string }).path === "arc") arcs++;
      autoMax += errors(auto, sc).max;
      splineMax += errors(fitFlightpath(sc.controls, { path: "spline" }), sc).max;
    }
    expect(arcs).toBeGreaterThanOrEqual(1);
    expect(autoMax).toBeLessThan(splineMax);
    let autoSq = 0, splineSq = 0;
    for (const seed of [201, 202, 203, 204, 205, 206]) {
      const sc = realistic130km({ seed, heading: seed, controlsOffLine: true });
      autoSq += errors(fitFlightpath(sc.controls), sc).rms ** 2;
      splineSq += errors(fitFlightpath(sc.controls, { path: "spline" }), sc).rms ** 2;
    }
    expect(Math.sqrt(autoSq)).toBeLessThan(1.1 * Math.sqrt(splineSq));
  });

  it("is rotation and translation equivariant and inverts to 1e-9", () => {
    fc.assert(
      fc.property(fc.integer({ min: 1, max: 500 }), fc.double({ min: -3, max: 3, noNaN: true }), fc.double({ min: 0, max: 1, noNaN: true }), fc.double({ min: -25, max: 25, noNaN: true }), (seed, rot, u, t) => {
        const sc = wandering7({ seed, targets: 1 });
        const move = (X: number, Y: number) => ({ X: X * Math.cos(rot) - Y * Math.sin(rot) + 40, Y: X * Math.sin(rot) + Y * Math.cos(rot) - 7 });
        const a = fitFlightpath(sc.controls, { path: "arc", skipLeaveOneOut: true });
        const b = fitFlightpath(sc.controls.map((c) => ({ ...c, ...move(c.X, c.Y) })), { path: "arc", skipLeaveOneOut: true });
        const S = a.range[0] + u * (a.range[1] - a.range[0]);
        const pa = a.toMap(S, t), pb = b.toMap(S, t), want = move(pa.X, pa.Y);
        expect(Math.hypot(pb.X - want.X, pb.Y - want.Y) / 130).toBeLessThan(1e-9);
        const back = a.toImage(pa.X, pa.Y);
        expect(Math.abs(back.S - S) / 130).toBeLessThan(1e-9);
        expect(Math.abs(back.t - t) / 130).toBeLessThan(1e-9);
      }),
      { numRuns: 30 },
    );
  });
});

describe("flightpath: diagnostics and refusals", () => {
  it("gives each control a leave-one-out error that carries its own blunder", () => {
    const sc = realistic130km({ seed: 41, heading: 2, controlsOffLine: true });
    const good = details(fitFlightpath(sc.controls)).controls;
    const bad = details(fitFlightpath(sc.controls.map((c, i) => (i === 4 ? { ...c, Y: c.Y + 3 } : c)))).controls;
    expect(good).toHaveLength(9);
    for (const c of [...good, ...bad]) expect(Number.isFinite(c.leaveOneOut)).toBe(true);
    // Left out, the control's own position plays no part in its prediction: the 3 km shows whole.
    expect(Math.abs(bad[4]!.leaveOneOut - 3)).toBeLessThanOrEqual(good[4]!.leaveOneOut + 1e-9);
  });

  it("names a control that disagrees with the rest, where the controls have redundancy to tell", () => {
    // Measured on seeds 1000-1079 (development): 2 false alarms in 80, 5 km blunders found 70 in 80.
    let found = 0, alarms = 0;
    const seeds = [401, 402, 403, 404, 405, 406, 407, 408, 409, 410];
    for (const seed of seeds) {
      const sc = realistic130km({ seed, heading: seed, controlsOffLine: true, targets: 1 });
      const j = seed % sc.controls.length;
      const bad = sc.controls.map((c, i) => (i === j ? { ...c, Y: c.Y + 5 } : c));
      const said = (cs: readonly Control[]) => fitFlightpath(cs, { skipLeaveOneOut: true }).diagnostics.warnings.join(" ");
      if (said(bad).includes(`control ${sc.controls[j]!.id} disagrees`)) found++;
      if (said(sc.controls).includes("disagrees")) alarms++;
      expect((fitFlightpath(sc.controls, { skipLeaveOneOut: true }).diagnostics.details as { checked: boolean }).checked).toBe(true);
    }
    expect(found).toBeGreaterThanOrEqual(7);
    expect(alarms).toBeLessThanOrEqual(2);
    // Controls on the line only interpolate: nothing to check one against the others.
    const line = realistic130km({ seed: 411, heading: 1, controlsOffLine: false, targets: 1 });
    expect((fitFlightpath(line.controls, { skipLeaveOneOut: true }).diagnostics.details as { checked: boolean }).checked).toBe(false);
  });

  it("refuses all controls at one S and a bad k", () => {
    const cs = [{ id: "a", S: 1, t: 0, X: 0, Y: 0 }, { id: "b", S: 1, t: 5, X: 0, Y: 5 }];
    expect(() => fitFlightpath(cs)).toThrow(FitError);
    expect(() => fitFlightpath(cs)).toThrow(/two or more different S/);
    expect(() => fitFlightpath(table1Controls, { k: -1 })).toThrow(/k must be a positive number/);
  });
  it("accepts several controls at one S (a cross-track pair) and fits in least squares", () => {
    const { controls } = crabbedStraight(0.3, 2);
    const pair = [...controls, { ...controls[1]!, id: "P", t: 20, ...crabbedStraight(0.3, 2).flight.toMap(30, 20) }];
    const f = fitFlightpath(pair);
    expect(details(f).crab.source).toBe("estimated");
    expect(Math.abs(details(f).k.value - 1)).toBeLessThan(1e-8);
  });
});

describe("flightpath: properties", () => {
  const caseArb = fc.record({
    seed: fc.integer({ min: 1, max: 1000 }),
    heading: fc.double({ min: -Math.PI, max: Math.PI, noNaN: true }),
    off: fc.boolean(),
  });

  it("rotating and translating a whole case moves every answer with it (1e-9 of the case's scale)", () => {
    fc.assert(
      fc.property(caseArb, fc.double({ min: -3, max: 3, noNaN: true }), fc.double({ min: -500, max: 500, noNaN: true }), ({ seed, heading, off }, rot, shift) => {
        const sc = realistic130km({ seed, heading, controlsOffLine: off, targets: 5 });
        const move = (X: number, Y: number) => ({ X: X * Math.cos(rot) - Y * Math.sin(rot) + shift, Y: X * Math.sin(rot) + Y * Math.cos(rot) - shift });
        const a = fitFlightpath(sc.controls, { skipLeaveOneOut: true });
        const b = fitFlightpath(sc.controls.map((c) => ({ ...c, ...move(c.X, c.Y) })), { skipLeaveOneOut: true });
        for (const p of sc.targets) {
          const pa = a.toMap(p.S, p.t), pb = b.toMap(p.S, p.t), want = move(pa.X, pa.Y);
          expect(Math.hypot(pb.X - want.X, pb.Y - want.Y) / 130).toBeLessThan(1e-9);
        }
      }),
      { numRuns: 40 },
    );
  });

  it("inverts to 1e-9 relative over the swath, any heading, U-turns included", () => {
    fc.assert(
      fc.property(caseArb, fc.double({ min: 0, max: 1, noNaN: true }), fc.double({ min: -25, max: 25, noNaN: true }), ({ seed, heading, off }, u, t) => {
        const sc = realistic130km({ seed, heading, controlsOffLine: off, targets: 1 });
        const f = fitFlightpath(sc.controls, { skipLeaveOneOut: true });
        const S = f.range[0] + u * (f.range[1] - f.range[0]);
        const p = f.toMap(S, t), q = f.toImage(p.X, p.Y);
        expect(Math.abs(q.S - S) / 130).toBeLessThan(1e-9);
        expect(Math.abs(q.t - t) / 130).toBeLessThan(1e-9);
      }),
      { numRuns: 60 },
    );
  });

  it("never yields NaN for valid controls", () => {
    fc.assert(
      fc.property(
        fc.array(fc.record({ S: fc.double({ min: -100, max: 100, noNaN: true }), t: fc.double({ min: -30, max: 30, noNaN: true }), X: fc.double({ min: -100, max: 100, noNaN: true }), Y: fc.double({ min: -100, max: 100, noNaN: true }) }), { minLength: 2, maxLength: 8 }),
        fc.double({ min: -150, max: 150, noNaN: true }),
        fc.double({ min: -30, max: 30, noNaN: true }),
        (raw, S, t) => {
          const cs = raw.map((c, i) => ({ ...c, id: `C${i}` }));
          let f: Transform;
          try {
            f = fitFlightpath(cs, { skipLeaveOneOut: true });
          } catch (e) {
            expect(e).toBeInstanceOf(FitError);
            return;
          }
          const p = f.toMap(S, t);
          expect(Number.isFinite(p.X) && Number.isFinite(p.Y)).toBe(true);
        },
      ),
      { numRuns: 300 },
    );
  });
});

describe("flightpath: the arc path on noisy strips", () => {
  it("auto takes the arc, its heading roughness chosen by restricted likelihood, and beats the spline", () => {
    // Measured on seeds 2001-2030 (development): exact-target RMS 0.217 km (arc) vs 0.27 (spline).
    let autoSq = 0, splineSq = 0;
    for (const seed of [601, 602, 603, 604, 605, 606]) {
      const sc = realistic130km({ seed, heading: seed, controlsOffLine: true });
      const exact = { ...sc, targets: sc.exact.targets };
      const auto = fitFlightpath(sc.controls);
      const d = auto.diagnostics.details as { path: string; arcSmoothing?: number };
      expect(d.path).toBe("arc");
      expect(d.arcSmoothing).toBeGreaterThan(0);
      autoSq += errors(auto, exact).rms ** 2;
      splineSq += errors(fitFlightpath(sc.controls, { path: "spline" }), exact).rms ** 2;
    }
    // Here: 0.231 vs 0.289 km.
    expect(Math.sqrt(autoSq / 6)).toBeLessThan(0.9 * Math.sqrt(splineSq / 6));
  });
});

describe("flightpath: inverse beyond the fitted path", () => {
  it("inverts map points many S-spans past either end (extrapolated, flagged), spline, arc and wind", () => {
    const sc = realistic130km({ seed: 42, heading: 2.5, controlsOffLine: true, targets: 1 });
    const wind = turnInWindOffLine({ seed: 42, heading: 1, targets: 1 });
    const fits = [
      fitFlightpath(sc.controls, { path: "spline", skipLeaveOneOut: true }),
      fitFlightpath(sc.controls, { path: "arc", skipLeaveOneOut: true }),
      fitFlightpath(wind.controls, { skipLeaveOneOut: true }),
    ];
    expect((fits[2]!.diagnostics.details as { wind?: unknown }).wind).toBeDefined();
    for (const f of fits) {
      const [S0, S1] = f.range, span = S1 - S0;
      for (const S of [S0 - 5 * span, S0 - 1.5 * span, S1 + 1.2 * span, S1 + 10 * span]) {
        for (const t of [-25, 0, 25]) {
          const p = f.toMap(S, t), q = f.toImage(p.X, p.Y);
          expect(q.extrapolated).toBe(true);
          // Relative to the distance from the path's middle: the extension is a straight line.
          const scale = Math.abs(S - 0.5 * (S0 + S1)) + span;
          expect(Math.abs(q.S - S) / scale).toBeLessThan(1e-9);
          expect(Math.abs(q.t - t) / scale).toBeLessThan(1e-9);
        }
      }
      const X = Float64Array.of(f.toMap(S1 + 3 * span, 10).X), Y = Float64Array.of(f.toMap(S1 + 3 * span, 10).Y);
      const Sb = new Float64Array(1), tb = new Float64Array(1), flags = new Uint8Array(1);
      f.toImageInto(X, Y, Sb, tb, flags);
      expect(flags[0]).toBe(1);
      expect(Math.abs(Sb[0]! - (S1 + 3 * span)) / (4 * span)).toBeLessThan(1e-9);
    }
  });
});

/** A straight flight whose crosswind strengthens steadily: crab 1 deg at take-off, 6 at landing. */
function driftingCrab(heading: number) {
  const V = 0.1;
  const wind = (deg: number) => ({ X: -Math.sin(heading) * V * Math.tan(deg * DEG), Y: Math.cos(heading) * V * Math.tan(deg * DEG) });
  const flight = simulateFlight({ heading, airspeed: V, wind: wind(1), windEnd: wind(6), manoeuvres: [{ kind: "straight", duration: 1300 }] });
  const at = [[5, 0], [30, 0], [55, 0], [80, 0], [110, 0], [20, 15], [45, -15], [70, 15], [95, -15]] as const;
  return { flight, controls: at.map(([S, t], i) => ({ id: `C${i}`, S, t, ...flight.toMap(S, t) })) };
}
const maxError = (f: Transform, flight: ReturnType<typeof simulateFlight>) => {
  let max = 0;
  for (let S = 5; S <= 110; S += 5) for (const t of [-25, 0, 25]) {
    const p = f.toMap(S, t), q = flight.toMap(S, t);
    max = Math.max(max, Math.hypot(p.X - q.X, p.Y - q.Y));
  }
  return max;
};

describe("flightpath: a crab linear in S", () => {
  type CrabDetails = { crabModel: string; linearCrab?: { degreesAtEnds: number[] }; crabChoice?: { chosen: string; looRms: { constant: number; linear: number } } };
  it("follows a steadily changing crab on exact controls, and auto chooses it by leave-one-out", () => {
    // Measured: max 0.76 km with one crab angle, 0.071 km linear; crab at the ends within 0.012 deg.
    const { flight, controls } = driftingCrab(0.6);
    const lin = fitFlightpath(controls, { crabModel: "linear" });
    const d = lin.diagnostics.details as CrabDetails;
    expect(d.crabModel).toBe("linear");
    expect(Math.abs(d.linearCrab!.degreesAtEnds[0]! - flight.crabAt(flight.timeAt(5)) / DEG)).toBeLessThan(0.1);
    expect(Math.abs(d.linearCrab!.degreesAtEnds[1]! - flight.crabAt(flight.timeAt(110)) / DEG)).toBeLessThan(0.1);
    expect(maxError(lin, flight)).toBeLessThan(0.15);
    expect(maxError(fitFlightpath(controls, { crabModel: "constant" }), flight)).toBeGreaterThan(0.5);
    const auto = fitFlightpath(controls).diagnostics.details as CrabDetails;
    expect(auto.crabModel).toBe("linear");
    expect(auto.crabChoice!.chosen).toBe("linear");
    expect(auto.crabChoice!.looRms.linear).toBeLessThan(auto.crabChoice!.looRms.constant);
    // Without leave-one-out there is nothing to judge by: one crab angle.
    expect((fitFlightpath(controls, { skipLeaveOneOut: true }).diagnostics.details as CrabDetails).crabModel).toBe("constant");
    // On the line only nothing constrains it.
    const line = controls.filter((c) => c.t === 0);
    expect((fitFlightpath(line, { crabModel: "linear" }).diagnostics.details as CrabDetails).crabModel).toBe("constant");
  });

  it("inverts to 1e-9 and maps in batch as point by point", () => {
    const { controls } = driftingCrab(-2);
    const f = fitFlightpath(controls, { crabModel: "linear", skipLeaveOneOut: true });
    const S = Float64Array.of(3, 20, 57.5, 90, 112, -400, 900), t = Float64Array.of(-25, 10, 0, 24, -5, 20, -20);
    const X = new Float64Array(7), Y = new Float64Array(7);
    f.toMapInto(S, t, X, Y);
    S.forEach((s, i) => {
      expect({ X: X[i]!, Y: Y[i]! }).toBeNearPoint(f.toMap(s, t[i]!), 1e-12);
      const back = f.toImage(X[i]!, Y[i]!);
      expect(Math.abs(back.S - s) / 130).toBeLessThan(1e-9);
      expect(Math.abs(back.t - t[i]!) / 130).toBeLessThan(1e-9);
    });
  });

  it("on noisy strips helps where the crab drifts and seldom fires where it does not", () => {
    // Measured on seeds 3001-3060 (development): see LINEAR_CRAB_LOO_ADVANTAGE. Here 0.327 vs
    // 0.336 km (linear in 2 of 10: leave-one-out on 9 controls is a cautious judge); on
    // steady-crab strips linear in none of 10.
    let autoSq = 0, constSq = 0, alarms = 0;
    for (const seed of [621, 622, 623, 624, 625, 626, 627, 628, 629, 630]) {
      const sc = realistic130km({ seed, heading: seed, controlsOffLine: true, crabDeg: 1, crabEndDeg: 6 });
      const exact = { ...sc, targets: sc.exact.targets };
      autoSq += errors(fitFlightpath(sc.controls), exact).rms ** 2;
      constSq += errors(fitFlightpath(sc.controls, { crabModel: "constant" }), exact).rms ** 2;
      const steady = realistic130km({ seed, heading: seed, controlsOffLine: true });
      if ((fitFlightpath(steady.controls).diagnostics.details as CrabDetails).crabModel === "linear") alarms++;
    }
    expect(Math.sqrt(autoSq)).toBeLessThan(Math.sqrt(constSq));
    expect(alarms).toBeLessThanOrEqual(1);
  });
});
