import fc from "fast-check";
import { describe, expect, it } from "vitest";
import { isoInstant } from "../../src/sim/instant";
import { parseInstant } from "../../src/tracks";

describe("instants written as ISO 8601 with a zone", () => {
  it("writes local time and its offset", () => {
    expect(isoInstant(Date.UTC(2024, 3, 16, 18, 20), -480)).toBe("2024-04-16T10:20:00.000-08:00");
    expect(isoInstant(Date.UTC(2024, 3, 16, 18, 20, 5, 250), 0)).toBe("2024-04-16T18:20:05.250Z");
    // Over a change of day and year, and a zone of whole minutes east of UTC.
    expect(isoInstant(Date.UTC(2024, 0, 1, 3, 30), -300)).toBe("2023-12-31T22:30:00.000-05:00");
    expect(isoInstant(Date.UTC(2023, 11, 31, 20, 0), 345)).toBe("2024-01-01T01:45:00.000+05:45");
    // Rounded to the millisecond.
    expect(isoInstant(Date.UTC(2024, 3, 16) + 0.6, 0)).toBe("2024-04-16T00:00:00.001Z");
  });

  it("is read back by the tracks' strict reader as the same instant, to the millisecond", () => {
    fc.assert(
      fc.property(
        fc.integer({ min: Date.UTC(1950, 0, 1), max: Date.UTC(2100, 0, 1) }),
        fc.integer({ min: -12 * 60, max: 14 * 60 }),
        (ms, zone) => {
          expect(parseInstant(isoInstant(ms, zone))).toBe(ms);
        },
      ),
      { numRuns: 500 },
    );
  });

  it("refuses what it cannot write", () => {
    expect(() => isoInstant(NaN, 0)).toThrow(/finite instant/);
    expect(() => isoInstant(0, 30.5)).toThrow(/whole minutes/);
    expect(() => isoInstant(0, 19 * 60)).toThrow(/18 h/);
    expect(() => isoInstant(Date.UTC(10000, 0, 1), 0)).toThrow(/four-digit/);
  });
});
