/** Instants written as ISO 8601 with a zone, for the simulator's times along a strip. */

const MS_PER_MINUTE = 60_000;
/** A zone offset is whole minutes within +-18 h (ISO 8601 and JavaScript's Temporal allow no more). */
const MAX_ZONE_MINUTES = 18 * 60;

const two = (n: number) => String(n).padStart(2, "0");

/**
 * The instant `ms` (since 1970-01-01T00:00Z, rounded to the millisecond) as local time in the
 * zone `zoneMinutes` east of UTC, with its offset: "Z" for UTC, else "+hh:mm" or "-hh:mm".
 *
 * @example isoInstant(Date.UTC(2024, 3, 16, 18, 20), -480) // "2024-04-16T10:20:00.000-08:00"
 */
export function isoInstant(ms: number, zoneMinutes: number): string {
  if (!Number.isFinite(ms) || !Number.isInteger(zoneMinutes) || Math.abs(zoneMinutes) > MAX_ZONE_MINUTES)
    throw new RangeError(
      `need a finite instant and a zone of whole minutes within +-18 h, got ${ms} and ${zoneMinutes}`,
    );
  const d = new Date(Math.round(ms) + zoneMinutes * MS_PER_MINUTE);
  const year = d.getUTCFullYear();
  if (year < 0 || year > 9999) throw new RangeError(`year ${year} has no four-digit ISO 8601 form`);
  const date = `${String(year).padStart(4, "0")}-${two(d.getUTCMonth() + 1)}-${two(d.getUTCDate())}`;
  const time = `${two(d.getUTCHours())}:${two(d.getUTCMinutes())}:${two(d.getUTCSeconds())}.${String(d.getUTCMilliseconds()).padStart(3, "0")}`;
  const a = Math.abs(zoneMinutes);
  const zone = zoneMinutes === 0 ? "Z" : `${zoneMinutes < 0 ? "-" : "+"}${two(Math.floor(a / 60))}:${two(a % 60)}`;
  return `${date}T${time}${zone}`;
}
