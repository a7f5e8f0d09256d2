/** The Data menu in the header: exports, project files and imports (their actions fetched on first use). */
import type { Command, Project } from "../../state";
import { el } from "../dom";
import type { ImageKeeper } from "../image/store";
import type { Pyramid } from "../image/messages";
import type { Solution } from "../fit/fitting";
import { lazyPart, type Say } from "../lazy";
import type { DataActions, FileKind } from "./data-actions";
import { geoJsonProblem, geoTiffProblem } from "./problems";

/** What the Data menu asks of the app. */
export interface DataHost {
  project(): Project;
  /** The last good fit (the one the tables show), if any. */
  solution(): Solution | undefined;
  run(label: string, command: Command): void;
  say(text: string, problem?: boolean): void;
  /**
   * Open a project read from a file as a project of its own (ProjectsList.openFile; `details`: what
   * it holds, `repairs`: what reading it repaired): resolves with why it could not be kept.
   * Without it (no projects list: the unit tests' app) the file replaces the project.
   */
  openProject?(
    read: Project,
    file: string,
    keep: (project: Project, keeper: ImageKeeper) => Promise<Project>,
    details: string,
    repairs: string,
  ): Promise<string | undefined>;
  /** Where opened images are kept (to embed them in a project file, and to keep embedded ones). */
  readonly keeper?: ImageKeeper | undefined;
  /** The strip image as the page decoded it, if it is shown. */
  stripPyramid?(): Pyramid | undefined;
  /** The tracks' export items (src/ui/tracks/tracks-exports.ts), kept in step by render. */
  readonly tracks?: { readonly items: readonly HTMLElement[]; render(): void };
}

/**
 * The Data menu in the header: exports (targets CSV and GeoJSON, controls as CSV and `.points`, the
 * project file) and imports (a project file, controls from `.points` or CSV, targets from CSV,
 * with a column-mapping dialog when the header does not say). A project file opens as a project
 * of its own; every other import is one undoable command; all or nothing: a file that cannot be
 * used changes nothing and says why. Also the
 * autosave's notice: when storage refuses, it says so and offers the project file. What the items
 * do (data-actions.ts) is fetched on the first use of one; the menu and its items' states are here.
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
  private readonly say: Say = (text, problem) => this.host.say(text, problem);
  /** The items' actions, fetched on first use (a failure said on the status line). */
  private readonly actions = lazyPart("Data menu's actions", async () => {
    const { DataActions } = await import("./data-actions");
    return new DataActions(this.host, this.ended.signal);
  });

  constructor(private readonly host: DataHost) {
    const button = (id: string, text: string, act: () => void) => {
      const b = el("button", { type: "button", id }, text);
      b.addEventListener("click", act);
      return b;
    };
    const item = (id: string, text: string, run: (actions: DataActions) => void | Promise<void>) =>
      el(
        "li",
        {},
        button(id, text, () => this.act(run)),
      );
    this.geoJsonButton = button("export-geojson", "Targets as GeoJSON", () => this.act((a) => a.exportGeoJson()));
    this.geoTiffButton = button("export-geotiff", "Rectified strip (GeoTIFF)…", () =>
      this.act((a) => a.exportGeoTiff(() => (this.element.open = false))),
    );
    const menu = el(
      "div",
      { class: "unbend-data-items", role: "group", "aria-label": "data" },
      el("h2", {}, "Export"),
      el(
        "ul",
        {},
        item("export-csv", "Targets as CSV (with error estimates)", (a) => a.exportCsv()),
        el("li", {}, this.geoJsonButton, " ", this.geoJsonWhy),
        el("li", {}, this.geoTiffButton, " ", this.geoTiffWhy),
        // The controls' two formats share a line: one more line would take the open menu past a 640 px window.
        el(
          "li",
          {},
          button("export-controls-csv", "Controls as CSV", () => this.act((a) => a.exportControlsCsv())),
          " ",
          button("export-points", "Controls as QGIS .points", () => this.act((a) => a.exportPoints())),
        ),
        ...(host.tracks?.items ?? []),
        item("export-project", "Project file (.unbend.json)", (a) => a.exportProject()),
        item("export-project-images", "Project file with its images embedded", (a) => a.exportProjectWithImages()),
      ),
      el("h2", {}, "Import"),
      el(
        "ul",
        {},
        el("li", {}, this.fileButton("import-project", "Open a project file…", ".json,application/json", "project")),
        el(
          "li",
          {},
          this.fileButton(
            "import-controls",
            "Add controls (.points or CSV)…",
            ".points,.csv,.txt,.tsv,text/csv",
            "controls",
          ),
        ),
        el(
          "li",
          {},
          this.fileButton("import-targets-add", "Add targets (CSV)…", ".csv,.txt,.tsv,text/csv", "add targets"),
        ),
        el(
          "li",
          {},
          this.fileButton("import-targets", "Replace the targets (CSV)…", ".csv,.txt,.tsv,text/csv", "replace targets"),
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
    save.addEventListener("click", () => this.act((a) => a.exportProject()));
    this.notice.replaceChildren(
      overtaken
        ? "Another tab saved this project after this one did, so this tab no longer autosaves it (that would overwrite the other tab's work). Nothing is lost while the page stays open: "
        : "The browser's storage is full or refused, so this project is no longer autosaved. Nothing is lost while the page stays open: ",
      save,
      " keeps it (open it again from Data, Open a project file).",
    );
    this.notice.hidden = false;
  }

  private fileButton(id: string, text: string, accept: string, kind: FileKind): HTMLElement {
    const input = el("input", { type: "file", id, accept, class: "unbend-file-input" });
    input.addEventListener("change", () => {
      const file = input.files?.[0];
      input.value = "";
      if (file) this.act((a) => a.open(file, kind));
    });
    return el("label", { for: id, class: "unbend-file-label" }, text, input);
  }

  /**
   * A data file dropped on the page: a project file opens, a `.points` file adds controls, a CSV
   * asks whether it holds controls or targets. Anything else is refused by name.
   */
  async dropped(file: File): Promise<void> {
    await (await this.actions(this.say))?.dropped(file);
  }

  /** Run an item's action once the actions are here (a failure to fetch them is said, and nothing changes). */
  private act(run: (actions: DataActions) => void | Promise<void>): void {
    void this.actions(this.say).then((a) => a && !this.ended.signal.aborted && run(a));
  }
}
