/**
 * A strip's clock: when each S along it was imaged, from its start and end times or from time
 * marks at chosen S (SLAR films carry them), linear between marks (docs/projects.md, "Time").
 */
import { formatInstant, parseInstant, zoneOfInstant } from "../geometry";
import { stripFrame, type FlightLine } from "./frame";

/** A time mark: the time written on the film at S (strip units), ISO 8601 with a zone. */
export interface TimeMark {
  readonly S: number;
  readonly time: string;
}

/**
 * When a strip was flown: a start and an end time (at the flight line's first and last point,
 * P0 and P1), or time marks at chosen S, in increasing S.
 */
export type StripTime = { readonly start: string; readonly end: string } | { readonly marks: readonly TimeMark[] };

/** A problem with a strip's time: the member it is in ("start", "marks[2].S") and what is wrong. */
export interface TimeProblem {
  readonly path: string;
  readonly what: string;
}

/** The instant at an S, and whether S lies outside the marks (then extrapolated on the nearest interval). */
export interface ClockReading {
  readonly ms: number;
  readonly extrapolated: boolean;
}

export interface StripClock {
  /** The S the marks span (start and end: 0 to the flight line's length). */
  readonly range: readonly [number, number];
  /** The zone the first time is written in, minutes east of UTC: the zone times read off the clock are written in. */
  readonly offsetMinutes: number;
  at(S: number): ClockReading;
  /** The time at S written as ISO 8601 in the clock's zone, or an Error for a year beyond 0000-9999. */
  timeAt(S: number): { readonly time: string; readonly extrapolated: boolean } | Error;
}

/** S of the flight line's last point, P1 (the end time's S): its length in strip units. */
export const lineEndS = (line: FlightLine): number => stripFrame(line).toST(line.p1[0], line.p1[1])[0];

/** The marks a strip's time stands for: start and end become marks at S = 0 and at P1. */
export function marksOf(time: StripTime, endS: number): readonly TimeMark[] {
  return "marks" in time
    ? time.marks
    : [
        { S: 0, time: time.start },
        { S: endS, time: time.end },
      ];
}

/**
 * Why a strip's time cannot be used, or undefined when it can: a time that is not ISO 8601
 * with a zone, fewer than two marks, or marks whose S or times do not increase strictly (a film
 * runs one way; two marks at one S or one time give no rate). `endS`: the flight line's length
 * (lineEndS), for start and end.
 */
export function stripTimeProblem(time: StripTime, endS: number): TimeProblem | undefined {
  if (!("marks" in time)) {
    for (const key of ["start", "end"] as const) {
      const ms = parseInstant(time[key]);
      if (ms instanceof Error) return { path: key, what: ms.message };
    }
    if (!(parseInstant(time.end) > parseInstant(time.start)))
      return { path: "end", what: `should be later than the start (${time.start}): the film runs forward in time` };
    return endS > 0 ? undefined : { path: "end", what: "the flight line has no length to spread the times over" };
  }
  if (time.marks.length < 2) return { path: "marks", what: "should hold two marks or more (one gives no rate)" };
  let before: { S: number; ms: number; time: string } | undefined;
  for (const [i, m] of time.marks.entries()) {
    if (!Number.isFinite(m.S)) return { path: `marks[${i}].S`, what: "should be a finite number" };
    const ms = parseInstant(m.time);
    if (ms instanceof Error) return { path: `marks[${i}].time`, what: ms.message };
    if (before && !(m.S > before.S))
      return {
        path: `marks[${i}].S`,
        what: `should be greater than the mark before's (${before.S}): marks run in increasing S`,
      };
    if (before && !(ms > before.ms))
      return {
        path: `marks[${i}].time`,
        what: `should be later than the mark before's (${before.time}): the film runs forward in time`,
      };
    before = { S: m.S, ms, time: m.time };
  }
  return undefined;
}

/**
 * The clock of a strip's time. Between two marks the time is linear in S; beyond the first or
 * the last it is extrapolated on the nearest interval (the film's rate there) and flagged.
 * Throws an Error with stripTimeProblem's words when the time cannot be used.
 *
 * @example stripClock({ start: "2024-03-01T06:00Z", end: "2024-03-01T06:20Z" }, 120).timeAt(60)
 *   // { time: "2024-03-01T06:10:00Z", extrapolated: false }
 */
export function stripClock(time: StripTime, endS: number): StripClock {
  const why = stripTimeProblem(time, endS);
  if (why) throw new Error(`${why.path}: ${why.what}`);
  const marks = marksOf(time, endS);
  const n = marks.length;
  const S = Float64Array.from(marks, (m) => m.S),
    ms = Float64Array.from(marks, (m) => parseInstant(m.time) as number);
  const offsetMinutes = zoneOfInstant(marks[0]!.time) as number;
  const at = (s: number): ClockReading => {
    // The interval holding s, or the end one s lies beyond.
    let i = 0;
    while (i < n - 2 && s > S[i + 1]!) i++;
    const f = (s - S[i]!) / (S[i + 1]! - S[i]!);
    return { ms: ms[i]! + f * (ms[i + 1]! - ms[i]!), extrapolated: s < S[0]! || s > S[n - 1]! };
  };
  return {
    range: [S[0]!, S[n - 1]!],
    offsetMinutes,
    at,
    timeAt: (s) => {
      const r = at(s);
      const text = formatInstant(r.ms, offsetMinutes);
      return text instanceof Error ? text : { time: text, extrapolated: r.extrapolated };
    },
  };
}
