/** The Data menu in the header: exports, project files and imports. */
import { loadProjections } from "../../crs";
import {
  InputError,
  ProjectError,
  guessMapping,
  parseCsv,
  readMapped,
  readPoints,
  type CsvTable,
  type Field,
} from "../../io";
import {
  readProjectFile,
  repairedNote,
  setTargets,
  stripCount,
  stripsOf,
  type Command,
  type Project,
} from "../../state";
import { el } from "../dom";
import { embedImages, keepEmbedded } from "./embedded-images";
import type { ImageKeeper } from "../image/store";
import type { Pyramid } from "../image/messages";
import { exportGeoTiff, geoTiffProblem } from "./geotiff-dialog";
import { download } from "./download";
import { controlsPoints, exportNames, geoJsonProblem, projectFile, targetsCsv, targetsGeoJson } from "./exports";
import type { Solution } from "../fit/fitting";
import { askWhatCsvHolds, chooseColumns } from "./import-dialog";
import {
  addControls,
  checkFloesJoin,
  addTargets,
  controlsFromPoints,
  controlsFromRows,
  joinTargets,
  replaceProject,
  requiredFields,
  targetsFromRows,
} from "./imports";

/** What the Data menu asks of the app. */
export interface DataHost {
  project(): Project;
  /** The last good fit (the one the tables show), if any. */
  solution(): Solution | undefined;
  run(label: string, command: Command): void;
  say(text: string, problem?: boolean): void;
  /** Where opened images are kept (to embed them in a project file, and to keep embedded ones). */
  readonly keeper?: ImageKeeper | undefined;
  /** The strip image as the page decoded it, if it is shown. */
  stripPyramid?(): Pyramid | undefined;
  /** The tracks' export items (src/ui/tracks/tracks-exports.ts), kept in step by render. */
  readonly tracks?: { readonly items: readonly HTMLElement[]; render(): void };
}

/** What an opened project holds, for the notice: its points, and its strips when there are several. */
function opened(p: Project): string {
  const points = `${p.controls.length} controls, ${p.targets.length} targets`;
  const n = stripCount(p);
  if (n === 1) return points;
  const all = stripsOf(p).reduce((sum, s) => sum + s.controls.length + s.targets.length, 0);
  return `${n} strips, ${all} points in all; the strip shown: ${points}`;
}

/** The largest file read (a project with embedded images is the big one). */
const MAX_FILE_BYTES = 64 * 1024 * 1024;

/** A file's problem as the status line says it: file, line, JSON path where there is one. */
function problemText(file: string, e: unknown): string {
  if (e instanceof ProjectError) return `${file}:${e.line ?? 1}: ${e.path}: ${e.what}`;
  if (e instanceof InputError) return e.message;
  return `${file}: ${e instanceof Error ? e.message : String(e)}`;
}

/**
 * The Data menu in the header: exports (targets CSV and GeoJSON, controls as `.points`, the
 * project file) and imports (a project file, controls from `.points` or CSV, targets from CSV,
 * with a column-mapping dialog when the header does not say). Every import is one undoable
 * command, all or nothing: a file that cannot be used changes nothing and says why. Also the
 * autosave's notice: when storage refuses, it says so and offers the project file.
 */
export class DataMenu {
  readonly element: HTMLDetailsElement;
  /** Shown under the status line while the autosave fails: the reason and a way to save. */
  readonly notice = el("p", { id: "autosave-status", role: "alert", class: "unbend-error", hidden: "" });
  private readonly geoJsonButton: HTMLButtonElement;
  private readonly geoJsonWhy = el("span", { id: "export-geojson-why", class: "unbend-hint" });
  private readonly geoTiffButton: HTMLButtonElement;
  private readonly geoTiffWhy = el("span", { id: "export-geotiff-why", class: "unbend-hint" });
  private saving = true;
  /** Aborted when the app is destroyed: a GeoTIFF export on its way ends with its worker. */
  private readonly ended = new AbortController();

