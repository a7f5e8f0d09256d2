import { MODELS } from "../geometry";
import { flightLineProblem, type FlightLine } from "../strip";
import { tileUrlProblem } from "./map-setup";
import type { ControlPair, ImageRef, MapSetup, Project, Target } from "./project";

/** The project file's format name and version: bump the version when Project changes shape. */
export const PROJECT_FORMAT = "unbend-project";
export const PROJECT_VERSION = 1;

/** The project as a file's text (pretty JSON, stable key order as built). */
export function writeProject(project: Project): string {
  return JSON.stringify({ format: PROJECT_FORMAT, version: PROJECT_VERSION, project }, null, 1);
}

/** A problem in a project file, with the JSON path of the field ("project.controls[2].map"). */
export class ProjectError extends Error {
  constructor(readonly path: string, what: string) {
    super(`${path}: ${what}`);
    this.name = "ProjectError";
  }
}

type Obj = Record<string, unknown>;
const isObj = (v: unknown): v is Obj => typeof v === "object" && v !== null && !Array.isArray(v);

function obj(v: unknown, path: string): Obj {
  if (!isObj(v)) throw new ProjectError(path, "should be an object");
  return v;
}
function num(v: unknown, path: string): number {
  if (typeof v !== "number" || !Number.isFinite(v)) throw new ProjectError(path, "should be a finite number");
  return v;
}
function str(v: unknown, path: string, max = 2000): string {
  if (typeof v !== "string") throw new ProjectError(path, "should be text");
  if (v.length > max) throw new ProjectError(path, `is longer than ${max} characters`);
  return v;
}
function bool(v: unknown, path: string): boolean {
  if (typeof v !== "boolean") throw new ProjectError(path, "should be true or false");
  return v;
}
function pair(v: unknown, path: string): [number, number] {
  if (!Array.isArray(v) || v.length !== 2) throw new ProjectError(path, "should be a pair of numbers [a, b]");
  return [num(v[0], `${path}[0]`), num(v[1], `${path}[1]`)];
}
function list(v: unknown, path: string): unknown[] {
  if (!Array.isArray(v)) throw new ProjectError(path, "should be a list");
  return v;
}

function image(v: unknown, path: string): ImageRef {
  const o = obj(v, path);
  const width = num(o.width, `${path}.width`), height = num(o.height, `${path}.height`);
  if (!(width > 0 && height > 0)) throw new ProjectError(path, "width and height should be positive");
  return {
    name: str(o.name, `${path}.name`),
    width, height,
    ...(o.src !== undefined ? { src: str(o.src, `${path}.src`) } : {}),
    ...(o.key !== undefined ? { key: str(o.key, `${path}.key`) } : {}),
  };
}

function line(v: unknown, path: string): FlightLine {
  const o = obj(v, path);
  const l: FlightLine = {
    p0: pair(o.p0, `${path}.p0`), p1: pair(o.p1, `${path}.p1`), mirrored: bool(o.mirrored, `${path}.mirrored`),
    pixelAlong: num(o.pixelAlong, `${path}.pixelAlong`), pixelAcross: num(o.pixelAcross, `${path}.pixelAcross`),
  };
  const problem = flightLineProblem(l);
  if (problem) throw new ProjectError(path, problem);
  return l;
}

