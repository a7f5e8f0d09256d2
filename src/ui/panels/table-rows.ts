/** What the tables share: a header row, cells and rows kept by key, a row's keys. */
import type { Project } from "../../state";
import { el } from "../dom";
import { fixed } from "./format";

export const head = (cols: readonly string[]) =>
  el("thead", {}, el("tr", {}, ...cols.map((h) => el("th", { scope: "col" }, h))));

/** The map is in degrees: its coordinates show five decimals. */
export const geographic = (p: Project) => p.map.kind === "geographic";
export const degrees = (x: number | undefined) => fixed(x, 5);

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
export function rowKeys(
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
