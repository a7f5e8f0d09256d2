import fc from "fast-check";
import { describe, expect, it } from "vitest";
import { simulateFlight, type FlightSpec } from "../../src/sim";

const V = 0.1; // km/s
const TRUTH = 1e-9; // km: the simulator's promise

const samples = (a: number, b: number, n: number) => Array.from({ length: n + 1 }, (_, i) => a + ((b - a) * i) / n);

describe("integration against closed forms", () => {
  it("straight flight in wind: position = start + (V h + W) T, S = |V h + W| T", () => {
    const W = { X: -0.004, Y: 0.007 },
      h = 2.1;
    const f = simulateFlight({
      heading: h,
      airspeed: V,
      wind: W,
      start: { X: 12, Y: -40 },
      manoeuvres: [{ kind: "straight", duration: 1400 }],
    });
    const vx = V * Math.cos(h) + W.X,
      vy = V * Math.sin(h) + W.Y;
    for (const T of samples(0, f.duration, 333)) {
      expect(f.positionAt(T)).toBeNearPoint({ X: 12 + vx * T, Y: -40 + vy * T }, TRUTH);
      expect(Math.abs(f.sAt(T) - Math.hypot(vx, vy) * T)).toBeLessThan(TRUTH);
    }
  });

  it("a constant turn in still air is the exact circle of radius V / omega", () => {
    const omega = 0.0021,
      h0 = -0.7,
      R = V / omega;
    const f = simulateFlight({
      heading: h0,
      airspeed: V,
      manoeuvres: [{ kind: "turn", angle: 1.8 * Math.PI, rate: omega }],
    });
    const centre = { X: -R * Math.sin(h0), Y: R * Math.cos(h0) };
    let worst = 0;
    for (const T of samples(0, f.duration, 2001)) {
      const psi = h0 + omega * T,
        p = f.positionAt(T);
      worst = Math.max(
        worst,
        Math.hypot(p.X - R * (Math.sin(psi) - Math.sin(h0)), p.Y - R * (Math.cos(h0) - Math.cos(psi))),
      );
      expect(Math.abs(Math.hypot(p.X - centre.X, p.Y - centre.Y) - R)).toBeLessThan(TRUTH);
      expect(Math.abs(f.sAt(T) - V * T)).toBeLessThan(TRUTH);
    }
    expect(worst).toBeLessThan(TRUTH);
  });

  it("a constant turn in wind is the circle carried by the wind (a trochoid)", () => {
    const omega = -0.003,
      h0 = 0.4,
      W = { X: 0.01, Y: -0.005 };
    const f = simulateFlight({
      heading: h0,
      airspeed: V,
      wind: W,
      manoeuvres: [{ kind: "turn", angle: -Math.PI, rate: 0.003 }],
    });
    for (const T of samples(0, f.duration, 500)) {
      const psi = h0 + omega * T,
        R = V / omega;
      const X = R * (Math.sin(psi) - Math.sin(h0)) + W.X * T,
        Y = R * (Math.cos(h0) - Math.cos(psi)) + W.Y * T;
      expect(f.positionAt(T)).toBeNearPoint({ X, Y }, TRUTH);
    }
  });

  it("a turn with roll-in matches an independent fine midpoint integration of the same heading law", () => {
    const rate = 0.004,
      roll = 12,
      angle = 1.2;
    const hold = angle / rate - roll;
    // The heading law written out here independently: ramp up, hold, ramp down, then straight.
    const psi = (T: number) => {
      if (T <= roll) return (rate * T * T) / (2 * roll);
      if (T <= roll + hold) return (rate * roll) / 2 + rate * (T - roll);
      if (T <= 2 * roll + hold) {
        const u = T - roll - hold;
        return (rate * roll) / 2 + rate * hold + rate * u - (rate * u * u) / (2 * roll);
      }
      return angle;
    };
    const f = simulateFlight({
      heading: 0,
      airspeed: V,
      manoeuvres: [
        { kind: "straight", duration: 50 },
        { kind: "turn", angle, rate, rollTime: roll },
        { kind: "straight", duration: 50 },
      ],
    });
    expect(Math.abs(f.headingAt(f.duration) - angle)).toBeLessThan(1e-12);
    expect(Math.abs(f.turnRateAt(50 + roll / 2) - rate / 2)).toBeLessThan(1e-15);
    const h = 0.005;
    let x = 0,
      y = 0;
    for (let i = 0; i * h < f.duration - 1e-9; i++) {
      const T = (i + 0.5) * h;
      const p = T < 50 ? 0 : psi(T - 50);
      x += h * V * Math.cos(p);
      y += h * V * Math.sin(p);
    }
    // Midpoint error ~ h^2 / 24 * integral |f''|: about 1e-12 km here.
    expect(f.positionAt(f.duration)).toBeNearPoint({ X: x, Y: y }, TRUTH);
  });

  it("converges: step 1 s and step 0.05 s agree to 1e-9 km on a wandering, turning flight", () => {
    const spec: FlightSpec = {
      heading: 0.3,
      airspeed: V,
      wind: { X: 0.003, Y: -0.008 },
      wander: { amplitude: 0.1, periods: [200, 900], seed: 5 },
      manoeuvres: [
        { kind: "straight", duration: 300 },
        { kind: "turn", angle: -1, rate: 0.005, rollTime: 8 },
        { kind: "straight", duration: 400 },
      ],
    };
    const a = simulateFlight(spec),
      b = simulateFlight({ ...spec, maxStep: 0.05 });
    for (const T of samples(0, a.duration, 97)) {
      expect(a.positionAt(T)).toBeNearPoint(b.positionAt(T), TRUTH);
      expect(Math.abs(a.sAt(T) - b.sAt(T))).toBeLessThan(TRUTH);
    }
  });
});

