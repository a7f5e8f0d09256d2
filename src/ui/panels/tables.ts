/** The controls and targets tables: coordinates, residuals, leave-one-out and error columns, editing. */
import type { MapCoord } from "../../crs";
import { interpolatedErrors, rangeErrorPerUnit } from "../../geometry";
import type { ControlPair, Project } from "../../state";
import type { Pixel } from "../../strip";
import { controlQuality, type Placed, type Solution } from "../fit/fitting";
import { coord, fixed } from "./format";
import { TARGET_ROWS } from "../limits";
import { planarUnitName } from "../setup/units";
import { el } from "../dom";
import { positionFields } from "./position";
import { editPosition } from "./position-edit";

export const head = (cols: readonly string[]) =>
  el("thead", {}, el("tr", {}, ...cols.map((h) => el("th", { scope: "col" }, h))));

const geographic = (p: Project) => p.map.kind === "geographic";
const degrees = (x: number | undefined) => fixed(x, 5);

/** Set a cell's text only when it changed, so a selection in an unchanged cell stays. */
export function setText(cell: HTMLElement, text: string): void {
  if (cell.textContent !== text) cell.textContent = text;
}

/**
 * Shift-click adds a row to the selection: it must not also select the page's text from the
 * last click to this one. Fields in the row keep their own Shift-click (selecting their text).
 */
export function keepTextUnselected(row: HTMLTableRowElement): void {
  row.addEventListener("mousedown", (e) => {
    if (e.shiftKey && !(e.target instanceof HTMLInputElement)) e.preventDefault();
  });
}

/** Enter on a focused row selects its point (Shift adds); Delete or Backspace removes it. Keys in its fields are theirs. */
function rowKeys(
  row: HTMLTableRowElement,
  id: string,
  h: { onSelect(id: string, additive: boolean): void; onDelete(id: string): void },
): void {
  row.addEventListener("keydown", (e) => {
    if (e.target !== row || e.ctrlKey || e.metaKey || e.altKey) return;
    if (e.key === "Enter") h.onSelect(id, e.shiftKey);
    else if (e.key === "Delete" || e.key === "Backspace") h.onDelete(id);
    else return;
    e.preventDefault();
    e.stopPropagation();
  });
}

/**
 * Table rows kept by key. sync() adds and removes rows only when the set of keys changes, and
 * updates the rest in place, so a redraw (a drag, the fit worker's answer) never replaces the
 * row or box that has the keyboard focus, nor splits a keypress across two elements.
 */
export class KeyedRows<T, R extends { readonly row: HTMLTableRowElement }> {
  private readonly rows = new Map<string, R>();

  constructor(
    private readonly body: HTMLTableSectionElement,
    private readonly keyOf: (item: T) => string,
    private readonly make: (item: T) => R,
    private readonly update: (r: R, item: T) => void,
  ) {}

  /** The rows for `items`, in their order. */
  sync(items: readonly T[]): void {
    const focused = document.activeElement;
    // A focused row that goes (deleted from the keyboard) hands the focus to the row taking its place.
    const focusedAt = Array.prototype.indexOf.call(this.body.children, focused);
    const seen = new Set<string>(),
      wanted: R[] = [];
    for (const item of items) {
      // Ids are unique in a valid project; a repeated one still gets a row of its own.
      let key = this.keyOf(item);
      while (seen.has(key)) key += "\u0000";
      seen.add(key);
      let r = this.rows.get(key);
      if (!r) this.rows.set(key, (r = this.make(item)));
      this.update(r, item);
      wanted.push(r);
    }
    for (const [key, r] of this.rows) {
      if (!seen.has(key)) {
        r.row.remove();
        this.rows.delete(key);
      }
    }
    // Order with as few moves as it takes: rows already in place stay where they are.
    let next = this.body.firstElementChild;
    for (const { row } of wanted) {
      if (row === next) next = row.nextElementSibling;
      else this.body.insertBefore(row, next);
    }
    // A moved row loses the focus; give it back.
    if (focused instanceof HTMLElement && focused !== document.activeElement && this.body.contains(focused))
      focused.focus();
    else if (focusedAt >= 0 && !focused?.isConnected) wanted[Math.min(focusedAt, wanted.length - 1)]?.row.focus();
  }

