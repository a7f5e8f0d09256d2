import * as v from "valibot";
import {
  ProjectError,
  ProjectSchema,
  ProjectV0Schema,
  ProjectV2Schema,
  childPath,
  type ProjectData,
  type ProjectV0,
  type ProjectV2,
  type StripData,
} from "../io";
import { latitudeProblem, longitudeProblem } from "../crs";
import { IDENTITY_LINE } from "../strip";
import { nextId } from "./commands";
import { timeProblemOf } from "./floes";
import type { ControlPair, MapSetup, Project, Strip, StripSetup, Target } from "./project";
import { currentIndex, stripCount, stripIdOf, stripsOf, withStrips } from "./strips";

export { ProjectError };

/**
 * The project file's format name and version: bump the version when Project changes shape.
 * 2: one map and a list of strips (docs/projects.md); 1: one strip; 0: the first autosave.
 */
export const PROJECT_FORMAT = "unbend-project";
export const PROJECT_VERSION = 2;

/** A strip as a version 2 file holds it: its id and name, model, k and crab, image, line, time, then its points. */
function stripData(s: Strip) {
  const { id, name, image, line, time } = s.strip;
  return stripUndefined({
    id,
    name,
    model: s.model,
    k: s.k,
    crabDegrees: s.crabDegrees,
    image,
    line,
    time,
    controls: s.controls,
    targets: s.targets,
  });
}

/**
 * The project as a file's text, version 2 (pretty JSON, stable key order as built): the name,
 * the map, the current strip's id (with several strips) and every strip in the project's order.
 */
export function writeProject(project: Project): string {
  const { name, map } = project;
  const current = stripCount(project) > 1 ? { current: stripIdOf(stripsOf(project)[currentIndex(project)]!) } : {};
  const data = { name, map, ...current, strips: stripsOf(project).map(stripData) };
  return JSON.stringify({ format: PROJECT_FORMAT, version: PROJECT_VERSION, project: data }, null, 1);
}

/** A project read from a file, with the repairs made on opening (a sentence each, for the notice) and the file's version. */
export interface ReadProject {
  readonly project: Project;
  readonly repaired: readonly string[];
  readonly version: number;
}

/**
 * The JSON path of a strip's member in a file of `version`: version 2 has `project.strips[i]`
 * (its image, line and time among the strip's members), earlier ones the one strip at the top,
 * its image and line under `project.strip`. `member` as in version 2 ("controls[2]", "line", "").
 *
 * @example stripPath(2, 1, "targets[0].time") // "project.strips[1].targets[0].time"
 * @example stripPath(1, 0, "line") // "project.strip.line"
 */
export function stripPath(version: number, index: number, member: string): string {
  const join = (base: string, m: string) => (m === "" ? base : m.startsWith("[") ? base + m : `${base}.${m}`);
  if (version >= 2) return join(`project.strips[${index}]`, member);
  return join(/^(image|line|time)\b/.test(member) ? "project.strip" : "project", member);
}

/** The first issue valibot found, as a ProjectError under `root` ("project.controls[1].map[0]: ..."). */
function issueError(root: string, issues: readonly v.BaseIssue<unknown>[]): ProjectError {
  const issue = issues[0]!;
  const path = (issue.path ?? []).reduce<string>((p, item) => childPath(p, item.key as string | number), root);
  const missing = issue.kind === "schema" && issue.type === "object" && issue.received === "undefined";
  return new ProjectError(path, missing ? "is missing" : issue.message);
}

function parse<S extends v.GenericSchema>(schema: S, value: unknown, root: string): v.InferOutput<S> {
  const r = v.safeParse(schema, value, { abortPipeEarly: true });
  if (!r.success) throw issueError(root, r.issues);
  return r.output;
}

/** An image as the state keeps it: an embedded `data:` URL is shown through `src`. */
function imageOf<T extends { src?: string | undefined; key?: string | undefined; data?: string | undefined }>(
  x: T,
  path: string,
): Omit<T, "data"> {
  const { data, ...rest } = x;
  if (data === undefined) return stripUndefined(rest);
  if (rest.src !== undefined) throw new ProjectError(`${path}.data`, "give the image as src or as data, not both");
  return stripUndefined({ ...rest, src: data });
}

/** Optional members that are absent stay absent (the file round-trips with toEqual). */
function stripUndefined<T extends object>(o: T): T {
  return Object.fromEntries(Object.entries(o).filter(([, x]) => x !== undefined)) as T;
}

/**
 * On a geographic map, every control's map position and every target's true one is a longitude
 * and a latitude in range; the first that is not is thrown with its JSON path (`at`: a strip's).
 */
