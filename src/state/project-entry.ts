/** A person's project as the list knows it: id, name, when made and changed, the sample it came from. */
import * as v from "valibot";
import { MAX_NAME } from "../io";
import { errorOf, type BrowserStores } from "./stores";

/**
 * One project in the list. The project itself (its file, session and images) is kept under
 * `autosaveKey(id)`; this entry is what the list shows without reading the project.
 */
export interface ProjectEntry {
  readonly id: string;
  /** The project's name, as its file has it at the last save. */
  readonly name: string;
  /** Milliseconds since 1970 (Date.now()). */
  readonly created: number;
  readonly modified: number;
  /** The bundled sample it was made from, by the sample's id (Reset to sample), if any. */
  readonly template?: string;
  /** When it was deleted: kept until the next page load, so that the deletion can be undone. */
  readonly deleted?: number;
}

/** Where a project (its file, session and images) is saved; a sample's name was the id before the list (version 1). */
export const autosaveKey = (id: string) => `unbend:project:${id}`;
export const PROJECT_KEY_PREFIX = autosaveKey("");

/** localStorage's copy of an entry, where there is no IndexedDB. */
export const entryKey = (id: string) => `unbend:meta:${id}`;
export const ENTRY_KEY_PREFIX = entryKey("");

/** The longest id read back (a uuid is 36; a version 1 id is a sample's name). */
const MAX_ID = MAX_NAME;
/** An id names storage keys, which use ":" to set suffixes apart: it never holds one. */
export const isProjectId = (id: string) => id.length > 0 && id.length <= MAX_ID && !id.includes(":");

/** A new project's id. */
export const newProjectId = (): string => `p-${crypto.randomUUID()}`;

const time = v.pipe(v.number(), v.finite(), v.minValue(0));
const EntrySchema = v.object({
  id: v.pipe(v.string(), v.check(isProjectId)),
  name: v.pipe(v.string(), v.maxLength(MAX_NAME)),
  created: time,
  modified: time,
  template: v.optional(v.pipe(v.string(), v.maxLength(MAX_ID))),
  deleted: v.optional(time),
});

/** An entry read back: undefined when it is not of the shape written (the project is then found by its record). */
export function readEntry(value: unknown): ProjectEntry | undefined {
  const r = v.safeParse(EntrySchema, value);
  if (!r.success) return undefined;
  const { template, deleted, ...rest } = r.output;
  return { ...rest, ...(template === undefined ? {} : { template }), ...(deleted === undefined ? {} : { deleted }) };
}

/** Write an entry: to IndexedDB, else to localStorage. Rejects with the storage's error. */
export async function putEntry(stores: BrowserStores, entry: ProjectEntry): Promise<void> {
  if (stores.db) return stores.db.meta.put(entry.id, entry);
  if (!stores.storage) throw new Error("this browser keeps nothing (no IndexedDB, no localStorage)");
  try {
    stores.storage.setItem(entryKey(entry.id), JSON.stringify(entry));
  } catch (e) {
    throw errorOf(e);
  }
}

/** Delete an entry from both places (quietly: a later opening tries again). */
export async function deleteEntry(stores: BrowserStores, id: string): Promise<void> {
  try {
    stores.storage?.removeItem(entryKey(id));
  } catch {
    // storage refused
  }
  await stores.db?.meta.delete(id);
}

/** The longest name a copy gets before its " (copy)" (a name may hold MAX_NAME characters). */
const MAX_COPY_BASE = MAX_NAME - " (copy 999)".length;

/**
 * A name for a copy of `name` that no project in `taken` has: "X (copy)", then "X (copy 2)", ...
 *
 * @example copyName("Beaufort", ["Beaufort", "Beaufort (copy)"]) // "Beaufort (copy 2)"
 */
export function copyName(name: string, taken: Iterable<string>): string {
  const used = new Set(taken);
  const base = name.replace(/ \(copy(?: \d+)?\)$/, "").slice(0, MAX_COPY_BASE);
  for (let i = 1; ; i++) {
    const next = i === 1 ? `${base} (copy)` : `${base} (copy ${i})`;
    if (!used.has(next)) return next;
  }
}

/** The longest name kept before a distinct name's " (n)". */
const MAX_DISTINCT_BASE = MAX_NAME - " (999)".length;

/**
 * `name` (trimmed), or when a project in `taken` has it "name (2)", "name (3)", ...: the name a
 * project opened from a file gets, so that two projects in the list never share one.
 *
 * @example distinctName("Beaufort", ["Beaufort", "Beaufort (2)"]) // "Beaufort (3)"
 */
export function distinctName(name: string, taken: Iterable<string>): string {
  const used = new Set(taken);
  const n = name.trim().slice(0, MAX_NAME);
  if (!used.has(n)) return n;
  const base = n.slice(0, MAX_DISTINCT_BASE);
  for (let i = 2; ; i++) if (!used.has(`${base} (${i})`)) return `${base} (${i})`;
}

/** Why a project cannot have this name, or undefined when it can (the name is taken trimmed). */
export function projectNameProblem(name: string): string | undefined {
  const n = name.trim();
  if (n === "") return "A project needs a name.";
  if (n.length > MAX_NAME) return `A project's name is at most ${MAX_NAME} characters (this one has ${n.length}).`;
  return undefined;
}
