/**
 * A floe just picked on the current strip (its target given a floe id): where it is, and the strip
 * of another time to predict it on (the nearest in time of those that lack it), for
 * TracksUi.predict. Pure: the project in, the pick and the strip out, or why there is none.
 */
import {
  currentStripId,
  floeHolder,
  floeSightings,
  stripIdOf,
  stripNameOf,
  stripPixelAt,
  StripProblem,
  stripsOf,
  targetTime,
  type Project,
} from "../../state";
import { parseInstant } from "../../geometry";
import type { FloePick, PredictOn } from "./floe-prediction";

export type FloePickOutcome = { readonly pick: FloePick; readonly on: PredictOn } | { readonly problem: string };

/** Target `target` of the current strip, with its floe id, predicted on another strip; undefined when no other strip lacks the floe. */
export function floePickOf(p: Project, target: string): FloePickOutcome | undefined {
  const here = currentStripId(p);
  // Another strip that cannot be placed is only one strip fewer to predict on (see the loop below).
  const placed = floeSightings(p, { refused: "leave out" });
  const refused = placed.refused.find((u) => u.strip === here);
  if (refused) return { problem: `no prediction: ${refused.message}` };
  const seen = placed.sightings.find((s) => s.strip === here && s.target === target);
  const unplaced = placed.unplaced.find((u) => u.strip === here && u.target === target);
  if (unplaced) return { problem: `no prediction: its time: ${unplaced.what}` };
  if (!seen) return undefined;
  const pick: FloePick = { floe: seen.floe, strip: here, time: seen.time, X: seen.X, Y: seen.Y };
  const at = parseInstant(seen.time);
  if (at instanceof Error)
    return { problem: `no prediction for floe ${seen.floe}: its time ${seen.time}: ${at.message}` };
  let best: { on: PredictOn; gap: number } | undefined;
  const untimed: string[] = [];
  for (const strip of stripsOf(p)) {
    const id = stripIdOf(strip);
    if (id === here || floeHolder(strip, seen.floe)) continue;
    // The other strip's time where it crosses the floe's place now: minutes off at most, against a drift of hours.
    let time: string | undefined;
    try {
      const place = stripPixelAt(p, id, seen.X, seen.Y);
      const when = place && targetTime(strip, { id: "", strip: place.pixel }, place.S);
      time = when && "time" in when ? when.time : undefined;
    } catch (e) {
      if (!(e instanceof StripProblem)) throw e;
    }
    if (time === undefined) {
      untimed.push(stripNameOf(strip));
      continue;
    }
    const then = parseInstant(time);
    if (then instanceof Error) continue;
    const gap = Math.abs(then - at);
    if (!best || gap < best.gap) best = { on: { strip: id, time }, gap };
  }
  if (best) return { pick, on: best.on };
  if (untimed.length > 0)
    return { problem: `no prediction for floe ${seen.floe}: strip ${untimed.join(", ")} has no time or no fit there` };
  return undefined;
}
