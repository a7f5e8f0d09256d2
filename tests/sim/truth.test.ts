import fc from "fast-check";
import { describe, expect, it } from "vitest";
import { simulateFlight, type FlightSpec, type Vec } from "../../src/sim";

const V = 0.1; // km/s
const TRUTH = 1e-9; // km

const rot = (v: Vec, a: number): Vec => ({
  X: v.X * Math.cos(a) - v.Y * Math.sin(a),
  Y: v.X * Math.sin(a) + v.Y * Math.cos(a),
});

/** Random flights: a straight leg, one turn of up to 115 deg (radius >= 20 km) with roll-in, a straight leg; wind, wander. */
const flightSpec = (): fc.Arbitrary<FlightSpec> =>
  fc
    .record({
      heading: fc.double({ min: -Math.PI, max: Math.PI, noNaN: true }),
      windSpeed: fc.double({ min: 0, max: 0.03, noNaN: true }),
      windDir: fc.double({ min: -Math.PI, max: Math.PI, noNaN: true }),
      angle: fc.double({ min: 0.2, max: 2, noNaN: true }),
      left: fc.boolean(),
      rate: fc.double({ min: 0.002, max: 0.005, noNaN: true }),
      roll: fc.double({ min: 0, max: 20, noNaN: true }),
      legs: fc.tuple(fc.double({ min: 100, max: 500, noNaN: true }), fc.double({ min: 100, max: 500, noNaN: true })),
      wander: fc.double({ min: 0, max: 0.06, noNaN: true }),
      seed: fc.integer({ min: 0, max: 2 ** 31 }),
    })
    .map((r) => ({
      heading: r.heading,
      airspeed: V,
      wind: { X: r.windSpeed * Math.cos(r.windDir), Y: r.windSpeed * Math.sin(r.windDir) },
      wander: { amplitude: r.wander, periods: [300, 1200] as const, seed: r.seed },
      manoeuvres: [
        { kind: "straight" as const, duration: r.legs[0] },
        { kind: "turn" as const, angle: r.left ? r.angle : -r.angle, rate: r.rate, rollTime: r.roll },
        { kind: "straight" as const, duration: r.legs[1] },
      ],
    }));

