import { controlQuality, type Solution } from "./fitting";
import { coord, fixed } from "./format";
import { TARGET_ROWS } from "./limits";
import { el } from "./dom";
import type { Project } from "./project";

const head = (cols: readonly string[]) => el("thead", {}, el("tr", {}, ...cols.map((h) => el("th", { scope: "col" }, h))));

/** What the controls table asks of the app. */
export interface ControlsTableHandlers {
  onSelect(id: string): void;
  onEnable(id: string, enabled: boolean): void;
}

/**
 * The controls: strip and map coordinates, the fit's residual and leave-one-out error (map
 * units), and an enable box. Clicking a row (or Enter on it) selects the control.
 */
export class ControlsTable {
  readonly element: HTMLTableElement;
  private readonly body = el("tbody");

  constructor(private readonly handlers: ControlsTableHandlers) {
    this.element = el("table", { id: "controls-table" },
      el("caption", {}, "Controls (residual and leave-one-out in map units)"),
      head(["id", "S", "t", "X", "Y", "residual", "leave-one-out", "enabled"]), this.body);
  }

  render(project: Project, solution: Solution | undefined): void {
    const quality = solution ? controlQuality(solution) : new Map();
    // Rows are rebuilt: keep the keyboard focus on the same row or checkbox.
    const focused = this.body.contains(document.activeElement) ? document.activeElement : null;
    const focusId = focused?.closest("tr")?.getAttribute("data-id") ?? undefined;
    const focusBox = focused instanceof HTMLInputElement;
    this.body.replaceChildren(...project.controls.map((c) => {
      const q = quality.get(c.id);
      const box = el("input", { type: "checkbox", "aria-label": `use control ${c.id} in the fit` });
      box.checked = c.enabled !== false;
      box.addEventListener("click", (e) => e.stopPropagation());
      box.addEventListener("change", () => this.handlers.onEnable(c.id, box.checked));
      const row = el("tr", { tabindex: "0", "data-id": c.id, title: `centre both panes on ${c.id}` },
        el("td", {}, c.id), el("td", {}, coord(c.S)), el("td", {}, coord(c.t)), el("td", {}, coord(c.X)), el("td", {}, coord(c.Y)),
        el("td", {}, fixed(q?.residual, 3)), el("td", {}, fixed(q?.leaveOneOut, 3)), el("td", {}, box));
      row.addEventListener("click", () => this.handlers.onSelect(c.id));
      row.addEventListener("keydown", (e) => {
        if (e.key === "Enter") this.handlers.onSelect(c.id);
      });
      return row;
    }));
    if (focusId !== undefined) {
      const row = Array.from(this.body.rows).find((r) => r.dataset.id === focusId);
      (focusBox ? row?.querySelector("input") : row)?.focus();
    }
  }
}

const EXTRAPOLATED = "extrapolated: outside the controls' S range";

/** The targets: strip coordinates, where the fit puts them, where they were measured, the error in km. */
export class TargetsTable {
  readonly element: HTMLTableElement;
  private readonly body = el("tbody");
  private readonly caption = el("caption", {}, "Targets projected onto the map");

  constructor() {
    this.element = el("table", { id: "targets-table" },
      this.caption,
      head(["id", "S", "t", "computed X", "computed Y", "measured X", "measured Y", "error (km)"]), this.body);
  }

  /** The targets the rows were built for, and the cells that change with the fit. */
  private built: Solution["project"]["targets"] | undefined;
  private cells: HTMLTableCellElement[][] = [];

  /** Rows from the last good solution: a refused fit leaves the previous numbers standing. */
  render(solution: Solution | undefined): void {
    if (!solution) return;
    const { project, targets, flags } = solution;
    if (project.targets === this.built) {
      // Same targets, new fit (a drag): rewrite only the computed cells.
      this.cells.forEach((row, i) => {
        const p = project.targets[i]!;
        const X = targets[2 * i]!, Y = targets[2 * i + 1]!;
        row[0]!.textContent = coord(X);
        row[1]!.textContent = coord(Y);
        row[2]!.textContent = fixed(p.measured ? Math.hypot(X - p.measured.X, Y - p.measured.Y) * project.kmPerUnit : undefined, 2);
        row[0]!.parentElement!.title = flags[i] ? EXTRAPOLATED : "";
      });
      return;
    }
    this.built = project.targets;
    this.cells = [];
    const n = project.targets.length;
    this.caption.textContent = n > TARGET_ROWS ? `Targets projected onto the map (the first ${TARGET_ROWS} of ${n})` : "Targets projected onto the map";
    this.body.replaceChildren(...project.targets.slice(0, TARGET_ROWS).map((p, i) => {
      const X = targets[2 * i]!, Y = targets[2 * i + 1]!;
      const err = p.measured ? Math.hypot(X - p.measured.X, Y - p.measured.Y) * project.kmPerUnit : undefined;
      const row = el("tr", { "data-id": p.id },
        el("td", {}, p.id), el("td", {}, coord(p.S)), el("td", {}, coord(p.t)), el("td", {}, coord(X)), el("td", {}, coord(Y)),
        el("td", {}, coord(p.measured?.X)), el("td", {}, coord(p.measured?.Y)), el("td", {}, fixed(err, 2)));
      if (flags[i]) row.title = EXTRAPOLATED;
      const td = row.querySelectorAll("td");
      this.cells.push([td[3]!, td[4]!, td[7]!]);
      return row;
    }));
  }
}