  constructor(private readonly host: DataHost) {
    const button = (id: string, text: string, act: () => void) => {
      const b = el("button", { type: "button", id }, text);
      b.addEventListener("click", act);
      return b;
    };
    this.geoJsonButton = button("export-geojson", "Targets as GeoJSON", () => this.exportGeoJson());
    this.geoTiffButton = button("export-geotiff", "Rectified strip (GeoTIFF)…", () => this.exportGeoTiff());
    const menu = el(
      "div",
      { class: "unbend-data-items", role: "group", "aria-label": "data" },
      el("h2", {}, "Export"),
      el(
        "ul",
        {},
        el(
          "li",
          {},
          button("export-csv", "Targets as CSV (with error estimates)", () => this.exportCsv()),
        ),
        el("li", {}, this.geoJsonButton, " ", this.geoJsonWhy),
        el("li", {}, this.geoTiffButton, " ", this.geoTiffWhy),
        el(
          "li",
          {},
          button("export-points", "Controls as QGIS .points", () => this.exportPoints()),
        ),
        ...(host.tracks?.items ?? []),
        el(
          "li",
          {},
          button("export-project", "Project file (.unbend.json)", () => this.exportProject()),
        ),
        el(
          "li",
          {},
          button(
            "export-project-images",
            "Project file with its images embedded",
            () => void this.exportProjectWithImages(),
          ),
        ),
      ),
      el("h2", {}, "Import"),
      el(
        "ul",
        {},
        el(
          "li",
          {},
          this.fileButton("import-project", "Open a project file…", ".json,application/json", (f) =>
            this.importProject(f),
          ),
        ),
        el(
          "li",
          {},
          this.fileButton("import-controls", "Add controls (.points or CSV)…", ".points,.csv,.txt,.tsv,text/csv", (f) =>
            this.importControls(f),
          ),
        ),
        el(
          "li",
          {},
          this.fileButton("import-targets-add", "Add targets (CSV)…", ".csv,.txt,.tsv,text/csv", (f) =>
            this.importTargets(f, "add"),
          ),
        ),
        el(
          "li",
          {},
          this.fileButton("import-targets", "Replace the targets (CSV)…", ".csv,.txt,.tsv,text/csv", (f) =>
            this.importTargets(f, "replace"),
          ),
        ),
      ),
      el(
        "p",
        { class: "unbend-hint" },
        "Or drop a file anywhere on the page: a project file opens, a .points file adds controls, a CSV asks what it holds.",
      ),
    );
    this.element = el("details", { class: "unbend-data", id: "data-menu" }, el("summary", {}, "Data"), menu);
    // Hung from the summary's right edge; where the header has wrapped the menu to the left, from its left edge.
    // The side is chosen on the click that opens it (before it is drawn: the toggle event comes a task later),
    // from the menu's width by its style, then checked against the drawn menu when it opens.
    const summary = this.element.querySelector("summary")!;
    summary.addEventListener("click", () => {
      if (this.element.open) return;
      const rem = parseFloat(getComputedStyle(document.documentElement).fontSize) || 16;
      const width = Math.min(26 * rem, window.innerWidth - 1.5 * rem) + 1.6 * rem + 2;
      menu.classList.toggle("unbend-data-left", this.element.getBoundingClientRect().right < width);
    });
    this.element.addEventListener("toggle", () => {
      this.render(host.project());
      if (!this.element.open) return;
      if (menu.classList.contains("unbend-data-left")) {
        if (menu.getBoundingClientRect().right > window.innerWidth) menu.classList.remove("unbend-data-left");
      } else if (menu.getBoundingClientRect().left < 0) menu.classList.add("unbend-data-left");
    });
    // Esc closes the open menu (and goes no further: the tools' Esc is for the panes).
    this.element.addEventListener("keydown", (e) => {
      if (e.key !== "Escape" || !this.element.open) return;
      e.stopPropagation();
      this.element.open = false;
      this.element.querySelector("summary")?.focus();
    });
  }

  /** Keep the GeoJSON item's state (and its reason) in step with the map's kind. */
  render(project: Project): void {
    this.host.tracks?.render();
    const why = geoJsonProblem(project);
    this.geoJsonButton.disabled = why !== undefined;
    this.geoJsonWhy.textContent = why === undefined ? "" : `Not for a planar map: ${why}.`;
    const tiffWhy = geoTiffProblem(project, this.host.solution(), this.host.stripPyramid?.());
    this.geoTiffButton.disabled = tiffWhy !== undefined;
    this.geoTiffWhy.textContent = tiffWhy === undefined ? "" : `Not now: ${tiffWhy}.`;
  }

  /** Stop for good (the app is destroyed): a GeoTIFF export's dialog closes and its worker ends. */
  stop(): void {
    this.ended.abort();
  }

  /** The rectified strip as a GeoTIFF, through its dialog and worker. */
  private exportGeoTiff(): void {
    const s = this.host.solution(),
      pyramid = this.host.stripPyramid?.();
    const why = geoTiffProblem(this.host.project(), s, pyramid);
    if (why || !s || !pyramid) {
      this.host.say(`The rectified strip cannot be exported: ${why ?? "no fit"}.`, true);
      return;
    }
    this.element.open = false;
    void exportGeoTiff(s, pyramid, (t, p) => this.host.say(t, p), this.ended.signal);
  }

