/** The app's edits that say what they did: undo and redo, delete, a typed position, a floe id, a target's time, the sample put back. */
import {
  describeTarget,
  floeProblem,
  moveControl,
  remove,
  setTargetFloe,
  targetTimeProblem,
  type Command,
  type History,
  type Project,
} from "../state";
import type { MapCoord } from "../crs";
import type { Pixel } from "../strip";
import { lazyPart } from "./lazy";
import { undoNote } from "./tools/undo-note";
import { floePickOf } from "./tracks/floe-pick";
import type { FloePick, PredictOn } from "./tracks/floe-prediction";

/** The confirmation dialog (Reset to sample's), fetched when first asked. */
const confirmDialogs = lazyPart("confirmation dialog", () => import("./data/import-dialog"));

/** What most parts read, run and say through. */
export interface Edits {
  project(): Project;
  run(label: string, command: Command): void;
  say(text: string, problem?: boolean): void;
}

/** The edits here, with the history they step through. */
export interface Editing extends Edits {
  readonly history: History<Project>;
}

/** Undo or redo one step, saying what it was. */
export function step(e: Editing, way: "undo" | "redo"): void {
  const label = way === "undo" ? e.history.undoLabel : e.history.redoLabel;
  if (way === "undo") e.history.undo();
  else e.history.redo();
  if (label !== undefined) e.say(undoNote(way, label));
}

/** Remove these controls and targets (and from the selection), one undoable step, and say so. */
export function deleteIds(e: Editing, ids: readonly string[], selected: Set<string>): void {
  const p = e.project();
  const controls = ids.filter((id) => p.controls.some((c) => c.id === id));
  const targets = ids.filter((id) => p.targets.some((t) => t.id === id));
  for (const id of ids) selected.delete(id);
  e.run(`delete ${ids.join(", ")}`, remove(controls, targets));
  e.say(`Deleted ${ids.join(", ")}; Ctrl+Z brings ${ids.length > 1 ? "them" : "it"} back.`);
}

/** A control's typed position: its strip and map points move together, one undoable step. */
export function placeTyped(e: Editing, id: string, strip: Pixel, map: MapCoord): void {
  const before = e.project();
  e.run(`place ${id} at typed coordinates`, (p) => moveControl(id, "map", map)(moveControl(id, "strip", strip)(p)));
  e.say(
    e.project() === before
      ? `${id} is already there.`
      : `Placed ${id} at col ${strip[0]}, row ${strip[1]} on the strip and ${map[0]}, ${map[1]} on the map; Ctrl+Z takes it back.`,
  );
}

/**
 * A floe id typed for a target: given (one undoable step), and `predict` shows where the floe
 * should be on the strip of another time; or refused, and why (the reason is returned).
 */
export function giveFloe(
  e: Editing,
  id: string,
  floe: string,
  predict: (pick: FloePick, on: PredictOn) => void,
): string | undefined {
  const why = floeProblem(e.project(), id, floe);
  if (why) {
    e.say(`Target ${id} keeps its floe id: ${why}.`, true);
    return why;
  }
  e.run(`give target ${id} floe ${floe || "none"}`, setTargetFloe(id, floe));
  const next = floe === "" ? undefined : floePickOf(e.project(), id);
  if (next && "problem" in next) e.say(`Target ${id} is floe ${floe}; ${next.problem}.`);
  else if (next) predict(next.pick, next.on);
  return undefined;
}

/**
 * A label and time typed for a target: given (one undoable step); or, a new time the tracks
 * cannot read (targetTimeProblem), refused with nothing changed, and why said (and returned).
 */
export function describeTyped(e: Editing, id: string, label: string, time: string): string | undefined {
  const now = e.project().targets.find((t) => t.id === id)?.time ?? "";
  const why = time === now ? undefined : targetTimeProblem(time);
  if (why) {
    e.say(`Target ${id} keeps its time${now ? ` ${now}` : ""}: ${why}.`, true);
    return why;
  }
  e.run(`describe target ${id}`, describeTarget(id, label, time));
  return undefined;
}

/** Put the sample back, after asking when that replaces work (undoable, but not past a reload). */
export async function resetToSample(e: Editing, fresh: Project): Promise<void> {
  const p = e.project();
  // The sample's own parts (a copy of it renamed, or reset before, has them still): nothing to put back.
  const isSample = (q: Project) =>
    [...new Set([...Object.keys(fresh), ...Object.keys(q)])].every(
      (k) => k === "name" || q[k as keyof Project] === fresh[k as keyof Project],
    );
  if (isSample(p)) return;
  const asked =
    `This replaces your project (${p.controls.length} controls, ${p.targets.length} targets) with the sample "${fresh.name}". ` +
    "Ctrl+Z brings your project back until the page is reloaded; to keep it for good, save the project file first (Data menu).";
  const dialogs = await confirmDialogs((text, problem) => e.say(text, problem));
  if (!(await dialogs?.confirmReplace("reset-confirm", "Put the sample back?", asked, "Put the sample back"))) return;
  // The person's project keeps its name: it is still theirs, with the sample's contents.
  e.run("reset to the sample", (q) => (isSample(q) ? q : { ...fresh, name: q.name }));
}
