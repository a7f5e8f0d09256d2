import type { ControlPair, Project } from "../state";
import { controlQuality, type Solution } from "./fitting";
import { coord, fixed } from "./format";
import { TARGET_ROWS } from "./limits";
import { el } from "./dom";

const head = (cols: readonly string[]) => el("thead", {}, el("tr", {}, ...cols.map((h) => el("th", { scope: "col" }, h))));

const geographic = (p: Project) => p.map.kind === "geographic";
const degrees = (x: number | undefined) => fixed(x, 5);

/** What the controls table asks of the app. */
export interface ControlsTableHandlers {
  onSelect(id: string, additive: boolean): void;
  onEnable(id: string, enabled: boolean): void;
  /** A new name; returns why it cannot be used, or undefined when it was. */
  onRename(id: string, name: string): string | undefined;
}

/**
 * The controls: strip pixels and S, t; map X, Y (and lon/lat on a geographic map); the fit's
 * residual and leave-one-out error in map units and km; an enable box. Clicking a row (or Enter
 * on it) selects the control and centres both panes on it; F2 or double-click renames it.
 */
export class ControlsTable {
  readonly element: HTMLTableElement;
  private readonly body = el("tbody");
  private headRow: HTMLTableSectionElement;
  private geographic: boolean | undefined;
  private last: { project: Project; solution: Solution | undefined; selected: ReadonlySet<string> } | undefined;

  constructor(private readonly handlers: ControlsTableHandlers) {
    this.headRow = el("thead");
    this.element = el("table", { id: "controls-table" },
      el("caption", {}, "Controls (click a row to centre both panes on it; F2 renames)"), this.headRow, this.body);
  }

  private header(geo: boolean): void {
    if (this.geographic === geo) return;
    this.geographic = geo;
    const cols = ["id", "col", "row", "S", "t", ...(geo ? ["lon", "lat"] : []), "X", "Y", "residual", "leave-one-out", "leave-one-out (km)", "enabled"];
    this.headRow.replaceWith((this.headRow = head(cols)));
  }

  render(project: Project, solution: Solution | undefined, selected: ReadonlySet<string> = new Set()): void {
    this.last = { project, solution, selected };
    const geo = geographic(project);
    this.header(geo);
    const quality = solution ? controlQuality(solution) : new Map();
    const planar = new Map(solution?.derived.controls.map((c) => [c.id, c]));
    const km = solution?.derived.map.kmPerUnit ?? NaN;
    // Rows are rebuilt: keep the keyboard focus on the same row or checkbox.
    const focused = this.body.contains(document.activeElement) ? document.activeElement : null;
    const focusId = focused?.closest("tr")?.getAttribute("data-id") ?? undefined;
    const focusBox = focused instanceof HTMLInputElement;
    this.body.replaceChildren(...project.controls.map((c) => {
      const q = quality.get(c.id), d = planar.get(c.id);
      const box = el("input", { type: "checkbox", "aria-label": `use control ${c.id} in the fit` });
      box.checked = c.enabled;
      box.addEventListener("click", (e) => e.stopPropagation());
      box.addEventListener("change", () => this.handlers.onEnable(c.id, box.checked));
      const mapCells = geo
        ? [degrees(c.map[0]), degrees(c.map[1]), coord(d?.X), coord(d?.Y)]
        : [coord(c.map[0]), coord(c.map[1])];
      const row = el("tr", { tabindex: "0", "data-id": c.id, title: `centre both panes on ${c.id}`, "aria-selected": String(selected.has(c.id)) },
        el("td", { class: "unbend-id" }, c.id), el("td", {}, fixed(c.strip[0], 1)), el("td", {}, fixed(c.strip[1], 1)),
        el("td", {}, coord(d?.S)), el("td", {}, coord(d?.t)),
        ...mapCells.map((v) => el("td", {}, v)),
        el("td", {}, fixed(q?.residual, 3)), el("td", {}, fixed(q?.leaveOneOut, 3)), el("td", {}, fixed(q ? q.leaveOneOut * km : undefined, 2)),
        el("td", {}, box));
      row.addEventListener("click", (e) => this.handlers.onSelect(c.id, e.shiftKey));
      row.addEventListener("dblclick", () => this.rename(row, c));
      row.addEventListener("keydown", (e) => {
        if (e.target !== row) return;
        if (e.key === "Enter") this.handlers.onSelect(c.id, e.shiftKey);
        else if (e.key === "F2") {
          e.preventDefault();
          this.rename(row, c);
        }
      });
      return row;
    }));
    if (focusId !== undefined) {
      const row = Array.from(this.body.rows).find((r) => r.dataset.id === focusId);
      (focusBox ? row?.querySelector("input") : row)?.focus();
    }
  }

