import { describe, expect, it } from "vitest";
import { fitFlightpath, type Transform } from "../../src/geometry";
import { realistic130km, simulateFlight, turnInWindOffLine } from "../../src/sim";
import { crabbedStraight, DEG, errors } from "./flightpath-cases";

/** The simulator's turn in wind with controls off the line, and its wind as a fraction of the airspeed. */
function turnInWindOffLineCase(seed: number, noiseKm: number, heading: number) {
  const sc = turnInWindOffLine({ seed, noiseKm, heading, targets: 200 });
  return { ...sc, wind: { X: sc.meta.wind.X / sc.meta.airspeed, Y: sc.meta.wind.Y / sc.meta.airspeed } };
}

describe("flightpath: a crab that turns with the flight (steady wind)", () => {
  it("estimates the wind on a turn and beats one crab angle several times over", () => {
    // Measured on seeds 1-10 (development): RMS 0.21 km with the wind, 1.09 km with one crab; here others.
    let windSq = 0,
      constSq = 0;
    for (const seed of [301, 302, 303]) {
      const sc = turnInWindOffLineCase(seed, 0, seed);
      const f = fitFlightpath(sc.controls, { skipLeaveOneOut: true });
      const w = f.diagnostics.details.wind!;
      expect(w).toBeDefined();
      expect(Math.abs(w.ratio - Math.hypot(sc.wind.X, sc.wind.Y))).toBeLessThan(0.02);
      const toward = (Math.atan2(sc.wind.Y, sc.wind.X) * 180) / Math.PI;
      expect(Math.abs(((w.towardDegrees - toward + 540) % 360) - 180)).toBeLessThan(10);
      windSq += errors(f, sc).rms ** 2;
      constSq += errors(fitFlightpath(sc.controls, { skipLeaveOneOut: true, crabModel: "constant" }), sc).rms ** 2;
    }
    expect(Math.sqrt(windSq)).toBeLessThan(0.4 * Math.sqrt(constSq));
  });

  it("follows the turn on the arc path, its crab turning with the track (S as distance flown)", () => {
    // Seeds 311-316, 9 controls on the line and 8 at +-15 km, 200 exact targets each. On the spline
    // path (the only one the wind had): RMS 0.240 km on exact controls, 0.349 km with 0.1 km of
    // picking noise; on the arc path with the wind, 0.064 and 0.260 km.
    for (const [noiseKm, bound] of [
      [0, 0.1],
      [0.1, 0.3],
    ] as const) {
      let sq = 0;
      for (const seed of [311, 312, 313, 314, 315, 316]) {
        const sc = turnInWindOffLineCase(seed, noiseKm, seed);
        const f = fitFlightpath(sc.controls);
        const d = f.diagnostics.details;
        expect([d.path, d.crabModel], `seed ${seed}`).toEqual(["arc", "wind"]);
        sq += errors(f, { ...sc, targets: sc.exact.targets }).rms ** 2;
      }
      expect(Math.sqrt(sq / 6), `noise ${noiseKm} km`).toBeLessThan(bound);
    }
  }, 120_000);

  it("keeps one crab angle on a straight flight, and the wind model inverts", () => {
    const { controls } = crabbedStraight(0.4, 3);
    expect(fitFlightpath(controls, { skipLeaveOneOut: true }).diagnostics.details.wind).toBeUndefined();
    const sc = turnInWindOffLineCase(7, 0.1, 2);
    const f = fitFlightpath(sc.controls, { skipLeaveOneOut: true });
    for (const p of sc.targets.slice(0, 20)) {
      const q = f.toMap(p.S, p.t),
        back = f.toImage(q.X, q.Y);
      expect(Math.abs(back.S - p.S) / 130).toBeLessThan(1e-9);
      expect(Math.abs(back.t - p.t) / 130).toBeLessThan(1e-9);
    }
    // The batch form takes the same wind.
    const S = Float64Array.from(sc.targets, (p) => p.S),
      t = Float64Array.from(sc.targets, (p) => p.t);
    const X = new Float64Array(S.length),
      Y = new Float64Array(S.length);
    f.toMapInto(S, t, X, Y);
    sc.targets.forEach((p, i) => expect({ X: X[i]!, Y: Y[i]! }).toBeNearPoint(f.toMap(p.S, p.t), 1e-12));
  });
});

