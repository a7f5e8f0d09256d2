import { crabProblem, MODELS, scaleMagnitudeProblem } from "../geometry";
import type { MapCoord } from "../crs";
import type { FlightLine, Pixel } from "../strip";
import type { ControlPair, Frame, MapSetup, Project, Target } from "./project";
import { floeHolder, targetTimeProblem } from "./floes";
import { projectNameProblem } from "./project-entry";

/**
 * Every edit is a command: a pure function Project -> Project, run through History so that it
 * is undoable and autosaved. A command that changes nothing returns the same project (History
 * then records nothing).
 */
export type Command = (p: Project) => Project;

function replaceControl(p: Project, id: string, change: (c: ControlPair) => ControlPair): Project {
  const i = p.controls.findIndex((c) => c.id === id);
  if (i < 0) return p;
  const controls = p.controls.slice();
  controls[i] = change(p.controls[i]!);
  return { ...p, controls };
}

function replaceTarget(p: Project, id: string, change: (t: Target) => Target): Project {
  const i = p.targets.findIndex((t) => t.id === id);
  if (i < 0) return p;
  const targets = p.targets.slice();
  targets[i] = change(p.targets[i]!);
  return { ...p, targets };
}

const samePoint = (a: readonly number[], b: readonly number[]) => a[0] === b[0] && a[1] === b[1];

/** Move control `id` to a pixel on the strip or a map coordinate on the map. */
export const moveControl =
  (id: string, frame: Frame, to: Pixel | MapCoord): Command =>
  (p) => {
    const c = p.controls.find((x) => x.id === id);
    if (!c || samePoint(frame === "strip" ? c.strip : c.map, to)) return p;
    return replaceControl(p, id, (x) =>
      frame === "strip" ? { ...x, strip: [to[0], to[1]] } : { ...x, map: [to[0], to[1]] },
    );
  };

/** Enable or disable control `id` (a disabled control stays, but takes no part in the fit). */
export const setEnabled =
  (id: string, enabled: boolean): Command =>
  (p) => {
    const c = p.controls.find((x) => x.id === id);
    if (!c || c.enabled === enabled) return p;
    return replaceControl(p, id, (x) => ({ ...x, enabled }));
  };

/** Choose the model by its name in MODELS; an unknown name changes nothing. */
export const setModel =
  (model: string): Command =>
  (p) =>
    p.model === model || !Object.hasOwn(MODELS, model) ? p : { ...p, model };

/** The next free id with a prefix: C1, C2, ... skipping ids in use. */
export function nextId(taken: Iterable<string>, prefix: string): string {
  const used = new Set(taken);
  for (let i = 1; ; i++) if (!used.has(`${prefix}${i}`)) return `${prefix}${i}`;
}

/** Every id on the current strip: a control and a target never share one (one id, one point; other strips may reuse it). */
export const idsOf = (p: Project): string[] => [...p.controls.map((c) => c.id), ...p.targets.map((t) => t.id)];

/** Add a control pair (its id must be new to the project). */
export const addControl =
  (pair: ControlPair): Command =>
  (p) =>
    idsOf(p).includes(pair.id) ? p : { ...p, controls: [...p.controls, pair] };

/** Add a target on the strip (its id must be new to the strip, and its floe id, if any, too: see floeProblem). */
export const addTarget =
  (target: Target): Command =>
  (p) =>
    idsOf(p).includes(target.id) || (target.floe !== undefined && floeHolder(p, target.floe))
      ? p
      : { ...p, targets: [...p.targets, target] };

/** Move target `id` on the strip. */
export const moveTarget =
  (id: string, to: Pixel): Command =>
  (p) => {
    const t = p.targets.find((x) => x.id === id);
    if (!t || samePoint(t.strip, to)) return p;
    return replaceTarget(p, id, (x) => ({ ...x, strip: [to[0], to[1]] }));
  };

/** Remove the controls and targets whose ids are listed. */
export const remove =
  (controlIds: readonly string[], targetIds: readonly string[]): Command =>
  (p) => {
    const c = new Set(controlIds),
      t = new Set(targetIds);
    const controls = p.controls.filter((x) => !c.has(x.id)),
      targets = p.targets.filter((x) => !t.has(x.id));
    return controls.length === p.controls.length && targets.length === p.targets.length
      ? p
      : { ...p, controls, targets };
  };