describe("film, crab and beam", () => {
  it("S is the ground distance (film scale 1), scaled by filmScale, and drifts as specified", () => {
    const base: FlightSpec = {
      heading: 1,
      airspeed: V,
      wind: { X: 0.02, Y: 0 },
      manoeuvres: [{ kind: "turn", angle: 2, rate: 0.002 }],
    };
    const f = simulateFlight(base),
      g = simulateFlight({ ...base, filmScale: 2.5 });
    for (const T of samples(0, f.duration, 50)) {
      expect(f.sAt(T)).toBe(f.distanceAt(T));
      expect(Math.abs(g.sAt(T) - 2.5 * f.distanceAt(T))).toBeLessThan(TRUTH);
    }
    // Straight in still air at speed V: S = V (T + d T^2 / (2 D)).
    const d = 0.03,
      D = 1000;
    const s = simulateFlight({
      heading: 0,
      airspeed: V,
      filmDrift: d,
      manoeuvres: [{ kind: "straight", duration: D }],
    });
    for (const T of samples(0, D, 40)) expect(Math.abs(s.sAt(T) - V * (T + (d * T * T) / (2 * D)))).toBeLessThan(TRUTH);
  });

  it("crab = track - heading = atan2 of the crosswind over airspeed plus headwind component", () => {
    fc.assert(
      fc.property(
        fc.double({ min: -4, max: 4, noNaN: true }),
        fc.double({ min: 0, max: 0.04, noNaN: true }),
        fc.double({ min: -4, max: 4, noNaN: true }),
        (h, w, dir) => {
          const W = { X: w * Math.cos(dir), Y: w * Math.sin(dir) };
          const f = simulateFlight({
            heading: h,
            airspeed: V,
            wind: W,
            manoeuvres: [{ kind: "straight", duration: 10 }],
          });
          const cross = -W.X * Math.sin(h) + W.Y * Math.cos(h),
            along = W.X * Math.cos(h) + W.Y * Math.sin(h);
          expect(Math.abs(f.crabAt(5) - Math.atan2(cross, V + along))).toBeLessThan(1e-14);
          const v = f.groundVelocityAt(5);
          const track = Math.atan2(v.Y, v.X);
          expect(Math.abs(Math.sin(track - h - f.crabAt(5)))).toBeLessThan(1e-14);
        },
      ),
    );
    // A pure crosswind of V tan(3.4 deg) from the right crabs the aircraft 3.4 deg left of its heading.
    const f = simulateFlight({
      heading: 0,
      airspeed: V,
      wind: { X: 0, Y: V * Math.tan((3.4 * Math.PI) / 180) },
      manoeuvres: [{ kind: "straight", duration: 10 }],
    });
    expect((f.crabAt(0) * 180) / Math.PI).toBeCloseTo(3.4, 12);
  });

  it("the beam is square to the heading, not the track: a crabbed target is displaced along track by t tan(crab)", () => {
    const crab = (3.4 * Math.PI) / 180;
    const f = simulateFlight({
      heading: 0,
      airspeed: V,
      wind: { X: 0, Y: V * Math.tan(crab) },
      manoeuvres: [{ kind: "straight", duration: 1300 }],
    });
    const p0 = f.toMap(60, 0),
      p = f.toMap(60, 20);
    // Straight in the X direction (the heading), while the track runs at the crab angle.
    expect(p).toBeNearPoint({ X: p0.X, Y: p0.Y + 20 }, TRUTH);
    const track = { X: Math.cos(crab), Y: Math.sin(crab) };
    const along = (p.X - p0.X) * track.X + (p.Y - p0.Y) * track.Y;
    expect(Math.abs(along - 20 * Math.sin(crab))).toBeLessThan(TRUTH);
  });

  it("t > 0 is left of the direction of flight: toward the centre of a left turn, away from a right one's", () => {
    const R = 40,
      rate = V / R;
    for (const sign of [1, -1]) {
      const f = simulateFlight({ heading: 0.5, airspeed: V, manoeuvres: [{ kind: "turn", angle: sign * 2, rate }] });
      const centre = { X: -sign * R * Math.sin(0.5), Y: sign * R * Math.cos(0.5) };
      for (const t of [-15, -3, 3, 15]) {
        const p = f.toMap(50, t);
        expect(Math.abs(Math.hypot(p.X - centre.X, p.Y - centre.Y) - (R - sign * t))).toBeLessThan(TRUTH);
      }
    }
    // Flying due north, left is west.
    const north = simulateFlight({
      heading: Math.PI / 2,
      airspeed: V,
      manoeuvres: [{ kind: "straight", duration: 500 }],
    });
    expect(north.toMap(30, 5)).toBeNearPoint({ X: -5, Y: 30 }, TRUTH);
    // A cross-track scale k: t = 2 image units at k = 2.5 is 5 km.
    const scaled = simulateFlight({
      heading: Math.PI / 2,
      airspeed: V,
      crossScale: 2.5,
      manoeuvres: [{ kind: "straight", duration: 500 }],
    });
    expect(scaled.toMap(30, 2)).toBeNearPoint({ X: -5, Y: 30 }, TRUTH);
    expect(scaled.toImage(-5, 30)!.t).toBeCloseTo(2, 12);
  });
});