  /** Edit the control's name in place: Enter keeps it, Esc or leaving the field drops it. */
  rename(row: HTMLTableRowElement, c: ControlPair): void {
    const cell = row.querySelector<HTMLTableCellElement>(".unbend-id");
    if (!cell || cell.querySelector("input")) return;
    const input = el("input", { type: "text", value: c.id, "aria-label": `new name for control ${c.id}`, maxlength: "64", size: "8" });
    const problem = el("span", { class: "unbend-error", role: "alert" });
    cell.replaceChildren(input, problem);
    input.focus();
    input.select();
    let done = false;
    const finish = (keep: boolean) => {
      if (done) return;
      if (keep) {
        const why = this.handlers.onRename(c.id, input.value);
        if (why) {
          problem.textContent = ` ${why}`;
          return;
        }
      }
      done = true;
      if (this.last) this.render(this.last.project, this.last.solution, this.last.selected);
    };
    input.addEventListener("click", (e) => e.stopPropagation());
    input.addEventListener("keydown", (e) => {
      e.stopPropagation();
      if (e.key === "Enter") finish(true);
      else if (e.key === "Escape") finish(false);
    });
    input.addEventListener("blur", () => finish(false));
  }

  /** The row of control `id`, for focus after a selection from a pane. */
  row(id: string): HTMLTableRowElement | undefined {
    return Array.from(this.body.rows).find((r) => r.dataset.id === id);
  }
}

const EXTRAPOLATED = "extrapolated: outside the controls' S range";

/** What the targets table asks of the app. */
export interface TargetsTableHandlers {
  onSelect(id: string, additive: boolean): void;
  onDescribe(id: string, label: string, time: string): void;
}

/**
 * A rough error for each target from the controls' leave-one-out errors: interpolated in S
 * between the neighbouring enabled controls, the end control's beyond the ends. Planar units.
 */
export function errorEstimates(solution: Solution, limit = Infinity): Float64Array {
  const quality = controlQuality(solution);
  const nodes = solution.derived.controls
    .filter((c) => c.enabled !== false && Number.isFinite(quality.get(c.id)?.leaveOneOut))
    .map((c) => ({ S: c.S, e: quality.get(c.id)!.leaveOneOut }))
    .sort((a, b) => a.S - b.S);
  const S = solution.derived.targetS, out = new Float64Array(Math.min(S.length, limit)).fill(NaN);
  if (nodes.length === 0) return out;
  for (let i = 0; i < out.length; i++) {
    const s = S[i]!;
    let j = 0;
    while (j < nodes.length && nodes[j]!.S < s) j++;
    if (j === 0) out[i] = nodes[0]!.e;
    else if (j === nodes.length) out[i] = nodes[nodes.length - 1]!.e;
    else {
      const a = nodes[j - 1]!, b = nodes[j]!;
      const u = b.S === a.S ? 0 : (s - a.S) / (b.S - a.S);
      out[i] = a.e + u * (b.e - a.e);
    }
  }
  return out;
}

/**
 * The targets: id, label and time (editable), strip pixels and S, t, where the fit puts them
 * (X, Y, and lon/lat on a geographic map), a leave-one-out based error estimate, and the error
 * against the truth where the target has one.
 */
export class TargetsTable {
  readonly element: HTMLTableElement;
  private readonly body = el("tbody");
  private readonly caption = el("caption", {}, "Targets projected onto the map");
  private headRow = el("thead");
  private geographic: boolean | undefined;

  constructor(private readonly handlers: TargetsTableHandlers) {
    this.element = el("table", { id: "targets-table" }, this.caption, this.headRow, this.body);
  }

