import { describe, expect, it } from "vitest";
import { chukchi } from "../../src/sim/chukchi";
import { driftField } from "../../src/sim/drift";
import { seededRng } from "../../src/sim";

const SEED = 1978;
const { flight, scene } = chukchi(SEED);
const table = scene.iceEdge();
const SPEC = { speedKmPerDay: 9, shearKm: 4 };
const drift = driftField(table, SPEC);
const DAY = 86_400;
const EXACT = 1e-9; // km

/** Points over the strip's swath, seeded. */
function swathPoints(n: number, stream: number) {
  const rng = seededRng(SEED, stream);
  return Array.from({ length: n }, () => flight.toMap(rng.uniform(2, 125), rng.uniform(-25, 25)));
}

/** The map point d km seaward of the shear line across the chord from the ground image of strip S (t = 0). */
function offLineAt(S: number, d: number) {
  const p = flight.toMap(S, 0),
    move = d - drift.offLine(p.X, p.Y);
  return { X: p.X - move * table.ey, Y: p.Y + move * table.ex };
}

describe("the drift field along the fast-ice edge", () => {
  it("puts its edge where the scene has it: fast ice and land landward, open water and floes seaward", () => {
    let fast = 0,
      sea = 0;
    for (const p of swathPoints(4000, 1)) {
      const s = scene.classify(p.X, p.Y),
        d = drift.offEdge(p.X, p.Y);
      if (s === "fastIce") {
        fast++;
        expect(d, `${p.X}, ${p.Y}`).toBeLessThanOrEqual(0);
      } else if (s === "floe" || (s === "water" && scene.seaward(p.X, p.Y) > 0)) {
        sea++;
        expect(d, `${p.X}, ${p.Y}`).toBeGreaterThan(0);
      }
    }
    expect(fast).toBeGreaterThan(100);
    expect(sea).toBeGreaterThan(1000);
  });

  it("leaves the fast ice, the coast and the land where they are", () => {
    for (const p of swathPoints(2000, 2)) {
      if (drift.offEdge(p.X, p.Y) > 0) continue;
      expect(drift.offLine(p.X, p.Y)).toBeLessThanOrEqual(0);
      expect(drift.move(p.X, p.Y, 3 * DAY)).toEqual({ X: p.X, Y: p.Y, angle: 0 });
      expect(drift.velocityAt(p.X, p.Y)).toEqual({ X: 0, Y: 0 });
      expect(drift.spinAt(p.X, p.Y)).toBe(0);
    }
  });

  it("runs a smooth shear line seaward of every bump of the edge, 1.2 km past the smoothed edge", () => {
    expect(drift.lineOffset).toBeGreaterThan(0.5);
    expect(drift.lineOffset).toBeLessThan(1.5);
    for (const p of swathPoints(2000, 7)) {
      expect(drift.offLine(p.X, p.Y)).toBeLessThanOrEqual(drift.offEdge(p.X, p.Y) + 1e-12);
      expect(drift.offLine(p.X, p.Y)).toBeGreaterThan(drift.offEdge(p.X, p.Y) - 2 * drift.lineOffset - 1);
    }
    // A floe far out does not follow the edge's 1.9 and 7.3 km wiggles: over a day its chord is nearly its
    // path (the coast's 27 km swing stays). Along the edge itself it was 0.83 (measured, seeds' first leg).
    for (const S of [20, 50, 80]) {
      const p = offLineAt(S, 15),
        q = drift.move(p.X, p.Y, DAY);
      expect(Math.hypot(q.X - p.X, q.Y - p.Y) / (drift.speedAt(15) * DAY)).toBeGreaterThan(0.95);
    }
  });

  it("moves the pack ice along the shear line at 9 (1 - exp(-d / 4)) km/day, keeping its distance d from it", () => {
    // Worked: 9 * (1 - e^-0.125) = 1.0575, (1 - e^-1) = 5.6891, (1 - e^-2.5) = 8.2612, (1 - e^-6) = 8.9777 km/day.
    for (const [S, d, want] of [
      [15, 0.5, 1.0575],
      [40, 4, 5.6891],
      [70, 10, 8.2612],
      [100, 24, 8.9777],
    ] as const) {
      const p = offLineAt(S, d);
      expect(drift.offLine(p.X, p.Y)).toBeCloseTo(d, 12);
      const v = drift.velocityAt(p.X, p.Y);
      expect(Math.hypot(v.X, v.Y) * DAY).toBeCloseTo(want, 4);
      // North-east, the way the flight runs (the chord), within the line's slope.
      expect((v.X * table.ex + v.Y * table.ey) / Math.hypot(v.X, v.Y)).toBeGreaterThan(0.9);
      // A second moves it by the velocity (unless it crosses one of the line's nodes, 0.2 km apart: 1 in 2,000).
      expect(drift.move(p.X, p.Y, 1)).toBeNearPoint({ X: p.X + v.X, Y: p.Y + v.Y }, 1e-12);
    }
    for (const p of swathPoints(500, 3)) {
      const d = drift.offLine(p.X, p.Y),
        q = drift.move(p.X, p.Y, 1.5 * DAY);
      if (d > 0) expect(drift.offLine(q.X, q.Y)).toBeCloseTo(d, 9);
    }
  });

  it("is a flow: moving by a then b is moving by a + b, and back by -a returns the start", () => {
    const rng = seededRng(SEED, 4);
    for (const p of swathPoints(300, 5)) {
      const a = rng.uniform(-DAY, DAY),
        b = rng.uniform(-DAY, DAY);
      const q = drift.move(p.X, p.Y, a),
        r = drift.move(q.X, q.Y, b),
        s = drift.move(p.X, p.Y, a + b);
      expect(r).toBeNearPoint(s, EXACT);
      expect(q.angle + r.angle).toBeCloseTo(s.angle, 12);
      expect(drift.move(q.X, q.Y, -a)).toBeNearPoint(p, EXACT);
    }
  });

  it("matches a Runge-Kutta integration of its own velocity over a day (an independent path)", () => {
    const h = 1;
    for (const p of swathPoints(40, 6)
      .filter((q) => drift.offLine(q.X, q.Y) > 0.5)
      .slice(0, 6)) {
      let x = p.X,
        y = p.Y;
      for (let s = 0; s < DAY; s += h) {
        const k1 = drift.velocityAt(x, y),
          k2 = drift.velocityAt(x + (h / 2) * k1.X, y + (h / 2) * k1.Y),
          k3 = drift.velocityAt(x + (h / 2) * k2.X, y + (h / 2) * k2.Y),
          k4 = drift.velocityAt(x + h * k3.X, y + h * k3.Y);
        x += (h / 6) * (k1.X + 2 * k2.X + 2 * k3.X + k4.X);
        y += (h / 6) * (k1.Y + 2 * k2.Y + 2 * k3.Y + k4.Y);
      }
      // The field turns at each 0.2 km node of the line, where a step straddling it errs by up to
      // h |v| times the turn: first order in h (measured up to 1.6e-3 km at h = 60 s, 1e-4 at 3 s).
      expect(drift.move(p.X, p.Y, DAY)).toBeNearPoint({ X: x, Y: y }, 1e-4);
    }
  });

  it("turns a floe at half the shear's vorticity, -q'(d) / 2, clockwise where the speed grows seaward", () => {
    for (const d of [0.5, 3, 12]) {
      const p = offLineAt(60, d),
        h = 1e-4;
      const dq = (drift.speedAt(d + h) - drift.speedAt(d - h)) / (2 * h);
      expect(drift.spinAt(p.X, p.Y) / (-dq / 2)).toBeCloseTo(1, 6);
      expect(drift.spinAt(p.X, p.Y)).toBeLessThan(0);
      expect(drift.move(p.X, p.Y, DAY).angle).toBeCloseTo(drift.spinAt(p.X, p.Y) * DAY, 12);
    }
    // Drifting the other way, the turn changes sign.
    const back = driftField(table, { ...SPEC, speedKmPerDay: -9 }),
      p = offLineAt(60, 3);
    expect(back.spinAt(p.X, p.Y)).toBeCloseTo(-drift.spinAt(p.X, p.Y), 15);
    expect(back.move(p.X, p.Y, DAY)).toBeNearPoint(drift.move(p.X, p.Y, -DAY), EXACT);
  });

  it("refuses a field without shear, and points or drifts beyond its edge table", () => {
    expect(() => driftField(table, { speedKmPerDay: 9, shearKm: 0 })).toThrow(/shear > 0/);
    expect(() => driftField(table, { speedKmPerDay: NaN, shearKm: 4 })).toThrow(/finite speed/);
    const end = offLineAt(124, 5);
    expect(() => drift.move(end.X, end.Y, 60 * DAY)).toThrow(/beyond the fast-ice edge's table/);
    const far = { X: end.X + 200 * table.ex, Y: end.Y + 200 * table.ey };
    expect(() => drift.offEdge(far.X, far.Y)).toThrow(/beyond the fast-ice edge's table/);
  });
});
