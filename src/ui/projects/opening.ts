/** What the page opens from its address: a project of the person's, or a bundled sample as a template. */
import { copyName, distinctName, newProjectId, projectNameProblem, type ProjectEntry } from "../../state";

/** A bundled sample, as the page offers it. */
export interface SampleChoice {
  readonly id: string;
  readonly name: string;
}

/**
 * What the page opens. A template is a sample shown as shipped: nothing is saved until the
 * person's first edit, which makes it a project of their own (`entry`, named as a copy).
 */
export type Opening =
  | { readonly kind: "own"; readonly entry: ProjectEntry; readonly created: boolean }
  | { readonly kind: "template"; readonly sample: SampleChoice; readonly entry: ProjectEntry };

/** The page's parameters: ?project=<id> (created=1 right after New), ?sample=<id>, ?deleted=<id>. */
const PARAMS = ["project", "sample", "created", "deleted"] as const;

/**
 * What to open: the project the address names; else the sample it names, as a template; else
 * the project opened last, the one changed last, and with none the first sample. `missing` is
 * a project the address names that this browser does not have.
 */
export function chooseOpening(
  params: URLSearchParams,
  list: readonly ProjectEntry[],
  samples: readonly SampleChoice[],
  last: string | undefined,
  now = Date.now(),
): { opening: Opening; missing?: string } {
  const wanted = params.get("project");
  const named = wanted === null ? undefined : list.find((e) => e.id === wanted);
  if (named) return { opening: { kind: "own", entry: named, created: params.get("created") === "1" } };
  const missing = wanted === null ? {} : { missing: wanted };
  const sampleId = params.get("sample");
  const own = list.find((e) => e.id === last) ?? list[0];
  if (sampleId === null && own) return { opening: { kind: "own", entry: own, created: false }, ...missing };
  const sample = samples.find((s) => s.id === sampleId) ?? samples[0]!;
  return { opening: templateOf(sample, list, now), ...missing };
}

/** A sample as a template: the entry its first edit saves it under, named as a copy new to the list. */
export function templateOf(sample: SampleChoice, list: readonly ProjectEntry[], now = Date.now()): Opening {
  const name = copyName(
    sample.name,
    list.map((e) => e.name),
  );
  return {
    kind: "template",
    sample,
    entry: { id: newProjectId(), name, created: now, modified: now, template: sample.id },
  };
}

/** This page's address with only `params` set (the rest of the query dropped). */
export function pageUrl(params: Partial<Record<(typeof PARAMS)[number], string>>, href = window.location.href): string {
  const url = new URL(href);
  for (const p of PARAMS) url.searchParams.delete(p);
  for (const [k, v] of Object.entries(params)) if (v !== undefined) url.searchParams.set(k, v);
  return url.toString();
}

/** Where the id of the project opened last is kept (a convenience: without it the one changed last opens). */
const LAST_KEY = "unbend:last-project";

export function lastOpened(storage: Storage | undefined): string | undefined {
  try {
    return storage?.getItem(LAST_KEY) ?? undefined;
  } catch {
    return undefined;
  }
}

export function rememberOpened(storage: Storage | undefined, id: string): void {
  try {
    storage?.setItem(LAST_KEY, id);
  } catch {
    // full or refused: the project changed last opens instead
  }
}

/** Where the page that opened a project file leaves what the next page says about it (this tab only, read once). */
const openedKey = (id: string) => `unbend:opened:${id}`;

/** The tab's sessionStorage, or undefined where touching it throws. */
function tabStorage(): Storage | undefined {
  try {
    return window.sessionStorage;
  } catch {
    return undefined;
  }
}

/** Leave the note the page of project `id` says on opening (a file opened as that project). */
export function leaveOpenedNote(id: string, text: string, storage = tabStorage()): void {
  try {
    storage?.setItem(openedKey(id), text);
  } catch {
    // refused: the page says it reopened the project
  }
}

/** The note left for project `id`, taken (a reload says it no more). */
export function takeOpenedNote(id: string, storage = tabStorage()): string | undefined {
  try {
    const text = storage?.getItem(openedKey(id)) ?? undefined;
    storage?.removeItem(openedKey(id));
    return text;
  } catch {
    return undefined;
  }
}

/**
 * The name a project opened from file `file` gets: the name the file gives it (else the file's
 * name without `.unbend.json`), set apart from the names `taken` ("X (2)").
 */
export function openedName(name: string, file: string, taken: Iterable<string>): string {
  const stem = file.replace(/(\.unbend)?\.json$/i, "").trim() || file;
  return distinctName(projectNameProblem(name) ? stem : name, taken);
}
