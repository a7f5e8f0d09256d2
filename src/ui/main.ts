/** The page's entry: the bundled samples, the app, and the project it reopens. */
import "./style.css";
import { loadProjections } from "../crs";
import { Autosave, autosaveKey, imageKeysOf } from "../state";
import { App, type SampleChoice } from "./app";
import { el } from "./dom";
import { readLing1978, readSampleProject, type Sample } from "./sample";

/** The bundled samples: where each is and how it is read. */
const SAMPLES: readonly (SampleChoice & { url: string; read(text: string): Sample })[] = [
  { id: "ling1978", name: "Ling 1978, Alaska", url: "samples/ling1978-table1.csv", read: (t) => readLing1978(t) },
  {
    id: "chukchi",
    name: "Synthetic Chukchi strip",
    url: "samples/chukchi/project.json",
    read: (t) => readSampleProject(t),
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

/**
 * Hold a shared lock named `name` while this page is open; resolves with whether this page is the
 * only one holding it (false when it cannot tell: no Web Locks).
 */
async function onlyPageOpen(name: string): Promise<boolean> {
  const locks = (navigator as Partial<Navigator>).locks;
  if (!locks) return false;
  try {
    await new Promise<void>((granted, refused) => {
      locks
        .request(name, { mode: "shared" }, () => {
          granted();
          return new Promise<never>(() => undefined); // held until the page goes
        })
        .catch(refused);
    });
    const { held = [] } = await locks.query();
    return held.filter((l) => l.name === name).length <= 1;
  } catch {
    return false;
  }
}

async function start(): Promise<void> {
  const root = document.getElementById("app")!;
  const wanted = new URLSearchParams(window.location.search).get("sample");
  const choice = SAMPLES.find((s) => s.id === wanted) ?? SAMPLES[0]!;
  root.textContent = `Loading the sample "${choice.name}"…`;
  try {
    const res = await fetch(choice.url);
    if (!res.ok) throw new Error(`${choice.url}: HTTP ${res.status}`);
    const sample = choice.read(await res.text());
    // proj4 loads on demand: before the app when the sample or the project saved for it is geographic.
    const autosave = await Autosave.open(autosaveKey(sample.name), window.indexedDB, storageOrUndefined());
    const saved = await autosave.load();
    const project = saved.project instanceof Error ? undefined : saved.project;
    if (sample.project.map.kind === "geographic" || project?.map.kind === "geographic") await loadProjections();
    const app = new App(
      root,
      sample,
      { autosave, saved },
      {
        choices: SAMPLES,
        current: choice.id,
        onChoose: (id) => {
          const url = new URL(window.location.href);
          url.searchParams.set("sample", id);
          window.location.assign(url);
        },
      },
    );
    // Images kept for projects no longer open are dropped (not when the saved project was unusable,
    // nor while another tab has this project open: its undo may still need them).
    void onlyPageOpen(`${autosave.key}:open`).then((alone) => {
      if (alone && !(saved.project instanceof Error)) void autosave.forgetImagesBut(imageKeysOf(app.history.current));
    });
    // For the browser tests and the console: the project history, read-only by convention.
    (window as unknown as { unbend?: App }).unbend = app;
  } catch (e) {
    root.replaceChildren(
      el(
        "p",
        { role: "alert" },
        `Could not open the sample "${choice.name}": ${e instanceof Error ? e.message : String(e)}`,
      ),
    );
  }
}

void start();