  /** Drop every row (the columns changed). */
  clear(): void {
    for (const r of this.rows.values()) r.row.remove();
    this.rows.clear();
  }

  get(key: string): R | undefined {
    return this.rows.get(key);
  }
}

/** What the controls table asks of the app. */
export interface ControlsTableHandlers {
  onSelect(id: string, additive: boolean): void;
  onEnable(id: string, enabled: boolean): void;
  /** A new name; returns why it cannot be used, or undefined when it was. */
  onRename(id: string, name: string): string | undefined;
  /** Delete on the row: remove the control (with the rest of the selection, when it is selected). */
  onDelete(id: string): void;
  /** A position typed in the row (checked already): move the control there, one step. */
  onPosition(id: string, strip: Pixel, map: MapCoord): void;
  /** Typed coordinates that cannot be used: say why. */
  onRefused(text: string): void;
}

/** The cells a control's typed position goes in: col, row, and the map's first two columns (X, Y, or lon, lat). */
const POSITION_CELLS = [1, 2, 5, 6] as const;

/** One control's row: its text cells (the id first), its enable box, and whether its name is being edited. */
interface ControlRow {
  readonly id: string;
  readonly row: HTMLTableRowElement;
  readonly cells: readonly HTMLTableCellElement[];
  readonly box: HTMLInputElement;
  renaming: boolean;
  /** Its position is being typed: its position cells are the fields'. */
  placing: boolean;
  /** The control as last drawn. */
  control: ControlPair | undefined;
}

/** What an end control's leave-one-out cell says on hover. */
const END_LOO =
  "an end control: left out, the path is extrapolated to it, so this overstates the error inside the strip";

/** The enabled controls at the least and the greatest S: their leave-one-out is an extrapolation. */
function endControls(project: Project, planar: ReadonlyMap<string, { S: number }>): Set<string> {
  const on = project.controls
    .filter((c) => c.enabled && planar.has(c.id))
    .map((c) => ({ id: c.id, S: planar.get(c.id)!.S }));
  if (on.length < 2) return new Set();
  const lo = Math.min(...on.map((c) => c.S)),
    hi = Math.max(...on.map((c) => c.S));
  return new Set(on.filter((c) => c.S === lo || c.S === hi).map((c) => c.id));
}

/**
 * The controls: strip pixels and S, t; map X, Y (and lon/lat on a geographic map); the fit's
 * residual and leave-one-out error in map units and, unless those are km, in km; an enable box. Clicking a row (or Enter
 * on it) selects the control and centres both panes on it; F2 or double-click renames it.
 */
export class ControlsTable {
  readonly element: HTMLTableElement;
  private readonly body = el("tbody");
  private headRow: HTMLTableSectionElement;
  private geographic: boolean | undefined;
  private readonly rows: KeyedRows<
    { c: ControlPair; texts: readonly string[]; selected: boolean; looCells: readonly number[]; atEnd: boolean },
    ControlRow
  >;

  constructor(private readonly handlers: ControlsTableHandlers) {
    this.headRow = el("thead");
    this.element = el(
      "table",
      { id: "controls-table" },
      el(
        "caption",
        {},
        "Controls (click a row, or Enter on it, to centre both panes on it; F2 renames; E types its position; Delete removes; * an end control, whose leave-one-out extrapolates)",
      ),
      this.headRow,
      this.body,
    );
    this.rows = new KeyedRows(
      this.body,
      ({ c }) => c.id,
      ({ c, texts }) => this.makeRow(c.id, texts.length),
      (r, { c, texts, selected, looCells, atEnd }) => {
        r.control = c;
        texts.forEach((text, j) => {
          if (!(j === 0 && r.renaming) && !(r.placing && (POSITION_CELLS as readonly number[]).includes(j)))
            setText(r.cells[j]!, text);
        });
        for (const j of looCells) {
          const cell = r.cells[j]!;
          if (cell.classList.contains("unbend-loo-end") !== atEnd) {
            cell.classList.toggle("unbend-loo-end", atEnd);
            cell.title = atEnd ? END_LOO : "";
          }
        }
        if (r.box.checked !== c.enabled) r.box.checked = c.enabled;
        r.row.setAttribute("aria-selected", String(selected));
      },
    );
  }

