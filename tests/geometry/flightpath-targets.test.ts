import { describe, expect, it } from "vitest";
import { nearLineRatios, offLineFigures, onLineFigures, wanderingFigures } from "../../scripts/targets";

/**
 * The accuracy targets, on the seeds the report calls held out (5001-5030: no development choice
 * was measured on them), against the simulator's exact truth. docs/accuracy.md ("The targets")
 * prints the same figures.
 */
const HELD_OUT = Array.from({ length: 30 }, (_, i) => 5001 + i);
/** The near-line strips' held-out seeds (development used 1-200). */
const NEAR_LINE = Array.from({ length: 30 }, (_, i) => 11001 + i);

describe("flightpath meets its accuracy targets on held-out simulated flights", () => {
  it("5 controls on the line and 4 at +-15 km: the model's own RMS error at most 0.25 km", () => {
    const f = offLineFigures(HELD_OUT);
    // Measured: 0.243 km at the targets' exact positions; 0.282 km as picked, where the picks' own
    // noise (0.1 km on S and t) adds a floor of 0.14 km that no model can remove.
    expect(f.exact).toBeLessThanOrEqual(0.25);
    expect(Math.sqrt(f.endToEnd ** 2 - f.floor ** 2)).toBeLessThanOrEqual(0.25);
    // And well clear of the rivals: ling1978 0.92 km, TPS 0.36 km (measured).
    expect(f.endToEnd).toBeLessThan(0.35 * f.ling1978);
    expect(f.endToEnd).toBeLessThan(0.85 * f.tps);
  }, 120_000);

  it("controls on the line only: RMS within 1.05 x ling1978's at every heading", () => {
    // Measured: 1.005, 1.002 and 0.992 (east, north, 225 deg).
    for (const h of onLineFigures(HELD_OUT)) expect(h.ratio, h.heading).toBeLessThanOrEqual(1.05);
  }, 120_000);

  it("7 exact controls on a wandering path in still air: max error at most 0.7 x ling1978's", () => {
    const w = wanderingFigures(HELD_OUT);
    // Measured: 0.30 km against 0.64 km (0.47); per seed the median ratio is 0.26.
    expect(w.ratio).toBeLessThanOrEqual(0.7);
    expect(w.medianSeedRatio).toBeLessThan(0.35);
  }, 60_000);

  it("controls on the line with picking noise, in still air: pooled RMS at most 0.9 x ling1978's, 95th percentile 1.1, largest 1.3", () => {
    // nearLine130km on its held-out seeds 11001-11030 (docs/accuracy.md reports 11001-11100).
    // Measured: pooled 0.874, per strip mean 0.845, 95th percentile 1.06, largest 1.10 (seed 11024).
    // Before the heading's roughness took the bound where the controls show noise: 0.898 / 1.16 / 1.25.
    // Before the line band was drawn on the S span, development seeds 1-200 gave 1.126 / 2.04 / 3.43.
    const f = nearLineRatios(NEAR_LINE, { wind: false, exactLine: false });
    expect(f.ratio).toBeLessThanOrEqual(0.9);
    expect(f.p95).toBeLessThanOrEqual(1.1);
    expect(f.worst).toBeLessThanOrEqual(1.3);
  }, 120_000);

  it("the same in a steady wind: no worse than ling1978 pooled, the crab being invisible to line controls", () => {
    // Measured: pooled 0.976, 95th percentile 1.21, largest 1.27. The exact track with the crab unknown
    // (the best these controls allow) scores 0.937 pooled on the same strips (docs/accuracy.md).
    const f = nearLineRatios(NEAR_LINE, { wind: true, exactLine: false });
    expect(f.ratio).toBeLessThanOrEqual(1);
    expect(f.worst).toBeLessThanOrEqual(1.3);
  }, 120_000);
});
