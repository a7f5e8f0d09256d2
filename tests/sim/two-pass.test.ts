import { describe, expect, it } from "vitest";
import { simulateFlight } from "../../src/sim";
import { CHUKCHI_FLIGHT, chukchi } from "../../src/sim/chukchi";
import { isoInstant } from "../../src/sim/instant";
import { CHUKCHI_PASS_B } from "../../src/sim/pass-flights";
import { twoPass, TIME_MARK_KM, type TwoPass } from "../../src/sim/two-pass";
import { chukchiTwoPassSpec, pairSpec } from "../../src/sim/two-pass-cases";
import { parseInstant } from "../../src/tracks";

const TRUTH = 1e-9; // km
const DAY = 86_400;
const tp = twoPass(chukchiTwoPassSpec());
const [A, B] = tp.passes;

/** Seconds from pass A's take-off to time T of a pass, through the times as written (ISO 8601 with a zone). */
const fromA = (p: (typeof tp.passes)[number], T: number) =>
  ((parseInstant(isoInstant(p.spec.takeoffMs, p.spec.zoneMinutes)) as number) -
    (parseInstant(isoInstant(A.spec.takeoffMs, A.spec.zoneMinutes)) as number)) /
    1000 +
  T;

const degRange = (f: ReturnType<typeof simulateFlight>, what: "crabAt" | "headingAt") => {
  const v = Array.from({ length: 101 }, (_, i) => (f[what]((f.duration * i) / 100) * 180) / Math.PI);
  return [Math.min(...v), Math.max(...v)] as const;
};

