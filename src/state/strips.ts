/**
 * A project's strips: which is current, their ids and names, a strip seen on its own, and the
 * commands that add, rename, reorder, delete and choose them (undoable like any command).
 */
import type { Given } from "../geometry";
import { IDENTITY_LINE } from "../strip";
import { addTarget, nextId, type Command } from "./commands";
import { omit } from "./omit";
import type { Project, Strip, Target } from "./project";
import { MAX_NAME } from "../io";

/** The id of a project's only strip when it has none of its own (every project before version 2). */
export const DEFAULT_STRIP_ID = "S1";
/** New strips are S2, S3, ... (the first free). */
const STRIP_ID_PREFIX = "S";

export const stripIdOf = (s: Strip): string => s.strip.id ?? DEFAULT_STRIP_ID;
/** What the strips list shows: the name, or the id where there is none. */
export const stripNameOf = (s: Strip): string => s.strip.name ?? stripIdOf(s);

/** What a strip (or the current one, a project) fixes of its fit: its measured k and its crab from the log. */
export function givenOf(s: Pick<Strip, "k" | "crabDegrees">): Given {
  return {
    ...(s.k !== undefined ? { k: s.k } : {}),
    ...(s.crabDegrees !== undefined ? { crabDegrees: s.crabDegrees } : {}),
  };
}

/** The current strip, as a Strip. */
export function currentStrip(p: Project): Strip {
  const { model, strip, controls, targets } = p;
  return { model, ...givenOf(p), strip, controls, targets };
}

/** Every strip in the project's order, the current one among them. */
export const stripsOf = (p: Project): Strip[] => [
  ...(p.others?.before ?? []),
  currentStrip(p),
  ...(p.others?.after ?? []),
];

/** Where the current strip stands in stripsOf. */
export const currentIndex = (p: Project): number => p.others?.before.length ?? 0;
export const currentStripId = (p: Project): string => stripIdOf(currentStrip(p));
export const stripCount = (p: Project): number => 1 + (p.others ? p.others.before.length + p.others.after.length : 0);

/** The strip with id `id`, or undefined. */
export const stripById = (p: Project, id: string): Strip | undefined => stripsOf(p).find((s) => stripIdOf(s) === id);

/** The project with `strips` (at least one) in this order and `strips[index]` current. */
export function withStrips(p: Project, strips: readonly Strip[], index: number): Project {
  const cur = strips[index];
  if (!cur) throw new RangeError(`no strip ${index} among ${strips.length}`);
  const rest = omit(omit(omit(p, "others"), "k"), "crabDegrees");
  const next: Project = {
    ...rest,
    model: cur.model,
    ...givenOf(cur),
    strip: cur.strip,
    controls: cur.controls,
    targets: cur.targets,
  };
  if (strips.length === 1) return next;
  return { ...next, others: { before: strips.slice(0, index), after: strips.slice(index + 1) } };
}

/**
 * The project with strip `id` current, every strip kept (so the map frame is still the whole
 * project's: a local projection is centred on every strip's controls): what a fit, a frame or an
 * export of that strip takes. Undefined for no such strip.
 */
export function onStrip(p: Project, id: string): Project | undefined {
  const strips = stripsOf(p),
    i = strips.findIndex((s) => stripIdOf(s) === id);
  if (i < 0) return undefined;
  return i === currentIndex(p) ? p : withStrips(p, strips, i);
}

/** Strips with their ids written out (a project's only strip may have none; a second one needs the first's). */
const withIds = (strips: readonly Strip[]): Strip[] =>
  strips.map((s) => (s.strip.id !== undefined ? s : { ...s, strip: { ...s.strip, id: stripIdOf(s) } }));

/** An empty strip: no image, no points, a placeholder flight line (the first image replaces it, see keepsLine). */
export function emptyStrip(id: string, model: string, name?: string): Strip {
  return { model, strip: { id, ...(name ? { name } : {}), line: IDENTITY_LINE }, controls: [], targets: [] };
}

