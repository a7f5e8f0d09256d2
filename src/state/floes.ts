/**
 * Floes and times on the current strip: a target's floe id (one target per floe on a strip; the
 * same floe on other strips on purpose), the strip's time along S, and each target's time.
 */
import { parseInstant } from "../geometry";
import { lineEndS, stripClock, stripTimeProblem, type StripTime, type TimeProblem } from "../strip";
import { MAX_ID } from "../io";
import type { Command } from "./commands";
import { omit } from "./omit";
import type { Strip, Target } from "./project";

/** The target on `strip` that carries floe `floe`, but `except`, if any. */
export const floeHolder = (strip: Pick<Strip, "targets">, floe: string, except?: string): Target | undefined =>
  strip.targets.find((t) => t.floe === floe && t.id !== except);

/** Why target `id` cannot carry floe `floe` (trimmed; empty clears it), or undefined when it can. */
export function floeProblem(strip: Pick<Strip, "targets">, id: string, floe: string): string | undefined {
  const f = floe.trim();
  if (f.length > MAX_ID) return `a floe id of at most ${MAX_ID} characters, please`;
  const other = f === "" ? undefined : floeHolder(strip, f, id);
  return other ? `floe ${f} is target ${other.id} on this strip already (a floe is one point on a strip)` : undefined;
}

/** Give target `id` of the current strip a floe id, or clear it with ""; a floe another target of the strip has changes nothing (floeProblem). */
export const setTargetFloe =
  (id: string, floe: string): Command =>
  (p) => {
    const f = floe.trim(),
      i = p.targets.findIndex((t) => t.id === id);
    if (i < 0 || (p.targets[i]!.floe ?? "") === f || floeProblem(p, id, f)) return p;
    const rest = omit(p.targets[i]!, "floe");
    const targets = p.targets.slice();
    targets[i] = f ? { ...rest, floe: f } : rest;
    return { ...p, targets };
  };

/**
 * Why a target cannot take this time (trimmed; empty clears it), or undefined when it can: the
 * tracks read a target's time as ISO 8601 with a zone (parseInstant), so one they cannot read is
 * refused where it is typed rather than found missing from the drift legs.
 */
export function targetTimeProblem(time: string): string | undefined {
  const t = time.trim();
  if (t === "") return undefined;
  const ms = parseInstant(t);
  return ms instanceof Error ? ms.message : undefined;
}

/** Why the current strip cannot take this time (see stripTimeProblem), or undefined when it can. */
export function timeProblemOf(strip: Pick<Strip, "strip">, time: StripTime): TimeProblem | undefined {
  let endS: number;
  try {
    endS = lineEndS(strip.strip.line);
  } catch (e) {
    return { path: "line", what: e instanceof Error ? e.message : String(e) };
  }
  return stripTimeProblem(time, endS);
}

/** Set the current strip's time along S, or clear it (undefined); a time timeProblemOf refuses changes nothing. */
export const setStripTime =
  (time: StripTime | undefined): Command =>
  (p) => {
    if (time === undefined) {
      if (p.strip.time === undefined) return p;
      return { ...p, strip: omit(p.strip, "time") };
    }
    if (timeProblemOf(p, time) || JSON.stringify(time) === JSON.stringify(p.strip.time)) return p;
    return { ...p, strip: { ...p.strip, time } };
  };

/** When a target was seen: its own time as typed, or its strip's at its S; `extrapolated` beyond the strip's marks. */
export type TargetTime =
  | { readonly time: string; readonly from: "target" | "strip"; readonly extrapolated: boolean }
  | { readonly problem: string; readonly member: "time" | "strip.time" }
  | undefined;

/**
 * A target's time: its own `time` when it has one (kept as typed; the tracks read it as ISO 8601
 * with a zone), else its strip's clock at its S (undefined when the strip has no time). `S` is
 * the target's S in the strip's frame. A strip time that cannot be read is a problem on
 * `strip.time`.
 */
export function targetTime(strip: Pick<Strip, "strip">, target: Target, S: number): TargetTime {
  if (target.time !== undefined && target.time.trim() !== "")
    return { time: target.time, from: "target", extrapolated: false };
  const time = strip.strip.time;
  if (!time) return undefined;
  try {
    const at = stripClock(time, lineEndS(strip.strip.line)).timeAt(S);
    if (at instanceof Error) return { problem: at.message, member: "strip.time" };
    return { time: at.time, from: "strip", extrapolated: at.extrapolated };
  } catch (e) {
    return { problem: e instanceof Error ? e.message : String(e), member: "strip.time" };
  }
}
