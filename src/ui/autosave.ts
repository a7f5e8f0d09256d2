import { MODELS, type Control } from "../geometry";
import type { Project } from "./project";
import type { Target } from "./sample";

/** The stored form's version: bump it when Project changes shape, and old saves are ignored. */
export const AUTOSAVE_VERSION = 1;

const isNum = (v: unknown): v is number => typeof v === "number" && Number.isFinite(v);
const isObj = (v: unknown): v is Record<string, unknown> => typeof v === "object" && v !== null;

function readControl(v: unknown): Control | undefined {
  if (!isObj(v) || typeof v.id !== "string" || !isNum(v.S) || !isNum(v.t) || !isNum(v.X) || !isNum(v.Y)) return undefined;
  if (v.enabled !== undefined && typeof v.enabled !== "boolean") return undefined;
  return { id: v.id, S: v.S, t: v.t, X: v.X, Y: v.Y, enabled: v.enabled !== false };
}

function readTarget(v: unknown): Target | undefined {
  if (!isObj(v) || typeof v.id !== "string" || !isNum(v.S) || !isNum(v.t)) return undefined;
  if (v.measured === undefined) return { id: v.id, S: v.S, t: v.t };
  const m = v.measured;
  if (!isObj(m) || !isNum(m.X) || !isNum(m.Y)) return undefined;
  return { id: v.id, S: v.S, t: v.t, measured: { X: m.X, Y: m.Y } };
}

/** The project as stored text. */
export function serialize(project: Project): string {
  return JSON.stringify({ version: AUTOSAVE_VERSION, project });
}

/**
 * A stored project, checked field by field; anything malformed (another version, a missing or
 * non-finite number, an unknown model) is an error naming what is wrong, never a half project.
 */
export function deserialize(text: string): Project {
  let data: unknown;
  try {
    data = JSON.parse(text);
  } catch {
    throw new Error("the saved project is not JSON");
  }
  if (!isObj(data) || data.version !== AUTOSAVE_VERSION) throw new Error(`the saved project is not version ${AUTOSAVE_VERSION}`);
  const p = data.project;
  if (!isObj(p)) throw new Error("the saved project is missing");
  if (typeof p.model !== "string" || !Object.hasOwn(MODELS, p.model)) throw new Error(`the saved model '${String(p.model)}' is unknown`);
  if (!isNum(p.kmPerUnit) || p.kmPerUnit <= 0) throw new Error("the saved km per unit is not a positive number");
  if (!Array.isArray(p.controls) || !Array.isArray(p.targets)) throw new Error("the saved controls or targets are not lists");
  const controls = p.controls.map(readControl), targets = p.targets.map(readTarget);
  const bad = controls.findIndex((c) => c === undefined);
  if (bad >= 0) throw new Error(`saved control ${bad + 1} is malformed`);
  const badT = targets.findIndex((t) => t === undefined);
  if (badT >= 0) throw new Error(`saved target ${badT + 1} is malformed`);
  return { model: p.model, kmPerUnit: p.kmPerUnit, controls: controls as Control[], targets: targets as Target[] };
}

/** Where the project of a sample is saved in localStorage. */
export const autosaveKey = (sample: string) => `unbend:project:${sample}`;

/** Read a saved project: undefined when there is none, an Error when there is one that cannot be used. */
export function loadSaved(storage: Storage, key: string): Project | Error | undefined {
  let text: string | null;
  try {
    text = storage.getItem(key);
  } catch {
    return undefined; // storage refused (private mode, quota): start from the sample
  }
  if (text === null) return undefined;
  try {
    return deserialize(text);
  } catch (e) {
    return e instanceof Error ? e : new Error(String(e));
  }
}

/** Save, quietly giving up when storage refuses (the app works without it). */
export function save(storage: Storage, key: string, project: Project): boolean {
  try {
    storage.setItem(key, serialize(project));
    return true;
  } catch {
    return false;
  }
}
