/**
 * Residuals zero by construction (Diagnostics.interpolates, cautions.ts zeroResiduals): set on real
 * fits exactly where the model passes through every control, with as many free parameters as the
 * controls have coordinates, and never where the residuals are merely small.
 */
import { describe, expect, it } from "vitest";
import {
  fitFlightpath,
  fitModel,
  MODELS,
  zeroResiduals,
  type Control,
  type FlightpathOptions,
  type ModelTransform,
} from "../../src/geometry";
import { ARC_SMOOTHING_GRID } from "../../src/geometry/flightpath/arc";
import { CASE_AIRSPEED, makeControls, seededRng, simulateFlight } from "../../src/sim";
import { cautionsIn } from "../../src/ui/panels/advice";
import { table1Controls } from "../fixtures/ling1978";
import { crabbedStraight, DEG, details } from "./flightpath-cases";

/** The largest residual over the enabled controls, as a fraction of their extent on the map. */
function worstResidual(f: ModelTransform, controls: readonly Control[]): number {
  const on = controls.filter((c) => c.enabled !== false);
  const extent = Math.max(
    Math.max(...on.map((c) => c.X)) - Math.min(...on.map((c) => c.X)),
    Math.max(...on.map((c) => c.Y)) - Math.min(...on.map((c) => c.Y)),
  );
  return Math.max(...on.map((c) => Math.hypot(f.toMap(c.S, c.t).X - c.X, f.toMap(c.S, c.t).Y - c.Y))) / extent;
}

/** The 5 + 4 strip (crabbed, straight), its controls picked with up to 0.05 km of error: a least-squares fit leaves residuals. */
const { controls: exact } = crabbedStraight(0.3, 3);
const picked = exact.map((c, i) => ({ ...c, X: c.X + 0.05 * Math.sin(7 * i), Y: c.Y + 0.05 * Math.cos(5 * i) }));
const onLine = picked.filter((c) => c.t === 0),
  offLine = picked.filter((c) => c.t !== 0);
/** Controls spread in 2-D, as many as asked: off the line first, then on it. */
const spread = (n: number) => [...offLine, ...onLine].slice(0, n);

/** Each comparison method's fewest controls, as it refuses one fewer (prepareCompare's minimum). */
const FEWEST = { helmert: 2, similarity2: 2, affine: 3, polynomial1: 3, polynomial2: 6, tps: 3 } as const;