/** A straight flight whose crosswind strengthens steadily: crab 1 deg at take-off, 6 at landing. */
function driftingCrab(heading: number) {
  const V = 0.1;
  const wind = (deg: number) => ({
    X: -Math.sin(heading) * V * Math.tan(deg * DEG),
    Y: Math.cos(heading) * V * Math.tan(deg * DEG),
  });
  const flight = simulateFlight({
    heading,
    airspeed: V,
    wind: wind(1),
    windEnd: wind(6),
    manoeuvres: [{ kind: "straight", duration: 1300 }],
  });
  const at = [
    [5, 0],
    [30, 0],
    [55, 0],
    [80, 0],
    [110, 0],
    [20, 15],
    [45, -15],
    [70, 15],
    [95, -15],
  ] as const;
  return { flight, controls: at.map(([S, t], i) => ({ id: `C${i}`, S, t, ...flight.toMap(S, t) })) };
}
const maxError = (f: Transform, flight: ReturnType<typeof simulateFlight>) => {
  let max = 0;
  for (let S = 5; S <= 110; S += 5)
    for (const t of [-25, 0, 25]) {
      const p = f.toMap(S, t),
        q = flight.toMap(S, t);
      max = Math.max(max, Math.hypot(p.X - q.X, p.Y - q.Y));
    }
  return max;
};

describe("flightpath: a crab linear in S", () => {
  it("follows a steadily changing crab on exact controls, and auto chooses it by leave-one-out", () => {
    // Measured: max 0.76 km with one crab angle, 0.071 km linear; crab at the ends within 0.012 deg.
    const { flight, controls } = driftingCrab(0.6);
    const lin = fitFlightpath(controls, { crabModel: "linear" });
    const d = lin.diagnostics.details;
    expect(d.crabModel).toBe("linear");
    expect(Math.abs(d.linearCrab!.degreesAtEnds[0]! - flight.crabAt(flight.timeAt(5)) / DEG)).toBeLessThan(0.1);
    expect(Math.abs(d.linearCrab!.degreesAtEnds[1]! - flight.crabAt(flight.timeAt(110)) / DEG)).toBeLessThan(0.1);
    expect(maxError(lin, flight)).toBeLessThan(0.15);
    expect(maxError(fitFlightpath(controls, { crabModel: "constant" }), flight)).toBeGreaterThan(0.5);
    const auto = fitFlightpath(controls).diagnostics.details;
    expect(auto.crabModel).toBe("linear");
    expect(auto.crabChoice!.chosen).toBe("linear");
    expect(auto.crabChoice!.looRms.linear).toBeLessThan(auto.crabChoice!.looRms.constant);
    // Without leave-one-out there is nothing to judge by: one crab angle.
    expect(fitFlightpath(controls, { skipLeaveOneOut: true }).diagnostics.details.crabModel).toBe("constant");
    // On the line only nothing constrains it.
    const line = controls.filter((c) => c.t === 0);
    expect(fitFlightpath(line, { crabModel: "linear" }).diagnostics.details.crabModel).toBe("constant");
  });

  it("inverts to 1e-9 and maps in batch as point by point", () => {
    const { controls } = driftingCrab(-2);
    const f = fitFlightpath(controls, { crabModel: "linear", skipLeaveOneOut: true });
    const S = Float64Array.of(3, 20, 57.5, 90, 112, -400, 900),
      t = Float64Array.of(-25, 10, 0, 24, -5, 20, -20);
    const X = new Float64Array(7),
      Y = new Float64Array(7);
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
    let autoSq = 0,
      constSq = 0,
      alarms = 0;
    for (const seed of [621, 622, 623, 624, 625, 626, 627, 628, 629, 630]) {
      const sc = realistic130km({ seed, heading: seed, controlsOffLine: true, crabDeg: 1, crabEndDeg: 6 });
      const exact = { ...sc, targets: sc.exact.targets };
      autoSq += errors(fitFlightpath(sc.controls), exact).rms ** 2;
      constSq += errors(fitFlightpath(sc.controls, { crabModel: "constant" }), exact).rms ** 2;
      const steady = realistic130km({ seed, heading: seed, controlsOffLine: true });
      if (fitFlightpath(steady.controls).diagnostics.details.crabModel === "linear") alarms++;
    }
    expect(Math.sqrt(autoSq)).toBeLessThan(Math.sqrt(constSq));
    expect(alarms).toBeLessThanOrEqual(1);
  });
});