  /** The autosave's outcome: a failure (storage refused, or another tab saved since) says so (once) and offers the project file; a success clears it. */
  saved(ok: boolean, overtaken = false): void {
    if (ok === this.saving) return;
    this.saving = ok;
    if (ok) {
      this.notice.hidden = true;
      this.notice.replaceChildren();
      return;
    }
    const save = el("button", { type: "button", id: "autosave-export" }, "Save the project file");
    save.addEventListener("click", () => this.exportProject());
    this.notice.replaceChildren(
      overtaken
        ? "Another tab saved this project after this one did, so this tab no longer autosaves it (that would overwrite the other tab's work). Nothing is lost while the page stays open: "
        : "The browser's storage is full or refused, so this project is no longer autosaved. Nothing is lost while the page stays open: ",
      save,
      " keeps it (open it again from Data, Open a project file).",
    );
    this.notice.hidden = false;
  }

  private fileButton(id: string, text: string, accept: string, open: (file: File) => Promise<void>): HTMLElement {
    const input = el("input", { type: "file", id, accept, class: "unbend-file-input" });
    input.addEventListener("change", () => {
      const file = input.files?.[0];
      input.value = "";
      if (file) void this.read(file, open);
    });
    return el("label", { for: id, class: "unbend-file-label" }, text, input);
  }

  private async read(file: File, open: (file: File) => Promise<void>): Promise<void> {
    if (file.size > MAX_FILE_BYTES) {
      this.host.say(
        `${file.name}: ${Math.round(file.size / 1e6)} MB is more than the ${MAX_FILE_BYTES / 1024 / 1024} MiB this app reads; nothing changed.`,
        true,
      );
      return;
    }
    try {
      await open(file);
    } catch (e) {
      this.host.say(`${problemText(file.name, e)} (nothing changed)`, true);
    }
  }

  private exportCsv(): void {
    const s = this.solution("the targets CSV");
    if (!s) return;
    const name = exportNames(this.host.project()).csv;
    download(name, targetsCsv(s), "text/csv");
    this.host.say(`Saved ${s.project.targets.length} targets to ${name}.`);
  }

  private exportGeoJson(): void {
    const why = geoJsonProblem(this.host.project());
    if (why) {
      this.host.say(why, true);
      return;
    }
    const s = this.solution("the GeoJSON");
    if (!s) return;
    const name = exportNames(this.host.project()).geojson;
    download(name, targetsGeoJson(s), "application/geo+json");
    this.host.say(`Saved the targets, the flight path and the controls to ${name}.`);
  }

  private exportPoints(): void {
    const p = this.host.project(),
      name = exportNames(p).points;
    if (p.controls.length === 0) {
      this.host.say("There are no controls to save.", true);
      return;
    }
    download(name, controlsPoints(p, this.host.solution()), "text/plain");
    this.host.say(`Saved ${p.controls.length} controls to ${name} (QGIS georeferencer format).`);
  }

  private exportProject(): void {
    const p = this.host.project(),
      name = exportNames(p).project;
    download(name, projectFile(p), "application/json");
    this.host.say(`Saved the project to ${name}.`);
  }

  /** The project file with the images kept in this browser inside it (one file to move elsewhere). */
  private async exportProjectWithImages(): Promise<void> {
    const p = this.host.project(),
      name = exportNames(p).project;
    const { project, missing } = await embedImages(p, this.host.keeper);
    download(name, projectFile(project), "application/json");
    const left = missing.length
      ? ` Not in this browser's storage, so left out (open ${missing.length > 1 ? "them" : "it"} again to include ${missing.length > 1 ? "them" : "it"}): ${missing.join(", ")}.`
      : "";
    this.host.say(`Saved the project with its images to ${name}.${left}`, missing.length > 0);
  }

  /**
   * The current project's fit, or undefined after saying why there is none. A refused fit's last
   * good one is not written: it would place targets (and deleted ones) by controls that are not
   * the project's now.
   */
  private solution(what: string): Solution | undefined {
    const s = this.host.solution();
    if (!s) this.host.say(`No fit yet, so ${what} cannot be written: add controls until the model fits.`, true);
    else if (s.project !== this.host.project())
      this.host.say(
        `The fit was refused, so ${what} cannot be written: the targets would be placed by an older fit. Diagnostics says what the model needs.`,
        true,
      );
    else return s;
    return undefined;
  }