describe("the Chukchi scene flown twice, a day apart, over drifting ice", () => {
  it("flies the single-strip sample's flight first and a second pass of its own curvature, wind and crab", () => {
    expect(A.spec.flight).toBe(CHUKCHI_FLIGHT);
    expect(B.spec.flight).toBe(CHUKCHI_PASS_B);
    const [ca0, ca1] = degRange(A.flight, "crabAt"),
      [cb0, cb1] = degRange(B.flight, "crabAt");
    expect(ca0).toBeGreaterThan(3);
    expect(ca1).toBeLessThan(4);
    expect(cb0).toBeGreaterThan(-3.6);
    expect(cb1).toBeLessThan(-2.3);
    const [ha0, ha1] = degRange(A.flight, "headingAt"),
      [hb0, hb1] = degRange(B.flight, "headingAt");
    expect(ha1 - ha0).not.toBeCloseTo(hb1 - hb0, 0);
    // A day apart: B took off 24.75 h after A, as written in AKDT.
    expect(isoInstant(A.spec.takeoffMs, A.spec.zoneMinutes)).toBe("2024-04-16T10:20:00.000-08:00");
    expect(fromA(B, 0) / 3600).toBe(24.75);
  });

  it("keeps the coast and fast ice where they are: every control's truth is its landmark, on both strips", () => {
    const { scene } = chukchi(1978);
    for (const p of tp.passes) {
      expect(p.controls.length).toBe(9);
      for (const c of p.controls) {
        const l = scene.landmarks.find((m) => m.id === c.id)!;
        expect({ X: c.trueX, Y: c.trueY }).toBeNearPoint(l, TRUTH);
        // Its strip position is where this pass's flight images the landmark.
        expect(p.flight.toMap(c.S, c.t), `${p.spec.id} ${c.id}`).toBeNearPoint(l, TRUTH);
      }
    }
    // One map pick serves both strips (a coast point typed once).
    expect(B.controls.map((c) => [c.X, c.Y])).toEqual(A.controls.map((c) => [c.X, c.Y]));
    expect(tp.drift.offEdge(A.controls[1]!.trueX, A.controls[1]!.trueY)).toBeLessThan(0);
  });

  it("puts each sighting where the beam crossed the floe, at the instant it crossed it", () => {
    for (const p of tp.passes) {
      for (const s of p.sightings) {
        // The strip position is the flight's exact image of the floe's true position then...
        expect(p.flight.toMap(s.S, s.t), `${p.spec.id} ${s.floe}`).toBeNearPoint(s, TRUTH);
        const img = p.flight.toImage(s.X, s.Y)!;
        expect(Math.abs(img.T - s.T)).toBeLessThan(1e-6);
        // ... and that position is the floe's, moved by the field from pass A's sighting over the time between (from the ISO times).
        const f = tp.floes.find((g) => g.id === s.floe)!;
        const dt = fromA(p, s.T) - fromA(A, A.flight.timeAt(f.S));
        expect(tp.drift.move(f.X, f.Y, dt), `${p.spec.id} ${s.floe}`).toBeNearPoint(s, TRUTH);
      }
    }
    // On pass A the floes are where the scene put them; during a pass's own minutes they still move.
    for (const s of A.sightings) {
      const f = tp.floes.find((g) => g.id === s.floe)!;
      expect(s).toMatchObject({ S: f.S, t: f.t, X: f.X, Y: f.Y, angle: 0 });
    }
    const s = B.sightings[10]!,
      v = tp.drift.velocityAt(s.X, s.Y);
    expect(Math.hypot(v.X, v.Y) * 600).toBeGreaterThan(0.02); // 10 minutes of the pass: tens of metres
  });

  it("gives each leg's true drift: a day, several km, faster away from the fast-ice edge", () => {
    expect(tp.legs.length).toBeGreaterThanOrEqual(25);
    const rows = tp.legs.map((l) => {
      const a = A.sightings.find((s) => s.floe === l.floe)!,
        b = B.sightings.find((s) => s.floe === l.floe)!;
      expect(l.dX).toBeCloseTo(b.X - a.X, 12);
      expect(l.dY).toBeCloseTo(b.Y - a.Y, 12);
      expect(l.dtSeconds).toBeCloseTo(fromA(B, b.T) - fromA(A, a.T), 6);
      return { d: tp.drift.offLine(a.X, a.Y), speed: Math.hypot(l.dX, l.dY) / (l.dtSeconds / DAY), dt: l.dtSeconds };
    });
    for (const r of rows) {
      expect(r.dt / 3600).toBeGreaterThan(24.4);
      expect(r.dt / 3600).toBeLessThan(25.1);
      // Chord over a day <= the path, 9 (1 - exp(-d / 4)) km/day along the shear line, d seaward of it
      // (the line swings with the coast, 27 km from bend to bend: measured 0.954 of it at least).
      expect(r.speed).toBeLessThanOrEqual(9 * -Math.expm1(-r.d / 4) + 1e-9);
      expect(r.speed).toBeGreaterThan(0.94 * 9 * -Math.expm1(-r.d / 4));
    }
    const mean = rows.reduce((a, r) => a + r.speed, 0) / rows.length;
    expect(mean).toBeGreaterThan(5);
    expect(mean).toBeLessThan(9);
    // The shear: the nearest floes drift at under half the farthest ones' speed.
    rows.sort((a, b) => a.d - b.d);
    expect(rows[0]!.speed).toBeLessThan(0.5 * rows[rows.length - 1]!.speed);
  });

  it("leaves out the floes whose drift would run them into the fast ice, a landmark or another floe", () => {
    expect(tp.dropped.length).toBeLessThanOrEqual(4);
    for (const d of tp.dropped) expect(d.why).toMatch(/^on pass [12] it would touch /);
    // The kept ones are clear of one another on both strips, at each one's own sighting time.
    for (const [p, pass] of [A, B].entries()) {
      for (const s of pass.sightings) {
        const me = tp.floes.find((f) => f.id === s.floe)!;
        for (const q of tp.posesAt(p as 0 | 1, s.T)) {
          if (q.floe === me) continue;
          expect(Math.hypot(q.X - s.X, q.Y - s.Y)).toBeGreaterThan(q.floe.outline.radius + me.outline.radius);
        }
        expect(tp.surfaceAt(tp.posesAt(p as 0 | 1, s.T), s.X, s.Y).surface).toBe("floe");
      }
    }
  });

  it("gives each strip time marks every 10 km of film from the flight's ground speed", () => {
    for (const p of tp.passes) {
      expect(p.marks.map((m) => m.S)).toEqual([...Array.from({ length: 13 }, (_, i) => i * TIME_MARK_KM), 125]);
      for (const m of p.marks) expect(p.flight.sAt(m.T)).toBeCloseTo(m.S, 9);
      // 10 km at 95-105 m/s over the ground: 95-105 s between marks.
      for (let i = 1; i + 1 < p.marks.length; i++) {
        const dt = p.marks[i]!.T - p.marks[i - 1]!.T;
        expect(dt).toBeGreaterThan(95);
        expect(dt).toBeLessThan(105);
      }
    }
  });

  it("is deterministic", () => {
    const again = twoPass(chukchiTwoPassSpec());
    const plain = (t: TwoPass) => t.passes.map((p) => [p.controls, p.sightings, p.marks]);
    expect(plain(again)).toEqual(plain(tp));
    expect(again.legs).toEqual(tp.legs);
  });
});

describe("seeded strip pairs over the Chukchi layout", () => {
  it("fly, drift and see floes on both strips for every seed", () => {
    for (let seed = 1; seed <= 12; seed++) {
      const p = twoPass(pairSpec(seed));
      const [a, b] = p.passes;
      expect(a.controls.length, `seed ${seed}`).toBe(9);
      expect(b.controls.length, `seed ${seed}`).toBeGreaterThanOrEqual(6);
      expect(p.legs.length, `seed ${seed}`).toBeGreaterThanOrEqual(15);
      const dt = (b.spec.takeoffMs - a.spec.takeoffMs) / 3.6e6;
      expect(dt).toBeGreaterThanOrEqual(20);
      expect(dt).toBeLessThanOrEqual(30);
      for (const s of b.sightings) expect(b.flight.toMap(s.S, s.t)).toBeNearPoint(s, TRUTH);
      // Each pass its own wind: the crabs differ.
      expect(a.flight.crabAt(0)).not.toBeCloseTo(b.flight.crabAt(0), 2);
    }
  });

  it("draws each strip's map picks apart when asked", () => {
    const own = twoPass(pairSpec(3, { sharedMapPicks: false })),
      shared = twoPass(pairSpec(3));
    expect(own.passes[0].controls).toEqual(shared.passes[0].controls);
    expect(own.passes[1].controls.map((c) => c.X)).not.toEqual(shared.passes[1].controls.map((c) => c.X));
  });
});