/** `strip` with the film of the project's current strip: its pixel sizes and mirroring, not its line. */
function filmOf(strip: Strip, p: Project): Strip {
  const { pixelAlong, pixelAcross, mirrored } = p.strip.line;
  return { ...strip, strip: { ...strip.strip, line: { ...strip.strip.line, pixelAlong, pixelAcross, mirrored } } };
}

/** Why a strip cannot take this name (trimmed; empty clears it), or undefined when it can. */
export function stripNameProblem(name: string): string | undefined {
  const n = name.trim();
  return n.length > MAX_NAME
    ? `a strip's name is at most ${MAX_NAME} characters (this one has ${n.length})`
    : undefined;
}

/**
 * Add a strip after the others and make it current: `strip` as it is (an empty one of the current
 * strip's model when none is given, with its film as the current strip's: pixel sizes and
 * mirrored, which another pass of the same radar scanned alike shares), under its own id when
 * that is free, else the next free S<n>. The points keep their ids (they are per strip); floe ids
 * link on purpose.
 */
export const addStrip =
  (strip?: Strip): Command =>
  (p) => {
    const strips = withIds(stripsOf(p));
    const taken = strips.map(stripIdOf);
    const own = strip?.strip.id;
    const id = own !== undefined && own !== "" && !taken.includes(own) ? own : nextId(taken, STRIP_ID_PREFIX);
    const added: Strip = strip ? { ...strip, strip: { ...strip.strip, id } } : filmOf(emptyStrip(id, p.model), p);
    return withStrips(p, [...strips, added], strips.length);
  };

/** Rename strip `id` (trimmed; an empty name clears it, an overlong one changes nothing: see stripNameProblem). */
export const renameStrip =
  (id: string, name: string): Command =>
  (p) => {
    const n = name.trim();
    const strips = stripsOf(p),
      i = strips.findIndex((s) => stripIdOf(s) === id);
    if (i < 0 || stripNameProblem(n) || (strips[i]!.strip.name ?? "") === n) return p;
    const setup = omit(strips[i]!.strip, "name");
    strips[i] = { ...strips[i]!, strip: n ? { ...setup, name: n } : setup };
    return withStrips(p, strips, currentIndex(p));
  };

/** Move strip `id` to position `to` (0 first) in the project's order; the current strip stays current. */
export const moveStrip =
  (id: string, to: number): Command =>
  (p) => {
    const strips = stripsOf(p),
      from = strips.findIndex((s) => stripIdOf(s) === id);
    if (from < 0 || from === to || !Number.isInteger(to) || to < 0 || to >= strips.length) return p;
    const current = currentStripId(p);
    const [moved] = strips.splice(from, 1);
    strips.splice(to, 0, moved!);
    return withStrips(
      p,
      strips,
      strips.findIndex((s) => stripIdOf(s) === current),
    );
  };

/** Delete strip `id` with its points; the last strip stays (a project has one at least). The next one (else the one before) becomes current if it was. */
export const deleteStrip =
  (id: string): Command =>
  (p) => {
    const strips = stripsOf(p),
      i = strips.findIndex((s) => stripIdOf(s) === id);
    if (i < 0 || strips.length === 1) return p;
    const current = currentIndex(p);
    strips.splice(i, 1);
    const next = i === current ? Math.min(i, strips.length - 1) : current > i ? current - 1 : current;
    return withStrips(p, strips, next);
  };

/** Make strip `id` the current one (the strip pane shows it; the commands edit it). */
export const chooseStrip =
  (id: string): Command =>
  (p) =>
    onStrip(p, id) ?? p;

/**
 * Add `target` to strip `id`, current or not (the current strip stays current): a floe's sighting
 * on the strip of another time. Nothing changes where addTarget would refuse it there (its id
 * taken, its floe on that strip already) or there is no strip `id`.
 */
export const addTargetOn =
  (id: string, target: Target): Command =>
  (p) => {
    const on = onStrip(p, id);
    if (!on) return p;
    const added = addTarget(target)(on);
    return added === on ? p : (onStrip(added, currentStripId(p)) ?? p);
  };
