/** The page's entry: the person's projects and the bundled samples, the app, and the project it reopens. */
// The styles in this order: each file keeps its place in the cascade the page was tested with.
import "./styles/page.css";
import "./styles/marks.css";
import "./styles/controls.css";
import "./styles/images.css";
import "./styles/data.css";
import { loadProjections } from "../crs";
import { loadInverse, loadModels } from "../geometry";
import { autosaveKey, emptyProject, imageKeysOf, ProjectShelf, type Project, type Saved } from "../state";
import { App } from "./app";
import { el } from "./dom";
import { usesOnDemandModel } from "./fit/models-on-demand";
import { hold, holders, openLock, undoLock } from "./projects/locks";
import {
  chooseOpening,
  lastOpened,
  pageUrl,
  rememberOpened,
  takeOpenedNote,
  type SampleChoice,
} from "./projects/opening";
import type { Sample } from "./sample";
import { readSampleProject } from "./sample-project";
import { LING1978_NAME, TWO_PASS_NAME } from "./sample-names";

/** How a sample's file (and its truth, if it has one) is read. */
type SampleReader = (text: string, truth?: string) => Sample;

/** The bundled samples: where each is and how it is read. */
const SAMPLES: readonly (SampleChoice & {
  url: string;
  truthUrl?: string;
  /** The reader, fetched beside the file where it is not in the first load (the Ling table's CSV parser, the two-pass sample's). */
  reader(): Promise<SampleReader>;
})[] = [
  {
    id: "ling1978",
    name: LING1978_NAME,
    url: "samples/ling1978-table1.csv",
    reader: async () => {
      // Its tables (the app's, with the published method) fetched now too, not once the app is up.
      void import("./panels/paper-tables").catch(() => undefined);
      const { readLing1978 } = await import("./sample");
      return (t) => readLing1978(t);
    },
  },
  {
    id: "chukchi",
    name: "Synthetic Chukchi strip",
    url: "samples/chukchi/project.json",
    reader: () => Promise.resolve((t) => readSampleProject(t)),
  },
  {
    id: "chukchi-two-pass",
    name: TWO_PASS_NAME,
    url: "samples/chukchi-two-pass/sample.json",
    truthUrl: "samples/chukchi-two-pass/truth.json",
    reader: async () => {
      const { readTwoPassSample } = await import("./two-pass-sample");
      return (t, truth) => readTwoPassSample(t, truth);
    },
  },
];

/** localStorage, or undefined where merely touching it throws (some privacy settings). */
function storageOrUndefined(): Storage | undefined {
  try {
    return window.localStorage;
  } catch {
    return undefined;
  }
}

async function fetchText(url: string): Promise<string> {
  const res = await fetch(url);
  if (!res.ok) throw new Error(`${url}: HTTP ${res.status}`);
  return res.text();
}

async function fetchSample(id: string): Promise<Sample> {
  const choice = SAMPLES.find((s) => s.id === id) ?? SAMPLES[0]!;
  const [text, truth, read] = await Promise.all([
    fetchText(choice.url),
    choice.truthUrl === undefined ? undefined : fetchText(choice.truthUrl),
    choice.reader(),
  ]);
  return read(text, truth);
}

/**
 * What the app opens on besides the saved project: for a sample as shipped, the sample; for a
 * project made from a sample, that sample (Reset to sample, the paper's tables on the Ling
 * sample's); for any other, an empty project of its name (should its save be unusable).
 */
async function baseOf(template: string | undefined, name: string, own: boolean): Promise<Sample | undefined> {
  if (template === undefined) return { name, project: emptyProject(name) };
  try {
    return await fetchSample(template);
  } catch (e) {
    if (!own) throw e;
    return undefined; // the person's project opens all the same, with nothing to reset to
  }
}

async function start(): Promise<void> {
  const root = document.getElementById("app")!;
  root.textContent = "Loading…";
  const params = new URLSearchParams(window.location.search);
  let what = "the project";
  // The fit's inverse (the tools' predictions, the floes' on other strips), fetched while the projects are read.
  const inverse = loadInverse().catch(() => undefined);
  try {
    const storage = storageOrUndefined();
    const shelf = await ProjectShelf.open(window.indexedDB, storage, SAMPLES);
    // Deletions are final once a page opens, but for those a page can still undo (and the one this address undoes).
    const deletedId = params.get("deleted") ?? undefined;
    const held = await holders();
    // Without Web Locks no page can be told apart: only this address's deletion is spared.
    const spared = (id: string) =>
      id === deletedId || (held?.has(undoLock(id)) ?? false) || (held?.has(openLock(autosaveKey(id))) ?? false);
    await shelf.purge(spared);
    const list = await shelf.list();
    const { opening, missing } = chooseOpening(params, list, SAMPLES, lastOpened(storage));
    const entry = opening.entry;
    what = opening.kind === "template" ? `the sample "${opening.sample.name}"` : `the project "${entry.name}"`;
    root.textContent = `Loading ${what}…`;
    const own = opening.kind === "own";
    const template = await baseOf(entry.template, entry.name, own);
    const sample = template ?? { name: entry.name, project: emptyProject(entry.name) };
    const autosave = shelf.autosave(entry);
    const saved: Saved = own ? await autosave.load() : { project: undefined, session: undefined };
    const project = saved.project instanceof Error ? undefined : saved.project;
    // proj4 loads on demand: before the app when the sample or the saved project is geographic.
    if (sample.project.map.kind === "geographic" || project?.map.kind === "geographic") await loadProjections();
    // So do the models but the default, when a strip is fitted by one (a failure is the app's to say).
    if (usesOnDemandModel(project ?? sample.project)) await loadModels().catch(() => undefined);
    await inverse;
    // The page's address names what it shows (a reload opens it again); the deletion's undo is the app's now.
    const deleted = deletedId === undefined ? undefined : await shelf.find(deletedId);
    if (own) rememberOpened(storage, entry.id);
    window.history.replaceState(
      null,
      "",
      own ? pageUrl({ project: entry.id }) : pageUrl(params.has("sample") ? { sample: opening.sample.id } : {}),
    );
    const app = new App(
      root,
      sample, // the paper's tables come with the Ling sample: on it and the projects made from it only

      { autosave, saved },
      {
        shelf,
        opening,
        samples: SAMPLES,
        deleted: deleted?.deleted ? deleted : undefined,
        missing,
        noTemplate: template === undefined,
        // The page that opened a project file as this project left what to say of it.
        opened: own ? takeOpenedNote(entry.id) : undefined,
      },
    );
    forgetUnnamedImages(app.history.current, saved, own, autosave);
    // For the browser tests and the console: the project history, read-only by convention.
    (window as unknown as { unbend?: App }).unbend = app;
  } catch (e) {
    root.replaceChildren(
      el("p", { role: "alert" }, `Could not open ${what}: ${e instanceof Error ? e.message : String(e)}`),
    );
  }
}

/**
 * Images kept for a project that it no longer names are dropped (not when its saved file was
 * unusable, nor while another tab has it open: its undo may still need them). The lock held
 * here says the project is open in this page, to other pages' purges and deletions.
 */
function forgetUnnamedImages(
  current: Project,
  saved: Saved,
  own: boolean,
  autosave: { key: string; forgetImagesBut(keep: ReadonlySet<string>): Promise<number> },
): void {
  void hold(openLock(autosave.key)).then(async () => {
    const alone = ((await holders())?.get(openLock(autosave.key)) ?? 2) <= 1;
    if (own && alone && !(saved.project instanceof Error)) void autosave.forgetImagesBut(imageKeysOf(current));
  });
}

void start();