  /** The residuals' unit in the header, as last drawn, and whether a km column follows them. */
  private unit: string | undefined;
  private kmColumn = true;

  /** The columns changed: true when they did (the rows are then rebuilt); a new unit only relabels them. */
  private header(geo: boolean, unit: string, kmColumn: boolean): boolean {
    if (this.geographic === geo && this.unit === unit && this.kmColumn === kmColumn) return false;
    const rebuilt = this.geographic !== geo || this.kmColumn !== kmColumn;
    this.geographic = geo;
    this.unit = unit;
    this.kmColumn = kmColumn;
    const cols = [
      "id",
      "col",
      "row",
      "S",
      "t",
      ...(geo ? ["lon", "lat"] : []),
      "X",
      "Y",
      `residual (${unit})`,
      `leave-one-out (${unit})`,
      ...(kmColumn ? ["leave-one-out (km)"] : []),
      "enabled",
    ];
    this.headRow.replaceWith((this.headRow = head(cols)));
    return rebuilt;
  }

  /**
   * The project's controls: S, t and planar X, Y from `placed` (its frames, fitted or not), the
   * residual and leave-one-out from `solution`, this project's fit (none when it was refused).
   */
  render(
    project: Project,
    placed: Placed | undefined,
    solution: Solution | undefined,
    selected: ReadonlySet<string> = new Set(),
  ): void {
    const geo = geographic(project);
    const km = placed?.derived.map.kmPerUnit ?? NaN;
    const unit = placed ? planarUnitName(project.map, km) : (this.unit ?? "map units");
    // A map in km needs no second leave-one-out column in km; without frames the columns stay.
    const kmColumn = placed ? !(unit === "km" && Math.abs(km - 1) <= 1e-12) : this.kmColumn;
    if (this.header(geo, unit, kmColumn)) this.rows.clear();
    const quality = solution && solution.project.controls === project.controls ? controlQuality(solution) : new Map();
    const planar = new Map(placed?.derived.controls.map((c) => [c.id, c]));
    const ends = endControls(project, planar);
    this.rows.sync(
      project.controls.map((c) => {
        const q = quality.get(c.id),
          d = planar.get(c.id);
        const mapCells = geo
          ? [degrees(c.map[0]), degrees(c.map[1]), coord(d?.X), coord(d?.Y)]
          : [coord(c.map[0]), coord(c.map[1])];
        const texts = [
          c.id,
          fixed(c.strip[0], 1),
          fixed(c.strip[1], 1),
          coord(d?.S),
          coord(d?.t),
          ...mapCells,
          fixed(q?.residual, 3),
          fixed(q?.leaveOneOut, 3),
          ...(kmColumn ? [fixed(q ? q.leaveOneOut * km : undefined, 2)] : []),
        ];
        const loo = texts.length - (kmColumn ? 2 : 1);
        return {
          c,
          texts,
          selected: selected.has(c.id),
          looCells: kmColumn ? [loo, loo + 1] : [loo],
          atEnd: ends.has(c.id),
        };
      }),
    );
  }

