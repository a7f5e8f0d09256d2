// Writing an instant back as ISO 8601 in a zone: against Date's own toISOString, and read back by parseInstant.
import fc from "fast-check";
import { describe, expect, it } from "vitest";
import { formatInstant, parseInstant, zoneOfInstant } from "../../src/geometry";

describe("formatInstant", () => {
  it("in UTC writes what Date.toISOString writes, without the milliseconds when there are none", () => {
    fc.assert(
      fc.property(fc.integer({ min: Date.UTC(1000, 0, 1), max: Date.UTC(9999, 11, 31, 23, 59, 59, 999) }), (ms) => {
        const iso = new Date(ms).toISOString();
        expect(formatInstant(ms, 0)).toBe(ms % 1000 === 0 ? iso.replace(".000Z", "Z") : iso);
      }),
    );
  });

  it("in a zone writes the local clock and the offset, and parseInstant reads back the instant and the zone", () => {
    expect(formatInstant(Date.UTC(2024, 0, 1, 3, 30), -300)).toBe("2023-12-31T22:30:00-05:00");
    expect(formatInstant(Date.UTC(2024, 1, 29, 23, 0, 0, 250), 90)).toBe("2024-03-01T00:30:00.250+01:30");
    fc.assert(
      fc.property(
        fc.integer({ min: Date.UTC(1900, 0, 1), max: Date.UTC(2100, 0, 1) }),
        fc.integer({ min: -23 * 60 - 59, max: 23 * 60 + 59 }),
        (ms, offset) => {
          const text = formatInstant(ms, offset) as string;
          expect(parseInstant(text)).toBe(ms);
          expect(zoneOfInstant(text)).toBe(offset);
        },
      ),
    );
  });

  it("rounds to the millisecond, and refuses a year ISO's four digits cannot hold", () => {
    expect(formatInstant(Date.UTC(2024, 0, 1) + 0.6, 0)).toBe("2024-01-01T00:00:00.001Z");
    expect(formatInstant(Date.UTC(10000, 0, 1), 0)).toBeInstanceOf(Error);
    expect(formatInstant(Date.UTC(-1, 0, 1), 0)).toBeInstanceOf(Error);
    expect(formatInstant(NaN, 0)).toBeInstanceOf(Error);
  });

  it("zoneOfInstant: Z is 0, offsets in minutes east, a zoneless time refused as parseInstant refuses it", () => {
    expect(zoneOfInstant("2024-03-01T06:05Z")).toBe(0);
    expect(zoneOfInstant("2024-03-01T06:05-0830")).toBe(-510);
    expect(zoneOfInstant("2024-03-01T06:05+05")).toBe(300);
    expect((zoneOfInstant("2024-03-01T06:05") as Error).message).toBe(
      (parseInstant("2024-03-01T06:05") as Error).message,
    );
  });
});