function checkLonLat(
  map: MapSetup,
  points: {
    controls: readonly { map: readonly [number, number] }[];
    targets: readonly { truth?: readonly [number, number] | undefined }[];
  },
  at: (member: string) => string,
): void {
  if (map.kind !== "geographic") return;
  const check = (path: string, [lon, lat]: readonly [number, number]) => {
    const why = longitudeProblem(lon);
    if (why) throw new ProjectError(`${path}[0]`, why);
    const whyLat = latitudeProblem(lat);
    if (whyLat) throw new ProjectError(`${path}[1]`, whyLat);
  };
  points.controls.forEach((c, i) => check(at(`controls[${i}].map`), c.map));
  points.targets.forEach((t, i) => {
    if (t.truth) check(at(`targets[${i}].truth`), t.truth);
  });
}

/** The map as the state keeps it (embedded images shown through src). */
function mapOf(m: ProjectData["map"]): MapSetup {
  return m.kind === "planar"
    ? stripUndefined({ ...m, image: m.image && imageOf(m.image, "project.map.image") })
    : stripUndefined({ ...m, raster: m.raster && imageOf(m.raster, "project.map.raster") });
}

/** A floe id names one target of a strip at most: the second is refused, naming the first. */
function checkFloes(
  targets: readonly { id: string; floe?: string | undefined }[],
  at: (member: string) => string,
): void {
  const seen = new Map<string, string>();
  targets.forEach((t, i) => {
    if (t.floe === undefined) return;
    const first = seen.get(t.floe);
    if (first !== undefined)
      throw new ProjectError(
        at(`targets[${i}].floe`),
        `'${t.floe}' is target ${first}'s floe already: a floe is one point on a strip`,
      );
    seen.set(t.floe, t.id);
  });
}

/** A strip's points as the state keeps them: targets named as a control renamed (said in `repaired`). */
function pointsOf(
  d: {
    controls: readonly ControlPair[];
    targets: readonly (Target & {
      label?: string | undefined;
      time?: string | undefined;
      floe?: string | undefined;
      truth?: readonly [number, number] | undefined;
    })[];
  },
  where: string,
  repaired: string[],
): Pick<Strip, "controls" | "targets"> {
  const controls = d.controls.map((c) => ({ id: c.id, strip: c.strip, map: c.map, enabled: c.enabled }));
  const targets = apartFromControls(d.controls, d.targets, (from, to) =>
    repaired.push(`${where}target ${from} was renamed ${to}, as a control has the id ${from} (one id, one point)`),
  ).map((t) =>
    stripUndefined({ id: t.id, label: t.label, floe: t.floe, time: t.time, strip: t.strip, truth: t.truth }),
  );
  return { controls, targets };
}

/** Version 1's project: one strip. */
function toProject(d: ProjectData, repaired: string[]): Project {
  const map = mapOf(d.map);
  checkLonLat(map, d, (m) => stripPath(1, 0, m));
  checkFloes(d.targets, (m) => stripPath(1, 0, m));
  return stripUndefined({
    name: d.name,
    model: d.model,
    k: d.k,
    strip: stripUndefined({
      image: d.strip.image && imageOf(d.strip.image, "project.strip.image"),
      line: d.strip.line,
    }),
    map,
    ...pointsOf(d, "", repaired),
  });
}

/** One strip of a version 2 file, checked where the schema cannot: lon/lat on a geographic map, its time, its floes. */
function stripOf(d: StripData, i: number, map: MapSetup, several: boolean, repaired: string[]): Strip {
  const at = (m: string) => stripPath(2, i, m);
  if (several && d.id === undefined)
    throw new ProjectError(at("id"), "is missing: with several strips each needs an id");
  if (d.id === "") throw new ProjectError(at("id"), "is empty");
  checkLonLat(map, d, at);
  checkFloes(d.targets, at);
  const setup: StripSetup = stripUndefined({
    id: d.id,
    name: d.name,
    image: d.image && imageOf(d.image, at("image")),
    line: d.line,
    time: d.time,
  });
  if (d.time) {
    const why = timeProblemOf({ strip: setup }, d.time);
    if (why) throw new ProjectError(at(`time.${why.path}`), why.what);
  }
  const where = several ? `on strip ${d.id}, ` : "";
  return stripUndefined({
    model: d.model,
    k: d.k,
    crabDegrees: d.crabDegrees,
    strip: setup,
    ...pointsOf(d, where, repaired),
  });
}

