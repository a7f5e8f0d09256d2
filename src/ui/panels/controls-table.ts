/** The controls table: coordinates, residuals and leave-one-out per control; enable, rename, a typed position, delete. */
import type { MapCoord } from "../../crs";
import type { ControlPair, Project } from "../../state";
import type { Pixel } from "../../strip";
import { controlQuality, type Placed, type Solution } from "../fit/fitting";
import { coord, fixed } from "./format";
import { planarUnitName } from "../setup/units";
import { el } from "../dom";
import { positionFields } from "./position";
import { editPosition } from "./position-edit";
import { degrees, geographic, head, KeyedRows, keepTextUnselected, rowKeys, setText } from "./table-rows";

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
