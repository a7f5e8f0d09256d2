import fc from "fast-check";
import { describe, expect, it } from "vitest";
import { FitError, fitFlightpath, fitLing1978, type Control, type Transform } from "../../src/geometry";
import { circle, realistic130km, turnInWindOffLine, wandering7 } from "../../src/sim";
import { table1Controls, table1Tests } from "../fixtures/ling1978";
import { crabbedStraight, DEG, details, errors } from "./flightpath-cases";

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
      for (const [S, t] of [
        [10, 25],
        [60, -25],
        [100, 12],
      ] as const) {
        const q = f.toMap(S, t),
          truth = flight.toMap(S, t);
        expect(Math.hypot(q.X - truth.X, q.Y - truth.Y) / 130).toBeLessThan(1e-9);
      }
    }
  });

  it("with controls on the line only, says k and crab are not constrained", () => {
    const { controls } = crabbedStraight(0, 3.4);
    const f = fitFlightpath(controls.filter((c) => c.t === 0));
    expect(details(f).k.source).toBe("assumed");
    expect(f.diagnostics.warnings.join(" ")).toMatch(/not constrained/);
    // Given the crab from the log, only k is unconstrained, and the crab held as given is said.
    const logged = fitFlightpath(
      controls.filter((c) => c.t === 0),
      { crab: (3.4 * Math.PI) / 180 },
    );
    const held = details(logged).cautions.find((c) => c.kind === "not-constrained");
    expect(held?.text).toMatch(
      /^k is not constrained: .* Using k = 1 and the crab as given, 3\.4°, which these controls cannot check/,
    );
    expect(held?.given).toEqual(["crab"]);
    expect(logged.diagnostics.warnings.join(" ")).not.toMatch(/no crab/);
  });

  it("on the paper's Table 1 stays within 0.1 units of ling1978", () => {
    const f = fitFlightpath(table1Controls),
      g = fitLing1978(table1Controls);
    for (const p of table1Tests) {
      const a = f.toMap(p.S, p.t),
        b = g.toMap(p.S, p.t);
      expect(Math.hypot(a.X - b.X, a.Y - b.Y)).toBeLessThan(0.1);
    }
  });

  it("follows the constant-bank circle to under a centimetre where ling1978 cannot fit at all", () => {
    const sc = circle({ seed: 3 });
    expect(() => fitLing1978(sc.controls)).toThrow(/does not increase/);
    // Measured with the default (arc) path: max 4.2e-7 to 4.6e-7 km over seeds 1-5 (swath +-25 km,
    // radius 58 km); the spline path alone gave 0.085-0.089 km.
    expect(errors(fitFlightpath(sc.controls), sc).max).toBeLessThan(1e-5);
  });

  it("passes within centimetres of exact controls, and fits noisy redundant ones in least squares", () => {
    // Measured, wandering 7 exact, seeds 1-5: largest residual 0.8e-5 to 2.0e-5 km (the heading's
    // roughness prior keeps a trace); 130 km 5 + 4 strip with 0.1 km noise: residuals of its order.
    for (const seed of [11, 12, 13]) {
      const exact = details(fitFlightpath(wandering7({ seed }).controls)).controls;
      expect(Math.max(...exact.map((c) => c.residual))).toBeLessThan(1e-4);
      const noisy = details(
        fitFlightpath(realistic130km({ seed, heading: 1, controlsOffLine: true, targets: 1 }).controls),
      ).controls;
      const rms = Math.sqrt(noisy.reduce((a, c) => a + c.residual ** 2, 0) / noisy.length);
      expect(rms).toBeGreaterThan(0.02);
      expect(rms).toBeLessThan(0.3);
    }
  });

  it("beats ling1978 on wandering flights without wind or noise (7 controls)", () => {
    // Measured over seeds 1-3 (development): max-error ratios 0.47, 0.73, 0.12. Here other seeds.
    for (const seed of [5, 6, 7, 8]) {
      const sc = wandering7({ seed });
      const ours = errors(fitFlightpath(sc.controls), sc),
        theirs = errors(fitLing1978(sc.controls), sc);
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
      const rotated = online.map((c) => ({
        ...c,
        X: c.X * Math.cos(0.7) + c.Y * Math.sin(0.7),
        Y: -c.X * Math.sin(0.7) + c.Y * Math.cos(0.7),
      }));
      const ling = fitLing1978(rotated);
      const lingErr = errors(
        {
          ...ling,
          toMap: (S: number, t: number) => {
            const p = ling.toMap(S, t);
            return {
              X: p.X * Math.cos(0.7) - p.Y * Math.sin(0.7),
              Y: p.X * Math.sin(0.7) + p.Y * Math.cos(0.7),
              extrapolated: p.extrapolated,
            };
          },
        },
        sc,
      );
      expect(errors(f, sc).rms).toBeLessThan(0.6 * lingErr.rms);
    }
  });
});