describe("exact truth: image <-> map", () => {
  it("image -> map -> image returns (S, t) within 1e-9 km", () => {
    fc.assert(
      fc.property(
        flightSpec(),
        fc.double({ min: 0.02, max: 0.98, noNaN: true }),
        fc.double({ min: -8, max: 8, noNaN: true }),
        (spec, u, t) => {
          const f = simulateFlight(spec);
          const S = f.sRange[0] + u * (f.sRange[1] - f.sRange[0]);
          const p = f.toMap(S, t);
          const back = f.toImage(p.X, p.Y);
          expect(back).toBeDefined();
          expect(Math.abs(back!.S - S)).toBeLessThan(TRUTH);
          expect(Math.abs(back!.t - t)).toBeLessThan(TRUTH);
          expect(Math.abs(back!.T - f.timeAt(S))).toBeLessThan(TRUTH / V);
        },
      ),
      { numRuns: 150 },
    );
  });

  it("points abeam at the film's first and last lines come back, at T = 0 and T = duration", () => {
    // At an end node g is rounding (~1e-15 km), not 0: an exact-zero test dropped these points.
    fc.assert(
      fc.property(flightSpec(), fc.boolean(), fc.double({ min: -8, max: 8, noNaN: true }), (spec, last, t) => {
        const f = simulateFlight(spec);
        const S = f.sRange[last ? 1 : 0],
          p = f.toMap(S, t);
        const back = f.toImage(p.X, p.Y);
        expect(back).toBeDefined();
        expect(Math.abs(back!.S - S)).toBeLessThan(TRUTH);
        expect(Math.abs(back!.t - t)).toBeLessThan(TRUTH);
        expect(Math.abs(back!.T - (last ? f.duration : 0))).toBeLessThan(TRUTH / V);
      }),
      { numRuns: 300 },
    );
  });

  it("map -> image -> map returns the point within 1e-9 km", () => {
    fc.assert(
      fc.property(
        flightSpec(),
        fc.double({ min: 0.1, max: 0.9, noNaN: true }),
        fc.double({ min: -8, max: 8, noNaN: true }),
        fc.double({ min: -2, max: 2, noNaN: true }),
        (spec, u, across, along) => {
          const f = simulateFlight(spec);
          const T = u * f.duration,
            c = f.positionAt(T),
            psi = f.headingAt(T);
          const P = {
            X: c.X + along * Math.cos(psi) - across * Math.sin(psi),
            Y: c.Y + along * Math.sin(psi) + across * Math.cos(psi),
          };
          const img = f.toImage(P.X, P.Y);
          expect(img).toBeDefined();
          expect(f.toMap(img!.S, img!.t)).toBeNearPoint(P, TRUTH);
        },
      ),
      { numRuns: 150 },
    );
  });

  it("rotating the heading and the wind by an angle rotates every truth position by that angle", () => {
    fc.assert(
      fc.property(
        flightSpec(),
        fc.double({ min: -Math.PI, max: Math.PI, noNaN: true }),
        fc.array(fc.tuple(fc.double({ min: 0, max: 1, noNaN: true }), fc.double({ min: -25, max: 25, noNaN: true })), {
          minLength: 1,
          maxLength: 8,
        }),
        (spec, angle, pts) => {
          const f = simulateFlight(spec);
          const g = simulateFlight({ ...spec, heading: spec.heading + angle, wind: rot(spec.wind!, angle) });
          expect(Math.abs(g.sRange[1] - f.sRange[1])).toBeLessThan(TRUTH);
          const top = Math.min(f.sRange[1], g.sRange[1]);
          for (const [u, t] of pts) {
            expect(g.toMap(u * top, t)).toBeNearPoint(rot(f.toMap(u * top, t), angle), TRUTH);
          }
        },
      ),
      { numRuns: 150 },
    );
  });

  it("a point the beam never swept has no image; S and T outside the flight are refused by name", () => {
    const f = simulateFlight({ heading: 0, airspeed: V, manoeuvres: [{ kind: "straight", duration: 100 }] });
    expect(f.toImage(-3, 4)).toBeUndefined();
    expect(f.toImage(11, 4)).toBeUndefined();
    expect(f.toImage(0, 4)).toEqual({ S: 0, t: 4, T: 0 });
    for (const [X, Y] of [
      [NaN, 4],
      [Infinity, 0],
      [5, -Infinity],
    ] as const)
      expect(f.toImage(X, Y)).toBeUndefined();
    expect(() => f.timeAt(10.5)).toThrow(/S = 10.5 lies outside the film/);
    expect(() => f.positionAt(-1)).toThrow(/T = -1 s lies outside the flight/);
  });

  it("a point past a turn's centre is abeam more than once: the shortest range wins", () => {
    // Half a circle of radius 20 km: a point 30 km left of the start, 10 km past the centre, is
    // abeam at the start (t = 30) and again at the end, flying west, 10 km to the left.
    const R = 20;
    const f = simulateFlight({ heading: 0, airspeed: V, manoeuvres: [{ kind: "turn", angle: Math.PI, rate: V / R }] });
    const img = f.toImage(0, 30)!;
    expect(img.t).toBeCloseTo(10, 9);
    expect(img.S).toBeCloseTo(Math.PI * R, 9);
  });

  it("rejects impossible flights with the manoeuvre named", () => {
    const m = [{ kind: "straight" as const, duration: 10 }];
    expect(() => simulateFlight({ heading: 0, airspeed: V, wind: { X: 0.1, Y: 0 }, manoeuvres: m })).toThrow(
      /airspeed > \|wind\|/,
    );
    expect(() => simulateFlight({ heading: 0, airspeed: V, manoeuvres: [] })).toThrow(/at least one manoeuvre/);
    expect(() => simulateFlight({ heading: 0, airspeed: V, manoeuvres: [{ kind: "straight", duration: 0 }] })).toThrow(
      /manoeuvre 0/,
    );
    const short = { kind: "turn" as const, angle: 0.01, rate: 0.005, rollTime: 10 };
    expect(() => simulateFlight({ heading: 0, airspeed: V, manoeuvres: [...m, short] })).toThrow(
      /manoeuvre 1 \(turn\): .*too short/,
    );
    const wander = { amplitude: 0.05, periods: [300, 100] as const, seed: 1 };
    expect(() => simulateFlight({ heading: 0, airspeed: V, wander, manoeuvres: m })).toThrow(/wander needs/);
    expect(() => simulateFlight({ heading: 0, airspeed: V, crossScale: 0, manoeuvres: m })).toThrow(/crossScale > 0/);
    expect(() => simulateFlight({ heading: 0, airspeed: V, filmDrift: -1, manoeuvres: m })).toThrow(/filmDrift > -1/);
  });
});
