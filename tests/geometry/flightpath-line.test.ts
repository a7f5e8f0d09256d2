import { describe, expect, it } from "vitest";
import { fitFlightpath, type Control } from "../../src/geometry";
import { ARC_HELD_OFFSETS_MAX_SMOOTHING } from "../../src/geometry/flightpath/arc";
import { nearLine130km, realistic130km, sCurve, uTurn, wandering7 } from "../../src/sim";
import { LINE_BAND as OLD_LINE_BAND, pairCase } from "../../scripts/drift";
import { ling1978Best } from "../../scripts/targets";
import { errors } from "./flightpath-cases";

const lineDetails = (controls: readonly Control[], options = {}) =>
  fitFlightpath(controls, options).diagnostics.details;

describe("flightpath: every control informs the path", () => {
  it("gives every control near the line a knot, however small the picking noise makes the farthest |t|", () => {
    // Development seed 5, 7 controls: with the band a fraction of the farthest |t| (itself noise here)
    // 2 of them carried knots, the path ran nearly straight (residuals up to 0.52 km) and erred 3.2 x
    // ling1978 at the targets (0.55 against 0.17 km).
    const sc = nearLine130km({ seed: 5, controls: 7 });
    const f = fitFlightpath(sc.controls);
    expect(f.diagnostics.details.knots).toBe(7);
    expect(errors(f, sc).rms).toBeLessThan(errors(ling1978Best(sc.controls), sc).rms);
  });

  it("sorts no control into on or off the line: moving one across the old band moves the targets continuously", () => {
    // Development seeds 1-6, 7 noisy controls on the line; one control's t moved from 0.999 to 1.001 of
    // the band flightpath used to draw (0.025 of the S span). With the band the control lost its knot
    // there and the targets 5-25 km out jumped by 1.3-8.3 km; now they move by 0.007-0.019 km
    // (10 times less than for a move 10 times larger: continuous).
    for (const seed of [1, 2, 3, 4, 5, 6]) {
      const sc = nearLine130km({ seed, controls: 7 });
      const S = sc.controls.map((c) => c.S),
        band = OLD_LINE_BAND * (Math.max(...S) - Math.min(...S));
      const [a, b] = [0.999, 1.001].map((r) =>
        fitFlightpath(sc.controls.map((c, i) => (i === 3 ? { ...c, t: r * band } : c))),
      );
      expect(a!.diagnostics.details.knots).toBe(b!.diagnostics.details.knots);
      const jump = Math.max(
        ...sc.exact.targets.map((q) => {
          const p = a!.toMap(q.S, q.t),
            r = b!.toMap(q.S, q.t);
          return Math.hypot(p.X - r.X, p.Y - r.Y);
        }),
      );
      expect(jump, `seed ${seed}`).toBeLessThan(0.03);
    }
  }, 60_000);

  it("follows a second pass flown beside the first: every landmark informs its path, near the line or not", () => {
    // Development pairs 1-12 of the two-pass simulator: the second pass flies a km or two beside the
    // first, and 0-3 of the five landmarks near its line lay within the old band. With the band its
    // floes erred up to 3.94 km RMS (pair 3) and the first strips' up to 0.48; now at most 0.36 and 0.27.
    for (let seed = 1; seed <= 12; seed++) {
      const c = pairCase(seed);
      for (const i of [0, 1] as const) {
        expect(Math.sqrt(c.positionSS[i] / c.positions[i]), `pair ${seed}, strip ${i + 1}`).toBeLessThan(0.4);
      }
    }
  }, 120_000);

  it("gives the 5 + 4 strip a knot at each of its 9 controls", () => {
    const sc = realistic130km({ seed: 9001, heading: 0, controlsOffLine: true, targets: 0 });
    expect(lineDetails(sc.controls, { skipLeaveOneOut: true }).knots).toBe(9);
  });
});