function map(v: unknown, path: string): MapSetup {
  const o = obj(v, path);
  if (o.kind === "planar") {
    const kmPerUnit = num(o.kmPerUnit, `${path}.kmPerUnit`);
    if (!(kmPerUnit > 0)) throw new ProjectError(`${path}.kmPerUnit`, "should be positive");
    let placed: MapSetup & { kind: "planar" } = { kind: "planar", kmPerUnit, units: str(o.units, `${path}.units`, 64) };
    if (o.image !== undefined) {
      const w = list(obj(o.image, `${path}.image`).world, `${path}.image.world`);
      if (w.length !== 6) throw new ProjectError(`${path}.image.world`, "should be the six numbers of a world file");
      const world = w.map((x, i) => num(x, `${path}.image.world[${i}]`)) as unknown as readonly [number, number, number, number, number, number];
      if (world[0] * world[3] - world[1] * world[2] === 0) throw new ProjectError(`${path}.image.world`, "places the image on a line (its determinant is 0)");
      placed = { ...placed, image: { ...image(o.image, `${path}.image`), world } };
    }
    return placed;
  }
  if (o.kind === "geographic") {
    const tiles = obj(o.tiles, `${path}.tiles`);
    // The browser fetches this URL for every tile: a javascript: or data: template is refused here too.
    const urlProblem = tileUrlProblem(str(tiles.url, `${path}.tiles.url`));
    if (urlProblem) throw new ProjectError(`${path}.tiles.url`, urlProblem);
    const setup: MapSetup = {
      kind: "geographic",
      crs: str(o.crs, `${path}.crs`, 2000),
      tiles: { url: str(tiles.url, `${path}.tiles.url`), attribution: str(tiles.attribution, `${path}.tiles.attribution`) },
    };
    if (o.raster === undefined) return setup;
    const r = obj(o.raster, `${path}.raster`);
    const b = list(r.bounds, `${path}.raster.bounds`);
    if (b.length !== 4) throw new ProjectError(`${path}.raster.bounds`, "should be [west, south, east, north]");
    const bounds = b.map((x, i) => num(x, `${path}.raster.bounds[${i}]`)) as unknown as readonly [number, number, number, number];
    if (!(bounds[0] < bounds[2] && bounds[1] < bounds[3])) throw new ProjectError(`${path}.raster.bounds`, "west should be below east and south below north");
    return { ...setup, raster: { ...image(o.raster, `${path}.raster`), bounds } };
  }
  throw new ProjectError(`${path}.kind`, `should be "planar" or "geographic", not ${JSON.stringify(o.kind)}`);
}

function ids<T extends { id: string }>(items: T[], path: string): T[] {
  const seen = new Set<string>();
  items.forEach((x, i) => {
    if (x.id === "") throw new ProjectError(`${path}[${i}].id`, "is empty");
    if (seen.has(x.id)) throw new ProjectError(`${path}[${i}].id`, `'${x.id}' is used twice`);
    seen.add(x.id);
  });
  return items;
}

/** A project from parsed JSON, checked field by field; the first problem is thrown with its path. */
export function readProjectData(data: unknown): Project {
  const top = obj(data, "file");
  if (top.format !== PROJECT_FORMAT) throw new ProjectError("format", `should be "${PROJECT_FORMAT}": this is not an unbend project`);
  if (top.version !== PROJECT_VERSION) throw new ProjectError("version", `is ${JSON.stringify(top.version)}; this app reads version ${PROJECT_VERSION}`);
  const p = obj(top.project, "project");
  const model = str(p.model, "project.model", 64);
  if (!Object.hasOwn(MODELS, model)) throw new ProjectError("project.model", `'${model}' is not a model (${Object.keys(MODELS).join(", ")})`);
  const strip = obj(p.strip, "project.strip");
  const controls = ids(list(p.controls, "project.controls").map((v, i): ControlPair => {
    const at = `project.controls[${i}]`, c = obj(v, at);
    return { id: str(c.id, `${at}.id`, 64), strip: pair(c.strip, `${at}.strip`), map: pair(c.map, `${at}.map`), enabled: c.enabled === undefined ? true : bool(c.enabled, `${at}.enabled`) };
  }), "project.controls");
  const targets = ids(list(p.targets, "project.targets").map((v, i): Target => {
    const at = `project.targets[${i}]`, t = obj(v, at);
    return {
      id: str(t.id, `${at}.id`, 64), strip: pair(t.strip, `${at}.strip`),
      ...(t.label !== undefined ? { label: str(t.label, `${at}.label`, 200) } : {}),
      ...(t.time !== undefined ? { time: str(t.time, `${at}.time`, 64) } : {}),
      ...(t.truth !== undefined ? { truth: pair(t.truth, `${at}.truth`) } : {}),
    };
  }), "project.targets");
  let k: number | undefined;
  if (p.k !== undefined) {
    k = num(p.k, "project.k");
    if (!(k > 0)) throw new ProjectError("project.k", "should be positive");
  }
  return {
    name: str(p.name, "project.name", 200), model,
    ...(k !== undefined ? { k } : {}),
    strip: { line: line(strip.line, "project.strip.line"), ...(strip.image !== undefined ? { image: image(strip.image, "project.strip.image") } : {}) },
    map: map(p.map, "project.map"),
    controls, targets,
  };
}

/** A project from a file's text; a ProjectError (or "not JSON") names what is wrong and where. */
export function readProject(text: string): Project {
  let data: unknown;
  try {
    data = JSON.parse(text);
  } catch (e) {
    throw new ProjectError("file", `is not JSON (${e instanceof Error ? e.message : String(e)})`);
  }
  return readProjectData(data);
}
