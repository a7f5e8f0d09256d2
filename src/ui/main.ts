import "./style.css";
import { loadProjections } from "../crs";
import { autosaveKey, loadSaved } from "../state";
import { App, type SampleChoice } from "./app";
import { el } from "./dom";
import { readLing1978, readSampleProject, type Sample } from "./sample";

/** The bundled samples: where each is and how it is read. */
const SAMPLES: readonly (SampleChoice & { url: string; read(text: string): Sample })[] = [
  { id: "ling1978", name: "Ling 1978, Alaska", url: "samples/ling1978-table1.csv", read: (t) => readLing1978(t) },
  { id: "chukchi", name: "Synthetic Chukchi strip", url: "samples/chukchi/project.json", read: (t) => readSampleProject(t) },
];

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
    const saved = loadSaved(window.localStorage, autosaveKey(sample.name));
    if (sample.project.map.kind === "geographic" || (saved && !(saved instanceof Error) && saved.map.kind === "geographic")) await loadProjections();
    const app = new App(root, sample, window.localStorage, {
      choices: SAMPLES,
      current: choice.id,
      onChoose: (id) => {
        const url = new URL(window.location.href);
        url.searchParams.set("sample", id);
        window.location.assign(url);
      },
    });
    // For the browser tests and the console: the project history, read-only by convention.
    (window as unknown as { unbend?: App }).unbend = app;
  } catch (e) {
    root.replaceChildren(el("p", { role: "alert" }, `Could not open the sample "${choice.name}": ${e instanceof Error ? e.message : String(e)}`));
  }
}

void start();