describe("flightpath: the heading's roughness where k and the crab are held", () => {
  it(`stays at or below ${ARC_HELD_OFFSETS_MAX_SMOOTHING} and beats ling1978 where restricted likelihood ran stiff`, () => {
    // Development seeds 35 and 136: chosen from the whole grid, the weight ran to its stiff end (0.1)
    // and the targets erred 1.17 and 1.78 x ling1978's; held to the bound, 0.86 and 0.68.
    for (const seed of [35, 136]) {
      const sc = nearLine130km({ seed });
      const f = fitFlightpath(sc.controls);
      const d = f.diagnostics.details;
      expect(d.path).toBe("arc");
      expect(d.arcSmoothing).toBeLessThanOrEqual(ARC_HELD_OFFSETS_MAX_SMOOTHING);
      expect(errors(f, sc).rms, `seed ${seed}`).toBeLessThan(errors(ling1978Best(sc.controls), sc).rms);
    }
  }, 30_000);

  it("takes the bound itself where the controls show picking noise, and leaves exact controls the light end", () => {
    // Development seeds 200 and 130 (5 and 7 noisy controls): restricted likelihood chose 3.2e-3 on both
    // and the targets erred 1.17 and 1.18 x ling1978's; at the bound 1.00 and 0.71. Exact controls on a
    // wandering path, an S-curve and a U-turn keep the grid's light end (1e-8).
    for (const seed of [200, 130]) {
      const sc = nearLine130km({ seed });
      const f = fitFlightpath(sc.controls);
      expect(f.diagnostics.details.arcSmoothing, `seed ${seed}`).toBe(ARC_HELD_OFFSETS_MAX_SMOOTHING);
      expect(errors(f, sc).rms).toBeLessThanOrEqual(1.01 * errors(ling1978Best(sc.controls), sc).rms);
    }
    for (const sc of [wandering7({ seed: 7003 }), sCurve({ seed: 1 }), uTurn({ seed: 1 })]) {
      expect(fitFlightpath(sc.controls).diagnostics.details.arcSmoothing).toBeLessThan(1e-6);
    }
  }, 60_000);

  it("leaves the whole grid where k and the crab are given but controls lie off the line (they see the heading)", () => {
    // Development seeds 9001-9010 at the three headings, the true k and crab given, the arc path:
    // exact-target RMS 0.172 km; bounded as on the near-line strips (with a knot at every control, so
    // 3 heading knots to each of 8 intervals, the bound is 8 times lighter than with 4): 0.196 km.
    let sq = 0;
    for (let seed = 9001; seed <= 9010; seed++) {
      for (const heading of [0, Math.PI / 2, (5 * Math.PI) / 4]) {
        const sc = realistic130km({ seed, heading, controlsOffLine: true });
        const f = fitFlightpath(sc.controls, { k: 1, crab: (3.4 * Math.PI) / 180, path: "arc", skipLeaveOneOut: true });
        sq += errors(f, { ...sc, targets: sc.exact.targets }).rms ** 2;
      }
    }
    expect(Math.sqrt(sq / 30)).toBeLessThan(0.185);
  }, 60_000);

  it("leaves the whole grid to restricted likelihood where k and the crab are estimated (the 5 + 4 strip)", () => {
    // Development seed 9001: there the stiff end (0.1) is chosen, and the off-line controls see the heading.
    const sc = realistic130km({ seed: 9001, heading: 0, controlsOffLine: true, targets: 0 });
    const d = lineDetails(sc.controls, { path: "arc", skipLeaveOneOut: true });
    expect(d.arcSmoothing).toBeGreaterThan(ARC_HELD_OFFSETS_MAX_SMOOTHING);
  });
});

describe("flightpath: the picked t of controls that all lie on the line", () => {
  // A control picked on the line has a t that is picking noise. ling1978 takes its controls on one line
  // (their mean t); flightpath draws them to their mean by how much their spread exceeds the noise
  // (arc.ts, lineWeightOf). Development seeds 1-40, the simulator's truth at 40 targets each: the
  // targets' RMS error with the picked t over that with t exactly 0 was 1.040 when each control
  // was taken at its picked t, and 1.006 drawn to the mean.
  it("costs the targets at most 2 % over controls given t exactly 0", () => {
    let picked = 0,
      exact = 0;
    for (let seed = 1; seed <= 40; seed++) {
      const heading = [0, Math.PI / 2, (5 * Math.PI) / 4][(seed - 1) % 3]!;
      const sc = nearLine130km({ seed, heading });
      const line = nearLine130km({ seed, heading, exactLine: true });
      picked += errors(fitFlightpath(sc.controls), sc).rms ** 2;
      exact += errors(fitFlightpath(line.controls), line).rms ** 2;
    }
    expect(Math.sqrt(picked / exact)).toBeLessThan(1.02);
  }, 120_000);

  it("draws noise-level t to their mean, and keeps a control truly 2 km off the line where it is", () => {
    const sc = nearLine130km({ seed: 5, controls: 7 });
    const d = lineDetails(sc.controls);
    expect(d.path).toBe("arc");
    expect(d.arcLineWeight).toBeLessThan(0.5);
    // Control 3 moved to t = 2 km (picked 30 m off), its map point the flight's there.
    const c = sc.controls[3]!,
      at = sc.flight.toMap(c.S, 2);
    const off = sc.controls.map((x, i) => (i === 3 ? { ...x, t: 2.03, X: at.X, Y: at.Y } : x));
    const f = fitFlightpath(off);
    const p = f.toMap(c.S, 2.03);
    expect(Math.hypot(p.X - at.X, p.Y - at.Y)).toBeLessThan(0.2);
    expect(f.diagnostics.details.arcLineWeight ?? 1).toBeGreaterThan(0.9);
    // So does a quick fit with the first fit's choices (a drag's frame): it takes the first fit's
    // noise and works its weight out from its own t. With the first fit's weight (0) it missed by 1.1 km.
    expect(d.arcLineNoise).toBeGreaterThan(0);
    const quick = fitFlightpath(off, {
      path: "arc",
      arcSmoothing: d.arcSmoothing!,
      arcLineNoise: d.arcLineNoise!,
      skipLeaveOneOut: true,
    });
    const q = quick.toMap(c.S, 2.03);
    expect(Math.hypot(q.X - at.X, q.Y - at.Y)).toBeLessThan(0.2);
    // And on the controls as they were, the quick fit is the full fit.
    const same = fitFlightpath(sc.controls, {
      path: "arc",
      arcSmoothing: d.arcSmoothing!,
      arcLineNoise: d.arcLineNoise!,
      skipLeaveOneOut: true,
    });
    const full = fitFlightpath(sc.controls);
    const a = same.toMap(60, 20),
      b = full.toMap(60, 20);
    expect(Math.hypot(a.X - b.X, a.Y - b.Y)).toBeLessThan(1e-9);
  }, 30_000);
});