describe("residuals zero by construction", () => {
  it("each comparison method at its fewest controls passes through them: 'fewest', residuals 0; one control more: unset, residuals there", () => {
    for (const [model, n] of Object.entries(FEWEST)) {
      expect(() => fitModel(model, spread(n - 1)), model).toThrow(/needs at least|need at least/);
      const fewest = fitModel(model, spread(n));
      expect(fewest.diagnostics.interpolates, model).toBe("fewest");
      expect(worstResidual(fewest, spread(n)), model).toBeLessThan(1e-12);
      const more = fitModel(model, spread(n + 1));
      if (model === "tps") continue; // below
      expect(more.diagnostics.interpolates, model).toBeUndefined();
      expect(worstResidual(more, spread(n + 1)), model).toBeGreaterThan(1e-5);
    }
  });

  it("tps passes through every control however many: 'every' from four on", () => {
    for (const n of [4, 6, 9]) {
      const f = fitModel("tps", spread(n));
      expect(f.diagnostics.interpolates).toBe("every");
      expect(worstResidual(f, spread(n))).toBeLessThan(1e-12);
    }
  });

  it("derenyi1974 and leberl1972 at their fewest controls: unset, as their correction is fitted at the measured positions and read at eq. (7)'s", () => {
    for (const model of ["derenyi1974", "leberl1972"]) {
      expect(() => fitModel(model, picked.slice(0, 4))).toThrow(/at least 5/);
      const f = fitModel(model, picked.slice(0, 5));
      expect(f.diagnostics.interpolates).toBeUndefined();
      expect(worstResidual(f, picked.slice(0, 5))).toBeGreaterThan(1e-4);
    }
  });

  it("ling1978 with every control on one line passes through them (Table 1: 'every'); one off the line: unset", () => {
    const table1 = fitModel("ling1978", table1Controls);
    expect(table1.diagnostics.interpolates).toBe("every");
    expect(worstResidual(table1, table1Controls)).toBeLessThan(1e-12);
    expect(fitModel("ling1978", table1Controls.slice(0, 2)).diagnostics.interpolates).toBe("fewest");
    const off = [...onLine, offLine[0]!].sort((a, b) => a.S - b.S);
    const f = fitModel("ling1978", off);
    expect(f.diagnostics.interpolates).toBeUndefined();
    expect(worstResidual(f, off)).toBeGreaterThan(1e-3);
  });

  it("flightpath on Table 1 (the default model on the Ling sample): the spline path through every control, residuals 0, leave-one-out errors not", () => {
    const f = fitModel("flightpath", table1Controls);
    const d = details(f);
    expect(d.path).toBe("spline");
    expect(f.diagnostics.interpolates).toBe("every");
    expect(worstResidual(f, table1Controls)).toBeLessThan(1e-6);
    // What tells the accuracy: 0.06 to 0.47 map units (0.1 to 0.75 km).
    for (const c of d.controls) expect(c.leaveOneOut).toBeGreaterThan(0.05);
    expect(fitModel("flightpath", table1Controls.slice(0, 2)).diagnostics.interpolates).toBe("fewest");
  });

  it("flightpath where the residuals are merely small: unset (the 5 + 4 strip, the arc path on the line, two controls at one S)", () => {
    const all = fitModel("flightpath", picked);
    expect(all.diagnostics.interpolates).toBeUndefined();
    // Small (0.05 km picked on a 130 km strip), but the controls' own.
    expect(worstResidual(all, picked)).toBeGreaterThan(1e-5);
    expect(worstResidual(all, picked)).toBeLessThan(1e-3);
    // On the line, k and the crab held: the arc path (smoothed by its roughness prior), not the interpolating spline.
    const line = fitModel("flightpath", onLine);
    expect(details(line).path).toBe("arc");
    expect(line.diagnostics.interpolates).toBeUndefined();
    expect(worstResidual(line, onLine)).toBeGreaterThan(1e-5);
    // The same controls with the spline path asked for: it passes through them.
    const spline = fitFlightpath(onLine, { path: "spline" });
    expect(spline.diagnostics.interpolates).toBe("every");
    expect(worstResidual(spline, onLine)).toBeLessThan(1e-6);
    // A second control at one S over-determines the path there: smoothed by cross-validation.
    const twice = [...table1Controls, { ...table1Controls[2]!, id: "C2", X: table1Controls[2]!.X + 0.3 }];
    const f = fitModel("flightpath", twice);
    expect(f.diagnostics.interpolates).toBeUndefined();
    expect(worstResidual(f, twice)).toBeGreaterThan(1e-4);
  });

  it("flightpath on three controls off the line: k and the crab estimated, and the path's free parameters (7) reach their 6 coordinates", () => {
    const three = offLine.slice(0, 3);
    const f = fitModel("flightpath", three);
    expect(details(f).k.source).toBe("estimated");
    expect(details(f).crab.source).toBe("estimated");
    expect(f.diagnostics.interpolates).toBe("every");
    expect(worstResidual(f, three)).toBeLessThan(1e-12);
    // A fourth: 8 coordinates for 7, and the residuals are the controls' again (if 3e-5 of the strip).
    const four = fitModel("flightpath", offLine);
    expect(four.diagnostics.interpolates).toBeUndefined();
    expect(worstResidual(four, offLine)).toBeGreaterThan(1e-5);
    // With a crab linear in S the arc path has 8 free: through all four again; the spline path's 7 do not reach.
    const linear = fitFlightpath(offLine, { crabModel: "linear" });
    expect(details(linear).crabModel).toBe("linear");
    expect(linear.diagnostics.interpolates).toBe("every");
    expect(worstResidual(linear, offLine)).toBeLessThan(1e-12);
    const splineLinear = fitFlightpath(offLine, { crabModel: "linear", path: "spline" });
    expect(splineLinear.diagnostics.interpolates).toBeUndefined();
    expect(worstResidual(splineLinear, offLine)).toBeGreaterThan(1e-5);
  });

  it("flightpath on the arc path at its lightest weight: through every control, the true errors not (7 noisy controls on three lines)", () => {
    // Measured, seeds 1-20: the arc at weight 1e-8 on seeds 10, 14, 15, 17 and 19, residuals 3e-9 to
    // 4e-9 of the strip; every other seed's residuals 2e-4 or more (one spline, 3e-6), and unset.
    let fired = 0;
    for (let seed = 1; seed <= 20; seed++) {
      const flight = simulateFlight({
        heading: 0.4,
        airspeed: CASE_AIRSPEED,
        manoeuvres: [{ kind: "straight", duration: 132 / CASE_AIRSPEED }],
        wander: { amplitude: 3 * DEG, periods: [500, 1500] as const, seed },
      });
      const at = Array.from({ length: 7 }, (_, i) => ({ S: 5 + 20 * i, t: [-15, 0, 15][i % 3]! }));
      const { controls, exact: truth } = makeControls(flight, at, { image: 0.05, map: 0.05 }, seededRng(seed, 2));
      const f = fitModel("flightpath", controls);
      if (details(f).arcSmoothing !== ARC_SMOOTHING_GRID[0]) {
        expect(f.diagnostics.interpolates, `seed ${seed}`).toBeUndefined();
        continue;
      }
      fired++;
      expect(f.diagnostics.interpolates, `seed ${seed}`).toBe("every");
      expect(worstResidual(f, controls)).toBeLessThan(1e-7);
      // The controls' true positions are 0.05 km and more from their picks: the residuals hide that.
      const off = truth.map((c, i) => Math.hypot(c.X - controls[i]!.X, c.Y - controls[i]!.Y));
      expect(Math.max(...off)).toBeGreaterThan(0.05);
    }
    expect(fired).toBeGreaterThanOrEqual(3);
  });

  it("is set on a fit just where its residuals vanish, over every model, control set and flightpath option here", () => {
    const sets = [
      picked,
      onLine,
      offLine,
      offLine.slice(0, 3),
      [...offLine.slice(0, 3), onLine[0]!],
      [onLine[0]!, onLine[1]!, offLine[0]!],
      spread(3),
      spread(6),
      spread(7),
      table1Controls,
      table1Controls.slice(0, 3),
    ].map((set) => [...set].sort((a, b) => a.S - b.S));
    const options: FlightpathOptions[] = [
      {},
      { k: 1 },
      { skipLeaveOneOut: true },
      { path: "spline" },
      { path: "arc" },
      { crabModel: "linear" },
    ];
    let fired = 0,
      quiet = 0;
    for (const model of Object.keys(MODELS)) {
      for (const set of sets) {
        for (const opts of model === "flightpath" ? options : [{}]) {
          let f: ModelTransform;
          try {
            f = fitModel(model, set, opts);
          } catch {
            continue; // refused: nothing to say of its residuals
          }
          const worst = worstResidual(f, set),
            what = `${model} on ${set.map((c) => c.id).join(",")} ${JSON.stringify(opts)}`;
          if (f.diagnostics.interpolates) {
            fired++;
            expect(worst, what).toBeLessThan(1e-6);
          } else {
            quiet++;
            expect(worst, what).toBeGreaterThan(1e-5);
          }
        }
      }
    }
    expect(fired).toBeGreaterThan(40);
    expect(quiet).toBeGreaterThan(80);
  });

  it("the page's cautions carry it with the sentence saying so; a fit that does not interpolate carries none", () => {
    const ling = cautionsIn(fitModel("flightpath", table1Controls).diagnostics);
    expect(ling.map((c) => c.kind)).toContain("zero-residuals");
    expect(ling.find((c) => c.kind === "zero-residuals")).toEqual(zeroResiduals("every"));
    expect(zeroResiduals("every").text).toMatch(
      /^the residuals are zero by construction: .* say nothing of the fit's accuracy; the leave-one-out errors .* tell it$/,
    );
    expect(zeroResiduals("fewest").text).toContain("add a control");
    expect(cautionsIn(fitModel("flightpath", picked).diagnostics).map((c) => c.kind)).not.toContain("zero-residuals");
    expect(cautionsIn(fitModel("helmert", spread(2)).diagnostics)).toEqual([zeroResiduals("fewest")]);
    // Not a warning the command line prints: it shows no residuals.
    expect(fitModel("flightpath", table1Controls).diagnostics.warnings.join(" ")).not.toContain("zero by construction");
  });
});
