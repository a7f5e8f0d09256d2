/** Sightings checked, grouped by floe, cleared of repeats and put in time order. */
import { parseInstant } from "../geometry";
import { type Fix, type Sighting, type TrackFrame, TrackInputError } from "./types";

/** How a sighting is named in messages: its floe, its strip and its time as written. */
export const nameOf = (s: Sighting) => `floe "${s.floe}" on strip "${s.strip}" at ${s.time}`;

/** A longitude in [-180, 180]; one already there is kept as it is (as the io writers do). */
export function wrapLongitude(lon: number): number {
  if (lon >= -180 && lon <= 180) return lon;
  return ((((lon + 180) % 360) + 360) % 360) - 180;
}

/** The sighting checked and placed in time (and in lon, lat on a geographic map); TrackInputError naming it otherwise. */
function fixOf(s: Sighting, frame: TrackFrame, geographic: boolean): Fix {
  if (typeof s.floe !== "string" || s.floe.trim() === "")
    throw new TrackInputError(`a sighting on strip "${s.strip}" at ${s.time} has no floe id`);
  if (typeof s.strip !== "string" || s.strip.trim() === "")
    throw new TrackInputError(`a sighting of floe "${s.floe}" at ${s.time} has no strip id`);
  const ms = parseInstant(String(s.time));
  if (ms instanceof Error) throw new TrackInputError(`${nameOf(s)}: ${ms.message}`);
  if (!Number.isFinite(s.X) || !Number.isFinite(s.Y))
    throw new TrackInputError(`${nameOf(s)}: the position (${s.X}, ${s.Y}) is not a pair of finite numbers`);
  if (s.sigma !== undefined && !(Number.isFinite(s.sigma) && s.sigma >= 0))
    throw new TrackInputError(`${nameOf(s)}: the position's error ${s.sigma} is not a number >= 0`);
  const fix = { ...s, ms };
  if (!geographic) return fix;
  const [lon, lat] = frame.fromPlanar(s.X, s.Y);
  return { ...fix, lon: wrapLongitude(lon), lat };
}

const same = (a: Fix, b: Fix) => a.ms === b.ms && a.X === b.X && a.Y === b.Y && a.sigma === b.sigma;

/**
 * Each floe's sightings, floes in order of first appearance, each floe's in time order (a tie
 * keeps the input's order, the project's strip order). A floe on one strip is one point: a
 * repeat of the same sighting (time, position, error) is kept once with a note; two different
 * ones on one strip are refused, naming both.
 */
export function groupByFloe(
  sightings: readonly Sighting[],
  frame: TrackFrame,
  geographic: boolean,
): { groups: Map<string, Fix[]>; notes: string[] } {
  const groups = new Map<string, Fix[]>();
  const notes: string[] = [];
  for (const s of sightings) {
    const fix = fixOf(s, frame, geographic);
    const group = groups.get(fix.floe) ?? [];
    const twin = group.find((g) => g.strip === fix.strip);
    if (twin && same(twin, fix)) {
      notes.push(`${nameOf(fix)} is given twice: counted once`);
      continue;
    }
    if (twin) {
      throw new TrackInputError(
        `floe "${fix.floe}" is sighted twice on strip "${fix.strip}" (at ${twin.time}, (${twin.X}, ${twin.Y}) and at ${fix.time}, (${fix.X}, ${fix.Y})): a floe is one point on a strip`,
      );
    }
    group.push(fix);
    groups.set(fix.floe, group);
  }
  for (const group of groups.values()) group.sort((a, b) => a.ms - b.ms);
  return { groups, notes };
}