  /** A row for control `id` with `n` text cells, then the enable box; its listeners name the control by id. */
  private makeRow(id: string, n: number): ControlRow {
    const box = el("input", { type: "checkbox", "aria-label": `use control ${id} in the fit` });
    box.addEventListener("click", (e) => e.stopPropagation());
    box.addEventListener("change", () => this.handlers.onEnable(id, box.checked));
    const cells = Array.from({ length: n }, (_, j) => el("td", j === 0 ? { class: "unbend-id" } : {}));
    const row = el(
      "tr",
      { tabindex: "0", "data-id": id, title: `centre both panes on ${id}` },
      ...cells,
      el("td", {}, box),
    );
    const r: ControlRow = { id, row, cells, box, renaming: false, placing: false, control: undefined };
    row.addEventListener("click", (e) => this.handlers.onSelect(id, e.shiftKey));
    keepTextUnselected(row);
    // A double click on a coordinate types the position, anywhere else the name.
    row.addEventListener("dblclick", (e) => {
      const at = POSITION_CELLS.findIndex((j) => e.target instanceof Node && cells[j]!.contains(e.target));
      if (at >= 0) this.place(r, at);
      else this.rename(r);
    });
    rowKeys(row, id, this.handlers);
    row.addEventListener("keydown", (e) => {
      if (e.target !== row || e.ctrlKey || e.metaKey || e.altKey) return;
      if (e.key === "F2") this.rename(r);
      else if (e.key.toLowerCase() === "e" && !e.shiftKey) this.place(r, 0);
      else return;
      e.preventDefault();
      e.stopPropagation();
    });
    return r;
  }

  /** Type the control's position in place, field `first` focused (see editPosition). */
  private place(r: ControlRow, first: number): void {
    const c = r.control;
    if (r.placing || r.renaming || !c) return;
    r.placing = true;
    editPosition({
      id: r.id,
      cells: POSITION_CELLS.map((j) => r.cells[j]!),
      fields: positionFields(this.geographic === true),
      values: [c.strip[0], c.strip[1], c.map[0], c.map[1]],
      first,
      apply: (strip, map) => this.handlers.onPosition(r.id, strip, map),
      refused: (text) => this.handlers.onRefused(text),
      done: (refocus) => {
        r.placing = false;
        if (refocus) r.row.focus();
      },
    });
  }

  /** Edit the control's name in place: Enter keeps it, Esc or leaving the field drops it. */
  private rename(r: ControlRow): void {
    const cell = r.cells[0]!;
    if (r.renaming) return;
    r.renaming = true;
    const input = el("input", {
      type: "text",
      value: r.id,
      "aria-label": `new name for control ${r.id}`,
      maxlength: "64",
      size: "8",
    });
    const problem = el("span", { class: "unbend-error", role: "alert" });
    cell.replaceChildren(input, problem);
    input.focus();
    input.select();
    let done = false;
    /** Keep or drop the new name; `refocus` when the keyboard was in the field (Enter, Esc, not a blur). */
    const finish = (keep: boolean, refocus: boolean) => {
      if (done) return;
      // Set first: a rename removes this row, and the field's blur then must not finish twice.
      done = true;
      const name = input.value.trim();
      if (keep) {
        const why = this.handlers.onRename(r.id, input.value);
        if (why) {
          done = false;
          problem.textContent = ` ${why}`;
          return;
        }
      }
      r.renaming = false;
      cell.textContent = r.id;
      // Renamed, the control's row is the new name's.
      if (refocus) (r.row.isConnected ? r.row : this.row(name))?.focus();
    };
    input.addEventListener("click", (e) => e.stopPropagation());
    input.addEventListener("keydown", (e) => {
      e.stopPropagation();
      if (e.key === "Enter") finish(true, true);
      else if (e.key === "Escape") finish(false, true);
    });
    input.addEventListener("blur", () => finish(false, false));
  }

  /** The row of control `id`, for focus after a selection from a pane. */
  row(id: string): HTMLTableRowElement | undefined {
    return this.rows.get(id)?.row;
  }
}

const EXTRAPOLATED = "extrapolated: outside the controls' S range";

