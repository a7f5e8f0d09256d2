/** Times as people write them from film marks: ISO 8601 with a zone, read strictly to an absolute instant, and written back in a zone (here, not in src/tracks, so that io and state read them too: DESIGN.md, Layout). */

/**
 * Date and time of day, then the zone (RFC 3339's profile of ISO 8601, seconds and fraction
 * optional, "T" or a space, "+hh", "+hhmm" or "+hh:mm"). No zone is refused: Date.parse would
 * take the computer's own zone, and a leg's dt would depend on where the file is opened.
 */
const ISO =
  /^(\d{4})-(\d{2})-(\d{2})[Tt ](\d{2}):(\d{2})(?::(\d{2})(?:[.,](\d{1,9}))?)?(?:([Zz])|([+-])(\d{2})(?::?(\d{2}))?)$/;

const MS_PER_MINUTE = 60_000;

const isLeap = (y: number) => (y % 4 === 0 && y % 100 !== 0) || y % 400 === 0;
const daysIn = (y: number, m: number) => [31, isLeap(y) ? 29 : 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31][m - 1]!;

/** An instant and the zone offset it was written in (minutes east of UTC). */
interface Read {
  readonly ms: number;
  readonly offsetMinutes: number;
}

function read(text: string): Read | Error {
  const m = ISO.exec(text.trim());
  if (!m) {
    const zoneless = /^\d{4}-\d{2}-\d{2}[Tt ]\d{2}:\d{2}(:\d{2}([.,]\d+)?)?$/.test(text.trim());
    return new Error(
      zoneless
        ? `'${text}' has no time zone: add Z for UTC or the offset, e.g. ${text.trim()}Z or ${text.trim()}-08:00`
        : `'${text}' is not an ISO 8601 time with a zone, e.g. 2024-03-01T14:05:00Z or 2024-03-01T06:05-08:00`,
    );
  }
  const [year, month, day, hour, minute] = m.slice(1, 6).map(Number) as [number, number, number, number, number];
  const second = m[6] === undefined ? 0 : Number(m[6]);
  if (month < 1 || month > 12) return new Error(`'${text}': there is no month ${month}`);
  if (day < 1 || day > daysIn(year, month)) return new Error(`'${text}': month ${month} of ${year} has no day ${day}`);
  if (hour > 23 || minute > 59) return new Error(`'${text}': no such time of day (00:00 to 23:59)`);
  if (second > 59) return new Error(`'${text}': seconds run 00 to 59 (leap seconds are not counted)`);
  let offsetMinutes = 0;
  if (m[9] !== undefined) {
    const oh = Number(m[10]),
      om = m[11] === undefined ? 0 : Number(m[11]);
    if (oh > 23 || om > 59) return new Error(`'${text}': the zone offset ${m[9]}${m[10]}:${m[11] ?? "00"} is not one`);
    offsetMinutes = (m[9] === "-" ? -1 : 1) * (oh * 60 + om);
  }
  const fraction = m[7] === undefined ? 0 : Number(`0.${m[7]}`);
  // Date.UTC reads years 0-99 as 1900-1999; setUTCFullYear keeps the year as written.
  const d = new Date(0);
  d.setUTCFullYear(year, month - 1, day);
  d.setUTCHours(hour, minute, second, 0);
  return { ms: d.getTime() + fraction * 1000 - offsetMinutes * MS_PER_MINUTE, offsetMinutes };
}

/**
 * The instant a time names, in ms since 1970-01-01T00:00Z, or an Error saying what is wrong.
 * Leap seconds (":60") are refused: JavaScript's clock, like POSIX time, does not count them.
 *
 * @example parseInstant("2023-12-31T22:30-05:00") // Date.UTC(2024, 0, 1, 3, 30)
 */
export function parseInstant(text: string): number | Error {
  const r = read(text);
  return r instanceof Error ? r : r.ms;
}

/**
 * The zone a time is written in, as minutes east of UTC (Z: 0), or an Error as parseInstant's.
 *
 * @example zoneOfInstant("2024-03-01T06:05-08:00") // -480
 */
export function zoneOfInstant(text: string): number | Error {
  const r = read(text);
  return r instanceof Error ? r : r.offsetMinutes;
}

const pad = (n: number, width = 2) => String(n).padStart(width, "0");

/**
 * An instant (ms since 1970, rounded to the millisecond) written as ISO 8601 in the zone
 * `offsetMinutes` east of UTC ("Z" for 0), seconds always, milliseconds where there are any;
 * parseInstant reads it back to the same instant. An Error for a year outside 0000-9999 (ISO
 * 8601's four digits, which parseInstant reads).
 *
 * @example formatInstant(Date.UTC(2024, 0, 1, 3, 30), -300) // "2023-12-31T22:30:00-05:00"
 */
export function formatInstant(ms: number, offsetMinutes: number): string | Error {
  if (!Number.isFinite(ms)) return new Error(`no time: ${ms}`);
  const local = new Date(Math.round(ms) + offsetMinutes * MS_PER_MINUTE);
  const year = local.getUTCFullYear();
  if (!(year >= 0 && year <= 9999)) return new Error(`the time falls in the year ${year}, outside 0000-9999`);
  const date = `${pad(year, 4)}-${pad(local.getUTCMonth() + 1)}-${pad(local.getUTCDate())}`;
  const millis = local.getUTCMilliseconds();
  const clock = `${pad(local.getUTCHours())}:${pad(local.getUTCMinutes())}:${pad(local.getUTCSeconds())}${millis ? `.${pad(millis, 3)}` : ""}`;
  const a = Math.abs(offsetMinutes);
  const zone = offsetMinutes === 0 ? "Z" : `${offsetMinutes < 0 ? "-" : "+"}${pad(Math.floor(a / 60))}:${pad(a % 60)}`;
  return `${date}T${clock}${zone}`;
}