  /** The targets the rows were built for, and the cells that change with the fit. */
  private built: { targets: Project["targets"]; geo: boolean; line: Project["strip"]["line"] } | undefined;
  private cells: HTMLTableCellElement[][] = [];

  private header(geo: boolean): void {
    if (this.geographic === geo) return;
    this.geographic = geo;
    const cols = ["id", "label", "time", "col", "row", "S", "t", "X", "Y", ...(geo ? ["lon", "lat"] : []), "error estimate (km)", "true X", "true Y", "error vs truth (km)"];
    this.headRow.replaceWith((this.headRow = head(cols)));
  }

  /** Rows from the last good solution: a refused fit leaves the previous numbers standing. */
  render(solution: Solution | undefined, selected: ReadonlySet<string> = new Set()): void {
    if (!solution) return;
    const { project, targets, flags, truth, derived } = solution;
    const geo = geographic(project);
    this.header(geo);
    const km = derived.map.kmPerUnit;
    const estimate = errorEstimates(solution, TARGET_ROWS);
    const computed = (i: number): string[] => {
      const X = targets[2 * i]!, Y = targets[2 * i + 1]!;
      const tx = truth[2 * i]!, ty = truth[2 * i + 1]!;
      const lonlat = geo ? derived.map.fromPlanar(X, Y) : undefined;
      return [coord(X), coord(Y), ...(lonlat ? [degrees(lonlat[0]), degrees(lonlat[1])] : []), fixed(estimate[i]! * km, 2),
        fixed(Math.hypot(X - tx, Y - ty) * km, 2)];
    };
    if (this.built?.targets === project.targets && this.built.geo === geo && this.built.line === project.strip.line) {
      // Same targets, new fit (a drag): rewrite only the computed cells.
      this.cells.forEach((row, i) => {
        computed(i).forEach((v, j) => (row[j]!.textContent = v));
        row[0]!.parentElement!.title = flags[i] ? EXTRAPOLATED : "";
        row[0]!.parentElement!.setAttribute("aria-selected", String(selected.has(project.targets[i]!.id)));
      });
      return;
    }
    this.built = { targets: project.targets, geo, line: project.strip.line };
    this.cells = [];
    const n = project.targets.length;
    this.caption.textContent = n > TARGET_ROWS ? `Targets projected onto the map (the first ${TARGET_ROWS} of ${n})` : "Targets projected onto the map";
    this.body.replaceChildren(...project.targets.slice(0, TARGET_ROWS).map((p, i) => {
      const [S, t] = [derived.targetS[i]!, derived.targetT[i]!];
      const text = (name: string, value: string, max: string) => {
        const input = el("input", { type: "text", value, "aria-label": `${name} of target ${p.id}`, maxlength: max, size: name === "time" ? "10" : "12", class: `unbend-target-${name}` });
        input.addEventListener("click", (e) => e.stopPropagation());
        input.addEventListener("keydown", (e) => {
          e.stopPropagation();
          if (e.key === "Enter") input.blur();
        });
        return input;
      };
      const label = text("label", p.label ?? "", "200"), time = text("time", p.time ?? "", "64");
      const commit = () => this.handlers.onDescribe(p.id, label.value.trim(), time.value.trim());
      label.addEventListener("change", commit);
      time.addEventListener("change", commit);
      const values = computed(i);
      const computedCells = values.slice(0, -1).map((v) => el("td", {}, v));
      const truthCells = [el("td", {}, coord(truth[2 * i])), el("td", {}, coord(truth[2 * i + 1])), el("td", {}, values.at(-1)!)];
      const row = el("tr", { "data-id": p.id, "aria-selected": String(selected.has(p.id)) },
        el("td", {}, p.id), el("td", {}, label), el("td", {}, time),
        el("td", {}, fixed(p.strip[0], 1)), el("td", {}, fixed(p.strip[1], 1)), el("td", {}, coord(S)), el("td", {}, coord(t)),
        ...computedCells, ...truthCells);
      row.addEventListener("click", (e) => this.handlers.onSelect(p.id, e.shiftKey));
      if (flags[i]) row.title = EXTRAPOLATED;
      this.cells.push([...computedCells, truthCells[2]!]);
      return row;
    }));
  }
}