/** What the targets table asks of the app. */
export interface TargetsTableHandlers {
  onSelect(id: string, additive: boolean): void;
  /** Delete on the row: remove the target (with the rest of the selection, when it is selected). */
  onDelete(id: string): void;
  onDescribe(id: string, label: string, time: string): void;
  /** A floe id typed for target `id` ("" clears it): why it cannot be, or undefined once it is given. */
  onFloe(id: string, floe: string): string | undefined;
}

/** Each target's error estimate (planar units) from the enabled controls' leave-one-out errors and the fit's range error (interpolatedErrors' rule). */
export function errorEstimates(solution: Solution, limit = Infinity): Float64Array {
  const quality = controlQuality(solution);
  const nodes = solution.derived.controls
    .filter((c) => c.enabled !== false)
    .map((c) => ({ S: c.S, e: quality.get(c.id)?.leaveOneOut ?? NaN }));
  return interpolatedErrors(nodes, solution.derived.targetS, limit, {
    t: solution.derived.targetT,
    perUnit: rangeErrorPerUnit(solution.diagnostics),
  });
}

/** One target's row: its text cells and its label, floe and time fields. */
interface TargetRow {
  readonly row: HTMLTableRowElement;
  readonly cells: readonly HTMLTableCellElement[];
  readonly label: HTMLInputElement;
  readonly floe: HTMLInputElement;
  readonly time: HTMLInputElement;
}

/** What a target's row shows: the target, its cells' text (id, col, row, S, t, X, Y, ..., error vs truth), and its state. */
interface TargetView {
  readonly p: Project["targets"][number];
  readonly texts: readonly string[];
  readonly extrapolated: boolean;
  readonly selected: boolean;
}

/** A field's value, unless the person is typing in it. */
function setValue(input: HTMLInputElement, value: string): void {
  if (input.value !== value && document.activeElement !== input) input.value = value;
}

/**
 * The targets: id, label, floe id and time (editable), strip pixels and S, t, where the fit puts them
 * (X, Y, and lon/lat on a geographic map), a leave-one-out based error estimate, and the error
 * against the truth where the target has one.
 */
export class TargetsTable {
  readonly element: HTMLTableElement;
  private readonly body = el("tbody");
  private readonly caption = el("caption", {}, "Targets projected onto the map");
  /** How the rows are used from the keyboard, after the caption's state. */
  private static readonly KEYS = " (Enter on a row selects it, Delete removes it)";
  private headRow = el("thead");
  private geographic: boolean | undefined;
  private readonly rows: KeyedRows<TargetView, TargetRow>;

  constructor(private readonly handlers: TargetsTableHandlers) {
    this.element = el("table", { id: "targets-table" }, this.caption, this.headRow, this.body);
    this.rows = new KeyedRows(
      this.body,
      ({ p }) => p.id,
      ({ p, texts }) => this.makeRow(p.id, texts.length),
      (r, { p, texts, extrapolated, selected }) => {
        texts.forEach((text, j) => setText(r.cells[j]!, text));
        setValue(r.label, p.label ?? "");
        setValue(r.floe, p.floe ?? "");
        r.floe.dataset["floe"] = p.floe ?? "";
        setValue(r.time, p.time ?? "");
        const title = extrapolated ? EXTRAPOLATED : "";
        if (r.row.title !== title) r.row.title = title;
        r.row.setAttribute("aria-selected", String(selected));
      },
    );
  }

  /** The columns changed: true when they did (the rows are then rebuilt). */
  private header(geo: boolean): boolean {
    if (this.geographic === geo) return false;
    this.geographic = geo;
    const cols = [
      "id",
      "label",
      "floe",
      "time",
      "col",
      "row",
      "S",
      "t",
      "X",
      "Y",
      ...(geo ? ["lon", "lat"] : []),
      "error estimate (km)",
      "true X",
      "true Y",
      "error vs truth (km)",
    ];
    this.headRow.replaceWith((this.headRow = head(cols)));
    return true;
  }

