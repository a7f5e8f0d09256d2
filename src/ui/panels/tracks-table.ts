/** The tracks table: one row per drift leg, with its error against the truth where that is known. */
import type { Leg, LegError, Tracks } from "../../tracks";
import { el } from "../dom";
import { legCells, legColumns, legKey } from "../tracks/leg-text";
import { head, KeyedRows, keepTextUnselected, setText } from "./table-rows";

/** One leg's row and its text cells. */
interface LegRow {
  readonly row: HTMLTableRowElement;
  readonly cells: readonly HTMLTableCellElement[];
}

/** What a leg's row shows. */
interface LegView {
  readonly leg: Leg;
  readonly texts: readonly string[];
  readonly selected: boolean;
}

/**
 * The legs of every track, in track order then leg order: floe, leg, both strips and times, dt,
 * dX, dY, distance, speed (km/day, cm/s), direction, 1-sigma, and where some leg has a truth, the
 * error of each against it. A click on a row, or Enter on it, selects the leg (its arrow is
 * marked on the map). Hidden while there is no leg.
 */
export class TracksTable {
  readonly element: HTMLTableElement;
  private readonly body = el("tbody");
  private readonly caption = el("caption", {}, "Drift legs");
  private headRow = el("thead");
  /** The columns as last drawn: the map's kind and whether the error columns are there. */
  private columns: string | undefined;
  private readonly rows: KeyedRows<LegView, LegRow>;

  constructor(private readonly onSelect: (key: string) => void) {
    this.element = el("table", { id: "tracks-table", hidden: "" }, this.caption, this.headRow, this.body);
    this.rows = new KeyedRows(
      this.body,
      ({ leg }) => legKey(leg),
      ({ leg, texts }) => this.makeRow(legKey(leg), texts.length),
      (r, { leg, texts, selected }) => {
        texts.forEach((text, j) => setText(r.cells[j]!, text));
        const title = leg.problem ?? "";
        if (r.row.title !== title) r.row.title = title;
        r.row.setAttribute("aria-selected", String(selected));
      },
    );
  }

  /** The legs of `tracks` (undefined: none), their errors against the truth, and the selected leg (by legKey). */
  render(tracks: Tracks | undefined, errors: ReadonlyMap<Leg, LegError>, selected: string | undefined): void {
    const legs = (tracks?.tracks ?? []).flatMap((t) => t.legs);
    this.element.hidden = legs.length === 0;
    const geographic = tracks?.geographic ?? false,
      truth = errors.size > 0;
    const columns = legColumns(geographic, truth);
    if (this.columns !== columns.join("\n")) {
      this.columns = columns.join("\n");
      this.headRow.replaceWith((this.headRow = head(columns)));
      this.rows.clear();
    }
    const floes = new Set(legs.map((l) => l.floe)).size;
    setText(
      this.caption,
      `Drift legs: ${legs.length} of ${floes} floe${floes === 1 ? "" : "s"}` +
        (truth ? `, ${errors.size} with the truth known` : "") +
        " (click a row, or Enter on it, to mark its arrow on the map)",
    );
    this.rows.sync(
      legs.map((leg) => ({
        leg,
        texts: legCells(leg, truth, errors.get(leg)),
        selected: legKey(leg) === selected,
      })),
    );
  }

  /** A row for the leg `key` with `n` text cells. */
  private makeRow(key: string, n: number): LegRow {
    const cells = Array.from({ length: n }, (_, j) => el("td", j === 0 ? { class: "unbend-id" } : {}));
    const row = el("tr", { tabindex: "0", "data-leg": key }, ...cells);
    row.addEventListener("click", () => this.onSelect(key));
    row.addEventListener("keydown", (e) => {
      if (e.target !== row || e.key !== "Enter" || e.ctrlKey || e.metaKey || e.altKey) return;
      e.preventDefault();
      e.stopPropagation();
      this.onSelect(key);
    });
    keepTextUnselected(row);
    return { row, cells };
  }

  /** The row of leg `key`, for tests and focus. */
  row(key: string): HTMLTableRowElement | undefined {
    return this.rows.get(key)?.row;
  }
}