/** Version 2's project: one map, its strips, the current one. */
function toProjectV2(d: ProjectV2, repaired: string[]): Project {
  const map = mapOf(d.map);
  const several = d.strips.length > 1;
  const strips = d.strips.map((s, i) => stripOf(s, i, map, several, repaired));
  const ids = new Map<string, number>();
  strips.forEach((s, i) => {
    const id = stripIdOf(s);
    if (ids.has(id)) throw new ProjectError(stripPath(2, i, "id"), `'${id}' is used twice`);
    ids.set(id, i);
  });
  const current = d.current === undefined ? 0 : ids.get(d.current);
  if (current === undefined)
    throw new ProjectError("project.current", `'${d.current}' is not a strip's id (${[...ids.keys()].join(", ")})`);
  const base = { name: d.name, map, model: "", strip: { line: IDENTITY_LINE }, controls: [], targets: [] };
  return withStrips(base, strips, current);
}

/**
 * Targets whose ids are not a control's: a file that gives a target a control's id (hand-made, or
 * saved by an unbend whose rename checked only the controls) opens with that target as `<id>_1`,
 * the rule a targets import follows, so a deletion or a selection never reaches both.
 */
function apartFromControls<T extends { id: string }>(
  controls: readonly { id: string }[],
  targets: readonly T[],
  renamed: (from: string, to: string) => void,
): T[] {
  const own = new Set(controls.map((c) => c.id)),
    taken = new Set([...own, ...targets.map((t) => t.id)]);
  return targets.map((t) => {
    if (!own.has(t.id)) return t;
    const id = nextId(taken, `${t.id}_`);
    taken.add(id);
    renamed(t.id, id);
    return { ...t, id };
  });
}

/**
 * Version 0 (the first autosave: strip frame S, t and a planar map, no image) as version 1: the
 * identity flight line (col = S, row = -t, pixel sizes 1) and a planar map in its km per unit.
 */
export function migrateV0(p: ProjectV0, repaired: string[] = []): Project {
  const pixel = (S: number, t: number) => [S, 0 - t] as const; // 0 - t: no -0 for t = 0
  return {
    name: "Migrated autosave",
    model: p.model,
    strip: { line: IDENTITY_LINE },
    map: { kind: "planar", kmPerUnit: p.kmPerUnit, units: "unit" },
    controls: p.controls.map((c) => ({
      id: c.id,
      strip: pixel(c.S, c.t),
      map: [c.X, c.Y] as const,
      enabled: c.enabled,
    })),
    targets: apartFromControls(p.controls, p.targets, (from, to) =>
      repaired.push(`target ${from} was renamed ${to}, as a control has the id ${from} (one id, one point)`),
    ).map((t) => ({
      id: t.id,
      strip: pixel(t.S, t.t),
      ...(t.measured ? { truth: [t.measured.X, t.measured.Y] as const } : {}),
    })),
  };
}

type Obj = Record<string, unknown>;
const isObj = (x: unknown): x is Obj => typeof x === "object" && x !== null && !Array.isArray(x);

/**
 * A project from parsed JSON, checked against the schema of its version; the first problem is
 * thrown with its JSON path. Versions 0 and 1 open as a project of one strip; newer versions are
 * refused, saying so. The repairs made on opening (a target named as a control, renamed) are
 * returned beside the project.
 */
export function readProjectFileData(data: unknown): ReadProject {
  const repaired: string[] = [];
  if (!isObj(data)) throw new ProjectError("file", "should be a JSON object (an unbend project file)");
  if (
    data.format === undefined &&
    data.version === 1 &&
    isObj(data.project) &&
    "kmPerUnit" in data.project &&
    !("strip" in data.project)
  ) {
    return { project: migrateV0(parse(ProjectV0Schema, data.project, "project"), repaired), repaired, version: 0 };
  }
  if (data.format !== PROJECT_FORMAT) {
    throw new ProjectError(
      "format",
      data.format === undefined
        ? "is missing: this is not an unbend project"
        : `should be "${PROJECT_FORMAT}": this is not an unbend project`,
    );
  }
  const version = data.version;
  if (typeof version !== "number" || !Number.isInteger(version) || version < 0) {
    throw new ProjectError("version", `should be a whole number, not ${JSON.stringify(version) ?? "missing"}`);
  }
  if (version > PROJECT_VERSION) {
    throw new ProjectError(
      "version",
      `is ${version}: the file was made by a newer unbend (this one reads versions 0 to ${PROJECT_VERSION}); update unbend to open it`,
    );
  }
  const project =
    version === 0
      ? migrateV0(parse(ProjectV0Schema, data.project, "project"), repaired)
      : version === 1
        ? toProject(parse(ProjectSchema, data.project, "project"), repaired)
        : toProjectV2(parse(ProjectV2Schema, data.project, "project"), repaired);
  return { project, repaired, version };
}

/** A project from parsed JSON (readProjectFileData without the repairs). */
export const readProjectData = (data: unknown): Project => readProjectFileData(data).project;

/** The notice's words for the repairs made on opening, or "" when there were none. */
export const repairedNote = (repaired: readonly string[]): string =>
  repaired.length ? ` Repaired on opening: ${repaired.join("; ")}.` : "";
