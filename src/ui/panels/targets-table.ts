/** The targets table: each target placed on the map, its error estimate and its error against the truth; label, floe and time. */
import { interpolatedErrors, rangeErrorPerUnit } from "../../geometry";
import type { Project } from "../../state";
import { controlQuality, type Placed, type Solution } from "../fit/fitting";
import { coord, fixed } from "./format";
import { TARGET_ROWS } from "../limits";
import { el } from "../dom";
import { degrees, geographic, head, KeyedRows, keepTextUnselected, rowKeys, setText } from "./table-rows";

const EXTRAPOLATED = "extrapolated: outside the controls' S range";
/** The time fields' width in characters: this at least (a date), and the longest time's, up to the most. */
const TIME_CHARS = 10;
/** A time with milliseconds and a UTC offset ("2024-04-16T10:21:52.832-08:00") and a character to spare. */
const TIME_CHARS_MOST = 30;

/** What the targets table asks of the app. */
export interface TargetsTableHandlers {
  onSelect(id: string, additive: boolean): void;
  /** Delete on the row: remove the target (with the rest of the selection, when it is selected). */
  onDelete(id: string): void;
  /** A label and time typed for target `id`: why the time cannot be (nothing changed), or undefined once they are given. */
  onDescribe(id: string, label: string, time: string): string | undefined;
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
  /** Beside the time field: the form a time is wanted in, while the field holds a refused one. */
  readonly timeProblem: HTMLSpanElement;
}

/** What the time field says beside a refused time, and its example (the status line says why in full). */
const TIME_WANTED = "ISO 8601 with a zone, e.g.",
  TIME_EXAMPLE = "2024-04-16T10:23Z";

/** Problem messages get ids of their own (aria-describedby); target ids may hold any character. */
let problemIds = 0;

/** What a target's row shows: the target, its cells' text (id, X, Y, ..., error vs truth, fields left out), and its state. */
interface TargetView {
  readonly p: Project["targets"][number];
  readonly texts: readonly string[];
  readonly extrapolated: boolean;
  readonly selected: boolean;
}

/** A field's value, unless the person is typing in it or it holds what they typed and was refused. */
function setValue(input: HTMLInputElement, value: string): void {
  if (input.value !== value && document.activeElement !== input && !input.hasAttribute("aria-invalid"))
    input.value = value;
}

