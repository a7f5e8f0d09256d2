/** The Data menu's actions, fetched on its first use (src/ui/lazy.ts): the exports, the imports and their dialogs. */
import { loadProjections } from "../../crs";
import {
  InputError,
  ProjectError,
  guessMapping,
  holdsControls,
  parseCsv,
  readMapped,
  readPoints,
  type CsvTable,
  type Field,
} from "../../io";
import { readProjectFileLoading, repairedNote, setTargets, stripCount, stripsOf, type Project } from "../../state";
import type { Solution } from "../fit/fitting";
import type { DataHost } from "./data-menu";
import type { ImageKeeper } from "../image/store";
import { download } from "./download";
import { embedImages, keepEmbedded } from "./embedded-images";
import { controlsCsv, controlsPoints, exportNames, projectFile, targetsCsv, targetsGeoJson } from "./exports";
import { exportGeoTiff } from "./geotiff-dialog";
import { askWhatCsvHolds, chooseColumns, confirmReplace, type CsvUse } from "./import-dialog";
import { geoJsonProblem, geoTiffProblem } from "./problems";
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

/** The files a Data menu item opens: a project, controls, targets added or in place of the project's. */
export type FileKind = "project" | CsvUse;

/**
 * What the Data menu's items do: every export, a project file opened as a project of its own, and
 * every other import as one undoable command, all or nothing (a file that cannot be used changes
 * nothing and says why).
 */
export class DataActions {
  constructor(
    private readonly host: DataHost,
    /** Aborted when the app is destroyed: a GeoTIFF export on its way ends with its worker. */
    private readonly ended: AbortSignal,
  ) {}

  /** Read a file the menu's item (or a drop) gave, as `kind`. */
  open(file: File, kind: FileKind): Promise<void> {
    if (kind === "project") return this.read(file, (f) => this.importProject(f));
    if (kind === "controls") return this.read(file, (f) => this.importControls(f));
    return this.read(file, (f) => this.importTargets(f, kind === "add targets" ? "add" : "replace"));
  }

  /** The rectified strip as a GeoTIFF, through its dialog and worker. */
  exportGeoTiff(close: () => void): void {
    const s = this.host.solution(),
      pyramid = this.host.stripPyramid?.();
    const why = geoTiffProblem(this.host.project(), s, pyramid);
    if (why || !s || !pyramid) {
      this.host.say(`The rectified strip cannot be exported: ${why ?? "no fit"}.`, true);
      return;
    }
    close();
    void exportGeoTiff(s, pyramid, (t, p) => this.host.say(t, p), this.ended);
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

  exportCsv(): void {
    const s = this.solution("the targets CSV");
    if (!s) return;
    const name = exportNames(this.host.project()).csv;
    download(name, targetsCsv(s), "text/csv");
    this.host.say(`Saved ${s.project.targets.length} targets to ${name}.`);
  }

  exportGeoJson(): void {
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

  exportPoints(): void {
    const p = this.host.project(),
      name = exportNames(p).points;
    if (p.controls.length === 0) {
      this.host.say("There are no controls to save.", true);
      return;
    }
    download(name, controlsPoints(p, this.host.solution()), "text/plain");
    this.host.say(`Saved ${p.controls.length} controls to ${name} (QGIS georeferencer format).`);
  }

  exportControlsCsv(): void {
    const p = this.host.project(),
      name = exportNames(p).controlsCsv;
    if (p.controls.length === 0) {
      this.host.say("There are no controls to save.", true);
      return;
    }
    download(name, controlsCsv(p, this.host.solution()), "text/csv");
    this.host.say(`Saved ${p.controls.length} controls to ${name}.`);
  }

  exportProject(): void {
    const p = this.host.project(),
      name = exportNames(p).project;
    download(name, projectFile(p), "application/json");
    this.host.say(`Saved the project to ${name}.`);
  }

  /** The project file with the images kept in this browser inside it (one file to move elsewhere). */
  async exportProjectWithImages(): Promise<void> {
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

  /**
   * A project file opens as a project of its own in the person's list (the project open here
   * stays as it is: see ProjectsList.openFile). Only where it cannot be kept so (the browser keeps
   * nothing) is it offered in place of this one, asked first, one undoable step.
   */
  private async importProject(file: File): Promise<void> {
    const text = await file.text();
    // A proj string as the map's CRS is read through proj4, which may still be on its way.
    const read = await readProjectFileLoading(text, () =>
      this.host.say(`${file.name}: waiting for the projection library, which reads its map's CRS (a proj string)…`),
    );
    const details = opened(read.project),
      repairs = repairedNote(read.repaired);
    // Embedded images go to the browser's storage: the autosave then writes keys, not base64.
    const keep = (p: Project, keeper: ImageKeeper | undefined) => keepEmbedded(p, keeper);
    if (this.host.openProject) {
      const why = await this.host.openProject(read.project, file.name, keep, details, repairs);
      if (why === undefined) return;
      const here = this.host.project().name;
      const asked = `${file.name} cannot be kept as a project of its own in this browser (${why}). Open it in place of "${here}"? Ctrl+Z puts "${here}" back until the page is reloaded; Data, Project file saves it first.`;
      if (!(await confirmReplace("replace-confirm", "Open in place of this project?", asked, "Open in its place"))) {
        this.host.say(`Cancelled: ${file.name} was not opened; "${here}" is as it was.`);
        return;
      }
    }
    const next = await keep(read.project, this.host.keeper);
    // A geographic project draws through proj4, loaded on demand.
    if (next.map.kind === "geographic") await loadProjections();
    this.host.run(`open project ${file.name}`, replaceProject(next));
    this.host.say(
      `Opened ${file.name} (${details}) in place of the project; Ctrl+Z puts the previous project back.${repairs}`,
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
    const what = await askWhatCsvHolds(file.name, await likelyUse(file));
    if (what === undefined) this.host.say(`Cancelled: nothing read from ${file.name}.`);
    else await this.open(file, what);
  }

  /** The table's rows through a guessed mapping, asking for the columns it could not guess; undefined when cancelled. */
  private async mapped(table: CsvTable, required: Field[]) {
    const { mapping, missing } = guessMapping(table.header, required);
    if (missing.length === 0) return readMapped(table, mapping, required);
    const chosen = await chooseColumns(table.file, table.header, required, mapping, missing, table.rows[0]?.fields);
    if (!chosen) {
      this.host.say(`Cancelled: nothing read from ${table.file}.`);
      return undefined;
    }
    return readMapped(table, chosen, required);
  }
}

/** The header's bytes read to guess what a dropped CSV holds: a header is one line, short. */
const HEADER_BYTES = 1 << 16;

/** What a CSV most likely holds, from its header: control pairs when it has map columns, else targets. */
async function likelyUse(file: File): Promise<CsvUse> {
  try {
    const text = await file.slice(0, HEADER_BYTES).text();
    const line = text.split(/\r?\n/).find((l) => l.trim() !== "" && !l.startsWith("#"));
    return line !== undefined && !holdsControls(parseCsv(line, file.name).header) ? "add targets" : "controls";
  } catch {
    return "controls"; // an unreadable header is for the reading itself to name
  }
}