describe("simulateFlight: a wind that changes over the flight", () => {
  it("crabs by each end's wind at take-off and landing, and its truth inverts", () => {
    const V = 0.1,
      w0 = { X: 0, Y: 0.002 },
      w1 = { X: 0.003, Y: 0.011 };
    const f = simulateFlight({
      heading: 0.3,
      airspeed: V,
      wind: w0,
      windEnd: w1,
      manoeuvres: [{ kind: "straight", duration: 1000 }],
    });
    const crab = (W: { X: number; Y: number }) =>
      Math.atan2(-W.X * Math.sin(0.3) + W.Y * Math.cos(0.3), V + W.X * Math.cos(0.3) + W.Y * Math.sin(0.3));
    expect(Math.abs(f.crabAt(0) - crab(w0))).toBeLessThan(1e-15);
    expect(Math.abs(f.crabAt(1000) - crab(w1))).toBeLessThan(1e-15);
    const mid = { X: (w0.X + w1.X) / 2, Y: (w0.Y + w1.Y) / 2 };
    expect(Math.abs(f.crabAt(500) - crab(mid))).toBeLessThan(1e-15);
    // Position: the integral of V h + W(T), the wind's mean over the flight.
    const p = f.positionAt(1000);
    expect(
      Math.hypot(p.X - (1000 * V * Math.cos(0.3) + 1000 * mid.X), p.Y - (1000 * V * Math.sin(0.3) + 1000 * mid.Y)),
    ).toBeLessThan(1e-9);
    for (const [S, t] of [
      [10, 20],
      [50, -15],
      [90, 3],
    ] as const) {
      const q = f.toMap(S, t),
        back = f.toImage(q.X, q.Y)!;
      expect(Math.abs(back.S - S)).toBeLessThan(1e-9);
      expect(Math.abs(back.t - t)).toBeLessThan(1e-9);
    }
  });
});
