// A strip's clock: hand-worked marks, the refusals, and the simulator's exact imaging times as the reference.
import { describe, expect, it } from "vitest";
import { parseInstant } from "../../src/geometry";
import { simulateFlight } from "../../src/sim";
import { lineEndS, stripClock, stripTimeProblem, type StripTime } from "../../src/strip";

const marks = (...m: [number, string][]): StripTime => ({ marks: m.map(([S, time]) => ({ S, time })) });

describe("strip clock", () => {
  it("start and end: linear from S = 0 at P0 to the flight line's end at P1, in the start's zone", () => {
    const line = { p0: [0, 500], p1: [2500, 500], mirrored: false, pixelAlong: 0.05, pixelAcross: 0.05 } as const;
    expect(lineEndS(line)).toBe(125);
    const c = stripClock({ start: "2024-03-01T06:00-08:00", end: "2024-03-01T14:25Z" }, lineEndS(line));
    // 06:00-08:00 is 14:00Z: 25 minutes over 125 units, 12 s a unit.
    expect(c.range).toEqual([0, 125]);
    expect(c.timeAt(50)).toEqual({ time: "2024-03-01T06:10:00-08:00", extrapolated: false });
    expect(c.timeAt(125)).toEqual({ time: "2024-03-01T06:25:00-08:00", extrapolated: false });
  });

  it("marks: linear between each pair; beyond the ends on the nearest interval's rate, flagged", () => {
    // 10 s a unit from S 10 to 20, then 60 s a unit to S 30; the day changes at S 25.
    const c = stripClock(
      marks([10, "2024-12-31T23:50:00Z"], [20, "2024-12-31T23:51:40Z"], [30, "2025-01-01T00:01:40Z"]),
      0,
    );
    expect(c.timeAt(15)).toEqual({ time: "2024-12-31T23:50:50Z", extrapolated: false });
    expect(c.timeAt(25)).toEqual({ time: "2024-12-31T23:56:40Z", extrapolated: false });
    expect(c.timeAt(28.5)).toEqual({ time: "2025-01-01T00:00:10Z", extrapolated: false });
    expect(c.timeAt(5)).toEqual({ time: "2024-12-31T23:49:10Z", extrapolated: true });
    expect(c.timeAt(31)).toEqual({ time: "2025-01-01T00:02:40Z", extrapolated: true });
    expect(c.at(20).ms).toBe(parseInstant("2024-12-31T23:51:40Z"));
  });

  it("refuses marks that do not increase, times without a zone, one mark, an end before the start", () => {
    const at = (t: StripTime) => stripTimeProblem(t, 100);
    expect(at(marks([0, "2024-03-01T06:00Z"], [0, "2024-03-01T06:10Z"]))).toEqual({
      path: "marks[1].S",
      what: "should be greater than the mark before's (0): marks run in increasing S",
    });
    expect(at(marks([0, "2024-03-01T06:00Z"], [5, "2024-03-01T06:10Z"], [4, "2024-03-01T06:20Z"]))?.path).toBe(
      "marks[2].S",
    );
    expect(at(marks([0, "2024-03-01T06:00Z"], [5, "2024-03-01T05:10Z"]))).toEqual({
      path: "marks[1].time",
      what: "should be later than the mark before's (2024-03-01T06:00Z): the film runs forward in time",
    });
    // The same instant written in two zones is no rate either.
    expect(at(marks([0, "2024-03-01T06:00Z"], [5, "2024-03-01T07:00+01:00"]))?.path).toBe("marks[1].time");
    expect(at(marks([0, "2024-03-01T06:00"], [5, "2024-03-01T07:00Z"]))).toEqual({
      path: "marks[0].time",
      what: "'2024-03-01T06:00' has no time zone: add Z for UTC or the offset, e.g. 2024-03-01T06:00Z or 2024-03-01T06:00-08:00",
    });
    expect(at(marks([0, "2024-03-01T06:00Z"]))?.path).toBe("marks");
    expect(at({ start: "2024-03-01T06:00Z", end: "2024-03-01T06:00Z" })?.path).toBe("end");
    expect(at({ start: "March 1st", end: "2024-03-01T06:00Z" })?.path).toBe("start");
    expect(() => stripClock({ start: "2024-03-01T07:00Z", end: "2024-03-01T06:00Z" }, 100)).toThrow(
      /^end: should be later than the start/,
    );
  });

  it("marks every 15 km of a simulated 130 km flight in a changing wind give each S's imaging time within 1 s (one rate for the whole strip: 52 s)", () => {
    // The film runs with the ground speed, which the wind changes: time is not linear in S.
    const flight = simulateFlight({
      heading: 0.3,
      airspeed: 0.1,
      manoeuvres: [{ kind: "straight", duration: 1400 }],
      wind: { X: -0.02, Y: 0.005 },
      windEnd: { X: 0.015, Y: -0.01 },
    });
    const t0 = Date.UTC(2024, 2, 1, 6);
    const iso = (T: number) => new Date(t0 + T * 1000).toISOString();
    const [s0, s1] = flight.sRange;
    const at: [number, string][] = [];
    for (let S = s0; S < s1; S += 15) at.push([S, iso(flight.timeAt(S))]);
    const c = stripClock(marks(...at), 0);
    // One rate over the whole strip (its first and last marks only) misses by more.
    const ends = stripClock(marks(at[0]!, at.at(-1)!), 0);
    let worst = 0,
      linear = 0;
    for (let S = s0; S < at.at(-1)![0]; S += 0.5) {
      const truth = t0 + flight.timeAt(S) * 1000;
      worst = Math.max(worst, Math.abs(c.at(S).ms - truth) / 1000);
      linear = Math.max(linear, Math.abs(ends.at(S).ms - truth) / 1000);
    }
    expect(worst).toBeLessThan(1);
    expect(linear).toBeGreaterThan(40);
  });
});
