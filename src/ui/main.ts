import "./style.css";
import { DEFAULT_MODEL } from "../geometry";
import { App } from "./app";
import { el } from "./dom";
import { readLing1978 } from "./sample";

const SAMPLE = "samples/ling1978-table1.csv";

async function start(): Promise<void> {
  const root = document.getElementById("app")!;
  root.textContent = "Loading the Ling 1978 sample…";
  try {
    const res = await fetch(SAMPLE);
    if (!res.ok) throw new Error(`${SAMPLE}: HTTP ${res.status}`);
    const app = new App(root, readLing1978(await res.text()), DEFAULT_MODEL, window.localStorage);
    // For the browser tests and the console: the project history, read-only by convention.
    (window as unknown as { unbend?: App }).unbend = app;
  } catch (e) {
    root.replaceChildren(el("p", { role: "alert" }, `Could not open the sample: ${e instanceof Error ? e.message : String(e)}`));
  }
}

void start();