/** Why a new id cannot be used for a control, or undefined when it can. */
export function renameProblem(p: Project, from: string, to: string): string | undefined {
  const name = to.trim();
  if (name === "") return "a control needs a name";
  if (name.length > 64) return "a name of at most 64 characters, please";
  if (name !== from && p.controls.some((c) => c.id === name)) return `there is already a control called ${name}`;
  if (name !== from && p.targets.some((t) => t.id === name)) return `there is already a target called ${name}`;
  return undefined;
}

/** Rename control `from` (a name in use or an empty one changes nothing; see renameProblem). */
export const renameControl =
  (from: string, to: string): Command =>
  (p) => {
    const name = to.trim();
    if (name === from || renameProblem(p, from, to)) return p;
    return replaceControl(p, from, (c) => ({ ...c, id: name }));
  };

/**
 * Set a target's label and time (empty strings clear them). A new time the tracks cannot read
 * changes nothing (targetTimeProblem); a time the target has already is kept as it is.
 */
export const describeTarget =
  (id: string, label: string, time: string): Command =>
  (p) => {
    const t = p.targets.find((x) => x.id === id);
    if (!t || ((t.label ?? "") === label && (t.time ?? "") === time)) return p;
    if (time !== (t.time ?? "") && targetTimeProblem(time)) return p;
    return replaceTarget(p, id, ({ label: _l, time: _t, ...rest }) => ({
      ...rest,
      ...(label ? { label } : {}),
      ...(time ? { time } : {}),
    }));
  };

/** Replace the targets (e.g. from a file of points to project). */
export const setTargets =
  (targets: readonly Target[]): Command =>
  (p) => ({ ...p, targets });

/** Change the apparent flight line (points, mirrored film, pixel sizes). Controls keep their pixels. */
export const setFlightLine =
  (change: Partial<FlightLine>): Command =>
  (p) => {
    const line = { ...p.strip.line, ...change };
    const same = (Object.keys(line) as (keyof FlightLine)[]).every((k) => line[k] === p.strip.line[k]);
    return same ? p : { ...p, strip: { ...p.strip, line } };
  };

/** A command that fixes one of what a strip gives its fit (k, the crab) at a value, or gives it back to the model (undefined). */
const setGiven =
  (key: "k" | "crabDegrees") =>
  (value: number | undefined): Command =>
  (p) => {
    // The panels check what is typed; a value no file could hold back is refused here too, before it is kept.
    const why =
      value === undefined
        ? undefined
        : key === "k"
          ? value > 0
            ? scaleMagnitudeProblem(value)
            : "should be positive"
          : crabProblem(value);
    if (why !== undefined) throw new RangeError(`${key === "k" ? "k" : "the crab"} ${why}`);
    if (p[key] === value) return p;
    const next = { ...p, [key]: value };
    if (value === undefined) delete next[key];
    return next;
  };

/** Fix k (map units per strip unit) at a measured value, or give it back to the model (undefined). */
export const setK = setGiven("k");

/** Fix the crab angle (degrees, as Project.crabDegrees) from the flight's log, or give it back to the model (undefined). */
export const setCrab = setGiven("crabDegrees");

/** Replace the map setup (its kind, CRS, tiles or image). Controls keep their map coordinates. */
export const setMap =
  (map: MapSetup): Command =>
  (p) =>
    p.map === map ? p : { ...p, map };

/** Replace the strip image (the flight line and the points stay in pixels). */
export const setStripImage =
  (image: Project["strip"]["image"]): Command =>
  (p) =>
    p.strip.image === image ? p : { ...p, strip: { ...p.strip, ...(image ? { image } : { image: undefined }) } };

/** Rename the project (trimmed; an empty or overlong name changes nothing: see projectNameProblem). */
export const renameProject =
  (name: string): Command =>
  (p) => {
    const n = name.trim();
    return n === p.name || projectNameProblem(n) ? p : { ...p, name: n };
  };