  /**
   * The project's targets: strip pixels, and S, t from `placed` (its frames); where `solution`
   * (this project's fit) places them, their map position, error estimate and error against the
   * truth. A refused fit places none: those cells stay empty rather than show another fit's.
   */
  render(
    project: Project,
    placed: Placed | undefined,
    solution: Solution | undefined,
    selected: ReadonlySet<string> = new Set(),
  ): void {
    const geo = geographic(project);
    if (this.header(geo)) this.rows.clear();
    const frames = placed?.project.targets === project.targets ? placed : undefined;
    const fitted = solution?.project.targets === project.targets ? solution : undefined;
    const km = frames?.derived.map.kmPerUnit ?? NaN;
    const estimate = fitted ? errorEstimates(fitted, TARGET_ROWS) : undefined;
    const n = project.targets.length;
    setText(
      this.caption,
      (fitted ? "Targets projected onto the map" : "Targets (not projected: the fit is refused)") +
        (n > TARGET_ROWS ? ` (the first ${TARGET_ROWS} of ${n})` : "") +
        TargetsTable.KEYS,
    );
    this.rows.sync(
      project.targets.slice(0, TARGET_ROWS).map((p, i): TargetView => {
        const X = fitted ? fitted.targets[2 * i]! : NaN,
          Y = fitted ? fitted.targets[2 * i + 1]! : NaN;
        const tx = frames ? frames.truth[2 * i]! : NaN,
          ty = frames ? frames.truth[2 * i + 1]! : NaN;
        const lonlat = geo && fitted ? fitted.derived.map.fromPlanar(X, Y) : undefined;
        const texts = [
          p.id,
          fixed(p.strip[0], 1),
          fixed(p.strip[1], 1),
          coord(frames?.derived.targetS[i]),
          coord(frames?.derived.targetT[i]),
          coord(X),
          coord(Y),
          ...(geo ? [degrees(lonlat?.[0]), degrees(lonlat?.[1])] : []),
          fixed(estimate ? estimate[i]! * km : NaN, 2),
          coord(tx),
          coord(ty),
          fixed(Math.hypot(X - tx, Y - ty) * km, 2),
        ];
        return { p, texts, extrapolated: Boolean(fitted?.flags[i]), selected: selected.has(p.id) };
      }),
    );
  }

  /** A row for target `id`: its id, the label, floe and time fields, then `n - 1` more text cells. */
  private makeRow(id: string, n: number): TargetRow {
    const text = (name: string, max: string) => {
      const input = el("input", {
        type: "text",
        value: "",
        "aria-label": `${name} of target ${id}`,
        maxlength: max,
        size: name === "time" ? "10" : name === "floe" ? "6" : "12",
        class: `unbend-target-${name}`,
      });
      input.addEventListener("click", (e) => e.stopPropagation());
      input.addEventListener("keydown", (e) => {
        e.stopPropagation();
        if (e.key === "Enter") input.blur();
      });
      return input;
    };
    const label = text("label", "200"),
      floe = text("floe", "64"),
      time = text("time", "64");
    const commit = () => this.handlers.onDescribe(id, label.value.trim(), time.value.trim());
    label.addEventListener("change", commit);
    time.addEventListener("change", commit);
    floe.addEventListener("change", () => {
      // Refused: the field shows the floe the target has (the next render puts it back).
      if (this.handlers.onFloe(id, floe.value.trim()) !== undefined) floe.value = floe.dataset["floe"] ?? "";
    });
    const cells = Array.from({ length: n }, () => el("td"));
    const row = el(
      "tr",
      { tabindex: "0", "data-id": id },
      cells[0]!,
      el("td", {}, label),
      el("td", {}, floe),
      el("td", {}, time),
      ...cells.slice(1),
    );
    row.addEventListener("click", (e) => this.handlers.onSelect(id, e.shiftKey));
    rowKeys(row, id, this.handlers);
    keepTextUnselected(row);
    return { row, cells, label, floe, time };
  }
}