/** Mark a field as holding a refused value (`why`), its problem beside it; or as good (undefined). */
function markRefused(input: HTMLInputElement, problem: HTMLElement, why: string | undefined): void {
  if (why) input.setAttribute("aria-invalid", "true");
  else input.removeAttribute("aria-invalid");
  if (why) problem.replaceChildren(`${TIME_WANTED} `, el("span", { class: "unbend-time-example" }, TIME_EXAMPLE));
  else problem.replaceChildren();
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
  /** How many text cells come before the label, floe and time fields (id, X, Y, lon and lat, error estimate). */
  private lead = 0;
  /** The time fields' width in characters: every one the same, as wide as the longest time needs. */
  private timeChars = TIME_CHARS;
  private readonly rows: KeyedRows<TargetView, TargetRow>;

  constructor(private readonly handlers: TargetsTableHandlers) {
    this.element = el("table", { id: "targets-table" }, this.caption, this.headRow, this.body);
    this.rows = new KeyedRows(
      this.body,
      ({ p }) => p.id,
      ({ p, texts }) => this.makeRow(p.id, texts.length, this.lead),
      (r, { p, texts, extrapolated, selected }) => {
        texts.forEach((text, j) => setText(r.cells[j]!, text));
        setValue(r.label, p.label ?? "");
        setValue(r.floe, p.floe ?? "");
        r.floe.dataset["floe"] = p.floe ?? "";
        setValue(r.time, p.time ?? "");
        r.time.dataset["time"] = p.time ?? "";
        if (r.time.size !== this.timeChars) r.time.size = this.timeChars;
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
    // Where the fit puts a target first, then what the person types, then where it is on the strip:
    // the id, map position and error estimate are in sight whatever the width (e2e/layout.spec.ts).
    const cols = [
      "id",
      "X",
      "Y",
      ...(geo ? ["lon", "lat"] : []),
      "error estimate (km)",
      "label",
      "floe",
      "time",
      "col",
      "row",
      "S",
      "t",
      "true X",
      "true Y",
      "error vs truth (km)",
    ];
    this.lead = cols.indexOf("label");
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
    const shown = project.targets.slice(0, TARGET_ROWS);
    const longest = shown.reduce((most, p) => Math.max(most, p.time?.length ?? 0), 0);
    this.timeChars = Math.min(TIME_CHARS_MOST, Math.max(TIME_CHARS, longest + 1));
    setText(
      this.caption,
      (fitted ? "Targets projected onto the map" : "Targets (not projected: the fit is refused)") +
        (n > TARGET_ROWS ? ` (the first ${TARGET_ROWS} of ${n})` : "") +
        TargetsTable.KEYS,
    );
    this.rows.sync(
      shown.map((p, i): TargetView => {
        const X = fitted ? fitted.targets[2 * i]! : NaN,
          Y = fitted ? fitted.targets[2 * i + 1]! : NaN;
        const tx = frames ? frames.truth[2 * i]! : NaN,
          ty = frames ? frames.truth[2 * i + 1]! : NaN;
        const lonlat = geo && fitted ? fitted.derived.map.fromPlanar(X, Y) : undefined;
        const texts = [
          p.id,
          coord(X),
          coord(Y),
          ...(geo ? [degrees(lonlat?.[0]), degrees(lonlat?.[1])] : []),
          fixed(estimate ? estimate[i]! * km : NaN, 2),
          fixed(p.strip[0], 1),
          fixed(p.strip[1], 1),
          coord(frames?.derived.targetS[i]),
          coord(frames?.derived.targetT[i]),
          coord(tx),
          coord(ty),
          fixed(Math.hypot(X - tx, Y - ty) * km, 2),
        ];
        return { p, texts, extrapolated: Boolean(fitted?.flags[i]), selected: selected.has(p.id) };
      }),
    );
  }

  /** A row for target `id`: `lead` text cells (its id first), the label, floe and time fields, then the rest of `n` text cells. */
  private makeRow(id: string, n: number, lead: number): TargetRow {
    const text = (name: string, max: string) => {
      const input = el("input", {
        type: "text",
        value: "",
        "aria-label": `${name} of target ${id}`,
        maxlength: max,
        size: name === "time" ? String(TIME_CHARS) : name === "floe" ? "6" : "12",
        // Not unbend-target-label: that is the map's and strip's label marker, its grey and pointer-events: none with it.
        class: `unbend-target-${name}-field`,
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
    const timeProblem = el("span", {
      class: "unbend-error unbend-time-problem",
      id: `unbend-time-problem-${++problemIds}`,
    });
    time.setAttribute("aria-describedby", timeProblem.id);
    // A refused time stays in its field, marked, to be put right; the label goes with the time the target has.
    const heldTime = () => (time.hasAttribute("aria-invalid") ? (time.dataset["time"] ?? "") : time.value.trim());
    label.addEventListener("change", () => this.handlers.onDescribe(id, label.value.trim(), heldTime()));
    time.addEventListener("change", () =>
      markRefused(time, timeProblem, this.handlers.onDescribe(id, label.value.trim(), time.value.trim())),
    );
    // Esc in a refused time puts the target's own back.
    time.addEventListener("keydown", (e) => {
      if (e.key !== "Escape" || !time.hasAttribute("aria-invalid")) return;
      markRefused(time, timeProblem, undefined);
      time.value = time.dataset["time"] ?? "";
    });
    floe.addEventListener("change", () => {
      // Refused: the field shows the floe the target has (the next render puts it back).
      if (this.handlers.onFloe(id, floe.value.trim()) !== undefined) floe.value = floe.dataset["floe"] ?? "";
    });
    const cells = Array.from({ length: n }, () => el("td"));
    const row = el(
      "tr",
      { tabindex: "0", "data-id": id },
      ...cells.slice(0, lead),
      el("td", {}, label),
      el("td", {}, floe),
      el("td", {}, time, timeProblem),
      ...cells.slice(lead),
    );
    row.addEventListener("click", (e) => this.handlers.onSelect(id, e.shiftKey));
    rowKeys(row, id, this.handlers);
    keepTextUnselected(row);
    return { row, cells, label, floe, time, timeProblem };
  }
}
