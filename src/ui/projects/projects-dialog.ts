/** The Projects dialog: the person's projects (open, rename, duplicate, delete and its undo), New, and the samples. */
import type { ProjectEntry } from "../../state";
import { el } from "../dom";
import type { SampleChoice } from "./opening";

/** What the dialog's buttons ask for; each resolves when done (the dialog is rendered again after). */
export interface ProjectsActions {
  open(id: string): void;
  openSample(id: string): void;
  create(): Promise<void>;
  /** Resolves with why the name cannot be used, or undefined once renamed. */
  rename(id: string, name: string): Promise<string | undefined>;
  duplicate(id: string): Promise<void>;
  remove(id: string): Promise<void>;
  undoRemove(id: string): Promise<void>;
}

/** What the dialog shows. */
export interface ProjectsView {
  readonly entries: readonly ProjectEntry[];
  /** The project open in this page, if it is one of the person's. */
  readonly current: string | undefined;
  readonly samples: readonly SampleChoice[];
  /** Deletions this page can still undo, the latest last. */
  readonly deleted: readonly ProjectEntry[];
}

const when = (ms: number) => (ms > 0 ? new Date(ms).toLocaleString() : "");

/** The list as a modal dialog, rendered afresh each time it opens or something in it changes. */
export class ProjectsDialog {
  readonly element = el("dialog", { id: "projects", "aria-labelledby": "projects-title" });
  private readonly status = el("p", { id: "projects-status", role: "status" });
  private view: ProjectsView | undefined;

  constructor(private readonly actions: ProjectsActions) {
    // The page's own keys (tools, Delete) stay out of the dialog; Esc closes it as a dialog does.
    this.element.addEventListener("keydown", (e) => e.stopPropagation());
  }

  get open(): boolean {
    return this.element.open;
  }

  show(view: ProjectsView): void {
    this.render(view);
    if (!this.element.open) this.element.showModal();
  }

  close(): void {
    this.element.close();
  }

  /** Say something in the dialog (what an action did, or why it could not). */
  say(text: string): void {
    this.status.textContent = text;
  }

  render(view: ProjectsView): void {
    this.view = view;
    const close = el("button", { type: "button", id: "projects-close" }, "Close");
    close.addEventListener("click", () => this.close());
    const create = this.button("project-new", "New project…", () => this.actions.create());
    this.element.replaceChildren(
      el("h2", { id: "projects-title" }, "Projects"),
      el(
        "p",
        { class: "unbend-hint" },
        "Each project keeps its own strip, map, points, autosave, views and images in this browser.",
      ),
      el("p", {}, create),
      this.table(view),
      ...this.undoLine(view),
      el("h3", {}, "Samples"),
      el(
        "p",
        { class: "unbend-hint" },
        "A sample opens as shipped. Your first edit makes it a project of your own (a copy); the sample itself never changes.",
      ),
      el(
        "ul",
        { id: "projects-samples" },
        ...view.samples.map((s) =>
          el(
            "li",
            {},
            s.name,
            " ",
            this.action("open-sample", "Open", () => this.actions.openSample(s.id), { "data-sample": s.id }),
          ),
        ),
      ),
      this.status,
      el("p", {}, close),
    );
  }

  private table(view: ProjectsView): HTMLElement {
    if (view.entries.length === 0)
      return el(
        "p",
        { id: "projects-none" },
        "No projects of your own yet: start one with New project, or open a sample.",
      );
    const sampleName = (id: string | undefined) => view.samples.find((s) => s.id === id)?.name ?? "";
    const rows = view.entries.map((e) => {
      const current = e.id === view.current;
      const name = el("td", { class: "unbend-project-name" }, e.name, current ? " (open)" : "");
      const open = this.action("open", "Open", () => this.actions.open(e.id));
      open.disabled = current;
      const rename = this.action("rename", "Rename", () => this.startRename(name, e));
      return el(
        "tr",
        { "data-id": e.id, ...(current ? { "aria-current": "true" } : {}) },
        name,
        el("td", {}, when(e.modified)),
        el("td", {}, sampleName(e.template)),
        el(
          "td",
          { class: "unbend-project-actions" },
          open,
          rename,
          this.action("duplicate", "Duplicate", () => this.actions.duplicate(e.id)),
          this.action("delete", "Delete", () => this.actions.remove(e.id)),
        ),
      );
    });
    return el(
      "table",
      { id: "projects-table" },
      el("caption", {}, "Your projects, the one changed last first"),
      el(
        "thead",
        {},
        el("tr", {}, ...["name", "last changed", "made from the sample", ""].map((h) => el("th", { scope: "col" }, h))),
      ),
      el("tbody", {}, ...rows),
    );
  }

  private undoLine(view: ProjectsView): HTMLElement[] {
    const last = view.deleted.at(-1);
    if (!last) return [];
    const undo = this.button("project-undo-delete", `Undo: bring "${last.name}" back`, () =>
      this.actions.undoRemove(last.id),
    );
    return [el("p", { id: "projects-deleted" }, `Deleted "${last.name}" (until the page is reloaded): `, undo)];
  }

  /** The name cell becomes a field: Enter renames, Esc leaves it as it was. */
  private startRename(cell: HTMLElement, e: ProjectEntry): void {
    const input = el("input", {
      type: "text",
      id: "project-rename-field",
      maxlength: "200",
      "aria-label": `new name for ${e.name}`,
    });
    input.value = e.name;
    const why = el("span", { class: "unbend-error", role: "alert" });
    cell.replaceChildren(input, why);
    input.addEventListener("keydown", (k) => {
      if (k.key === "Escape") {
        k.preventDefault(); // the field, not the dialog
        if (this.view) this.render(this.view);
      } else if (k.key === "Enter") {
        k.preventDefault();
        void this.actions.rename(e.id, input.value).then((problem) => {
          if (problem) why.textContent = ` ${problem}`;
        });
      }
    });
    input.focus();
    input.select();
  }

  private button(id: string, text: string, act: () => void | Promise<void>): HTMLButtonElement {
    return this.action("", text, act, { id });
  }

  /** A row's button, found by its `data-action` (a project's id may hold any character, so no element id). */
  private action(
    name: string,
    text: string,
    act: () => void | Promise<void>,
    attrs: Record<string, string> = {},
  ): HTMLButtonElement {
    const b = el("button", { type: "button", ...(name ? { "data-action": name } : {}), ...attrs }, text);
    b.addEventListener("click", () => void act());
    return b;
  }
}