  private async importProject(file: File): Promise<void> {
    const text = await file.text();
    // Embedded images go to the browser's storage: the autosave then writes keys, not base64.
    const read = readProjectFile(text);
    const next = await keepEmbedded(read.project, this.host.keeper);
    // A geographic project draws through proj4, loaded on demand.
    if (next.map.kind === "geographic") await loadProjections();
    this.host.run(`open project ${file.name}`, replaceProject(next));
    this.host.say(
      `Opened ${file.name} (${opened(next)}); Ctrl+Z puts the previous project back.${repairedNote(read.repaired)}`,
    );
  }

  private async importControls(file: File): Promise<void> {
    const text = await file.text(),
      p = this.host.project();
    const points = /\.points$/i.test(file.name) || /^\s*(#\s*CRS|mapX)/i.test(text);
    let got;
    if (points) got = controlsFromPoints(p, readPoints(text, file.name), file.name);
    else {
      const table = parseCsv(text, file.name);
      const rows = await this.mapped(table, requiredFields("controls", p));
      if (!rows) return;
      got = controlsFromRows(this.host.project(), rows, file.name);
    }
    const n = got.controls.length;
    this.host.run(`add ${n} control${n === 1 ? "" : "s"} from ${file.name}`, addControls(got.controls));
    const renamed = got.renamed.length
      ? ` Renamed, as the ids were taken: ${got.renamed.map(([a, b]) => `${a} to ${b}`).join(", ")}.`
      : "";
    this.host.say(
      `Added ${n} control${n === 1 ? "" : "s"} from ${file.name} (${got.controls.map((c) => c.id).join(", ")}); Ctrl+Z takes them out.${renamed}`,
    );
  }

  /** Targets from a CSV, added to the project's (taken ids renamed) or in place of them. */
  private async importTargets(file: File, mode: "add" | "replace"): Promise<void> {
    const table = parseCsv(await file.text(), file.name);
    const rows = await this.mapped(table, requiredFields("targets", this.host.project()));
    if (!rows) return;
    const p = this.host.project(),
      read = targetsFromRows(p, rows, file.name);
    checkFloesJoin(mode === "replace" ? { ...p, targets: [] } : p, read, rows, file.name);
    const truths = read.filter((t) => t.truth).length;
    const withTruth = truths ? `, ${truths} with a true position` : "";
    // In place of the targets, but beside the controls: an id a control has is renamed (one id, one point).
    const { targets, renamed } = joinTargets(mode === "replace" ? { ...p, targets: [] } : p, read);
    const names = renamed.length
      ? ` Renamed, as the ids were taken: ${renamed.map(([a, b]) => `${a} to ${b}`).join(", ")}.`
      : "";
    if (mode === "replace") {
      this.host.run(`replace the targets from ${file.name}`, setTargets(targets));
      this.host.say(
        `Read ${targets.length} targets from ${file.name}${withTruth} in place of the previous ones; Ctrl+Z puts those back.${names}`,
      );
      return;
    }
    this.host.run(`add ${targets.length} targets from ${file.name}`, addTargets(targets));
    this.host.say(
      `Added ${targets.length} target${targets.length === 1 ? "" : "s"} from ${file.name}${withTruth}; Ctrl+Z takes them out.${names}`,
    );
  }

  /**
   * A data file dropped on the page: a project file opens, a `.points` file adds controls, a CSV
   * asks whether it holds controls or targets. Anything else is refused by name.
   */
  async dropped(file: File): Promise<void> {
    if (/\.json$/i.test(file.name)) return this.read(file, (f) => this.importProject(f));
    if (/\.points$/i.test(file.name)) return this.read(file, (f) => this.importControls(f));
    if (!/\.(csv|tsv|txt)$/i.test(file.name)) {
      this.host.say(
        `${file.name}: not a file unbend reads here (a project .json, a .points file, a CSV; images go on the strip or the map); nothing changed.`,
        true,
      );
      return;
    }
    const what = await askWhatCsvHolds(file.name);
    if (what === undefined) this.host.say(`Cancelled: nothing read from ${file.name}.`);
    else if (what === "controls") await this.read(file, (f) => this.importControls(f));
    else await this.read(file, (f) => this.importTargets(f, what === "add targets" ? "add" : "replace"));
  }

  /** The table's rows through a guessed mapping, asking for the columns it could not guess; undefined when cancelled. */
  private async mapped(table: CsvTable, required: Field[]) {
    const { mapping, missing } = guessMapping(table.header, required);
    if (missing.length === 0) return readMapped(table, mapping, required);
    const chosen = await chooseColumns(table.file, table.header, required, mapping, missing);
    if (!chosen) {
      this.host.say(`Cancelled: nothing read from ${table.file}.`);
      return undefined;
    }
    return readMapped(table, chosen, required);
  }
}