describe("flightpath: diagnostics and refusals", () => {
  it("gives k and the crab an uncertainty that matches their true errors", () => {
    // z = (estimate - truth) / sd over 40 strips. Measured on development seeds 9001-9040: RMS z
    // 0.99 for the crab and 1.36 for k (the jackknife's sd of k a little small); 3 and 4 of 40 beyond 2.
    const zCrab: number[] = [],
      zK: number[] = [];
    for (let seed = 6101; seed <= 6140; seed++) {
      const d = details(
        fitFlightpath(realistic130km({ seed, heading: seed, controlsOffLine: true, targets: 1 }).controls),
      );
      zCrab.push((d.crab.degrees - 3.4) / d.crab.sdDegrees);
      zK.push((d.k.value - 1) / d.k.sd);
    }
    const rms = (v: number[]) => Math.sqrt(v.reduce((a, x) => a + x * x, 0) / v.length);
    expect(rms(zCrab)).toBeGreaterThan(0.5);
    expect(rms(zCrab)).toBeLessThan(2);
    expect(rms(zK)).toBeGreaterThan(0.5);
    expect(rms(zK)).toBeLessThan(2);
  });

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
    // Measured on seeds 1000-1079 (development): no false alarm in 80, 5 km blunders found in 71, 2 km
    // ones in 45 (with a knot at the line controls only and z from rss less the deleted share: 2, 75, 36).
    let found = 0,
      alarms = 0;
    const seeds = [401, 402, 403, 404, 405, 406, 407, 408, 409, 410];
    for (const seed of seeds) {
      const sc = realistic130km({ seed, heading: seed, controlsOffLine: true, targets: 1 });
      const j = seed % sc.controls.length;
      const bad = sc.controls.map((c, i) => (i === j ? { ...c, Y: c.Y + 5 } : c));
      const said = (cs: readonly Control[]) =>
        fitFlightpath(cs, { skipLeaveOneOut: true }).diagnostics.warnings.join(" ");
      if (said(bad).includes(`control ${sc.controls[j]!.id} disagrees`)) found++;
      if (said(sc.controls).includes("disagrees")) alarms++;
      expect(fitFlightpath(sc.controls, { skipLeaveOneOut: true }).diagnostics.details.checked).toBe(true);
    }
    // Here 8 found and no false alarm (9 and 2 with a knot at the line controls only).
    expect(found).toBeGreaterThanOrEqual(7);
    expect(alarms).toBe(0);
    // Controls on the line only interpolate: nothing to check one against the others.
    const line = realistic130km({ seed: 411, heading: 1, controlsOffLine: false, targets: 1 });
    expect(fitFlightpath(line.controls, { skipLeaveOneOut: true }).diagnostics.details.checked).toBe(false);
  });

  it("names no control on exact controls, whose residuals are rounding", () => {
    // Before a floor on the scatter, 6 of these 25 headings warned "Infinity times the scatter".
    for (let i = 0; i < 25; i++) {
      const { controls } = crabbedStraight((2 * Math.PI * i) / 25, 3.4);
      const f = fitFlightpath(controls, { skipLeaveOneOut: true });
      expect(f.diagnostics.warnings.join(" "), `heading ${i}`).not.toMatch(/disagrees/);
      // ... and a blunder on them is still named.
      const bad = controls.map((c, j) => (j === 3 ? { ...c, X: c.X + 0.5 } : c));
      expect(fitFlightpath(bad, { skipLeaveOneOut: true }).diagnostics.warnings.join(" ")).toMatch(
        /control C3 disagrees/,
      );
    }
  });

  it("warns when the fit is ill-conditioned: two controls 1e-7 apart along track", () => {
    const cs = (gap: number) =>
      [0, gap, 20, 40, 60, 30, 50].map((S, i) => {
        const t = i === 5 ? 10 : i === 6 ? -10 : 0;
        return { id: `C${i}`, S, t, X: S, Y: 0.001 * S * S + t };
      });
    // Measured: condition 5.2e13 at a gap of 1e-7; 1e10 is where the fit warns.
    const bad = fitFlightpath(cs(1e-7));
    expect(bad.diagnostics.condition).toBeGreaterThan(1e10);
    expect(bad.diagnostics.warnings.join(" ")).toMatch(/the fit is ill-conditioned \(condition number [0-9.]+e\+\d+\)/);
    const good = fitFlightpath(cs(5));
    expect(good.diagnostics.condition).toBeLessThan(1e10);
    expect(good.diagnostics.warnings.join(" ")).not.toMatch(/ill-conditioned/);
  });

  it("refuses all controls at one S and a bad k", () => {
    const cs = [
      { id: "a", S: 1, t: 0, X: 0, Y: 0 },
      { id: "b", S: 1, t: 5, X: 0, Y: 5 },
    ];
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
      fc.property(
        caseArb,
        fc.double({ min: -3, max: 3, noNaN: true }),
        fc.double({ min: -500, max: 500, noNaN: true }),
        ({ seed, heading, off }, rot, shift) => {
          const sc = realistic130km({ seed, heading, controlsOffLine: off, targets: 5 });
          const move = (X: number, Y: number) => ({
            X: X * Math.cos(rot) - Y * Math.sin(rot) + shift,
            Y: X * Math.sin(rot) + Y * Math.cos(rot) - shift,
          });
          const a = fitFlightpath(sc.controls, { skipLeaveOneOut: true });
          const b = fitFlightpath(
            sc.controls.map((c) => ({ ...c, ...move(c.X, c.Y) })),
            { skipLeaveOneOut: true },
          );
          for (const p of sc.targets) {
            const pa = a.toMap(p.S, p.t),
              pb = b.toMap(p.S, p.t),
              want = move(pa.X, pa.Y);
            expect(Math.hypot(pb.X - want.X, pb.Y - want.Y) / 130).toBeLessThan(1e-9);
          }
        },
      ),
      { numRuns: 40 },
    );
  });

  it("inverts to 1e-9 relative over the swath, any heading (spline path; the default path and the U-turn: flightpath-default.property.test.ts)", () => {
    fc.assert(
      fc.property(
        caseArb,
        fc.double({ min: 0, max: 1, noNaN: true }),
        fc.double({ min: -25, max: 25, noNaN: true }),
        ({ seed, heading, off }, u, t) => {
          const sc = realistic130km({ seed, heading, controlsOffLine: off, targets: 1 });
          const f = fitFlightpath(sc.controls, { skipLeaveOneOut: true });
          const S = f.range[0] + u * (f.range[1] - f.range[0]);
          const p = f.toMap(S, t),
            q = f.toImage(p.X, p.Y);
          expect(Math.abs(q.S - S) / 130).toBeLessThan(1e-9);
          expect(Math.abs(q.t - t) / 130).toBeLessThan(1e-9);
        },
      ),
      { numRuns: 60 },
    );
  });

  it("never yields NaN for valid controls", () => {
    fc.assert(
      fc.property(
        fc.array(
          fc.record({
            S: fc.double({ min: -100, max: 100, noNaN: true }),
            t: fc.double({ min: -30, max: 30, noNaN: true }),
            X: fc.double({ min: -100, max: 100, noNaN: true }),
            Y: fc.double({ min: -100, max: 100, noNaN: true }),
          }),
          { minLength: 2, maxLength: 8 },
        ),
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

describe("flightpath: inverse beyond the fitted path", () => {
  it("inverts map points many S-spans past either end (extrapolated, flagged), spline, arc and wind", () => {
    const sc = realistic130km({ seed: 42, heading: 2.5, controlsOffLine: true, targets: 1 });
    const wind = turnInWindOffLine({ seed: 42, heading: 1, targets: 1 });
    const fits = [
      fitFlightpath(sc.controls, { path: "spline", skipLeaveOneOut: true }),
      fitFlightpath(sc.controls, { path: "arc", skipLeaveOneOut: true }),
      fitFlightpath(wind.controls, { skipLeaveOneOut: true }),
    ];
    expect(fits[2]!.diagnostics.details.wind).toBeDefined();
    for (const f of fits) {
      const [S0, S1] = f.range,
        span = S1 - S0;
      for (const S of [S0 - 5 * span, S0 - 1.5 * span, S1 + 1.2 * span, S1 + 10 * span]) {
        for (const t of [-25, 0, 25]) {
          const p = f.toMap(S, t),
            q = f.toImage(p.X, p.Y);
          expect(q.extrapolated).toBe(true);
          // Relative to the distance from the path's middle: the extension is a straight line.
          const scale = Math.abs(S - 0.5 * (S0 + S1)) + span;
          expect(Math.abs(q.S - S) / scale).toBeLessThan(1e-9);
          expect(Math.abs(q.t - t) / scale).toBeLessThan(1e-9);
        }
      }
      const X = Float64Array.of(f.toMap(S1 + 3 * span, 10).X),
        Y = Float64Array.of(f.toMap(S1 + 3 * span, 10).Y);
      const Sb = new Float64Array(1),
        tb = new Float64Array(1),
        flags = new Uint8Array(1);
      f.toImageInto(X, Y, Sb, tb, flags);
      expect(flags[0]).toBe(1);
      expect(Math.abs(Sb[0]! - (S1 + 3 * span)) / (4 * span)).toBeLessThan(1e-9);
    }
  });
});
