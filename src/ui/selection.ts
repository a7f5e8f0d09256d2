/** The controls and targets selected, by id: what the panes and tables mark, Delete removes and the session keeps. */
import type L from "leaflet";
import type { Project } from "../state";
import type { StripPane } from "./panes/strip-pane";

/** A click on the strip within this many screen pixels of a target selects it. */
const PICK_RADIUS_PX = 8;

/** The selection, drawn again (`redraw`) when a click or a key changes it. */
export class Selection {
  /** The ids selected: replaced by a new choice; a deletion (deleteIds) and a rename change it in place. */
  ids = new Set<string>();

  constructor(private readonly redraw: () => void) {}

  /** A point or a row clicked: it alone, or (`additive`) added to the selection or taken out of it. */
  choose(id: string, additive: boolean): void {
    if (additive) {
      if (!this.ids.delete(id)) this.ids.add(id);
    } else this.ids = new Set([id]);
    this.redraw();
  }

  /** These alone, not drawn yet: the caller draws. */
  set(ids: Iterable<string>): void {
    this.ids = new Set(ids);
  }

  /** Nothing selected, drawn so; false when nothing was. */
  clear(): boolean {
    if (!this.ids.size) return false;
    this.ids = new Set();
    this.redraw();
    return true;
  }

  /** In select mode a click on the strip selects the nearest target within reach, or clears the selection. */
  pickOnStrip(strip: StripPane, at: L.LatLng, targets: Project["targets"]): void {
    const best = strip.targetNear(at, targets, PICK_RADIUS_PX);
    if (best) this.choose(best, false);
    else this.clear();
  }

  /** A control renamed: still selected, under its new name (before the redraw the rename brings). */
  renamed(from: string, to: string): void {
    if (this.ids.delete(from)) this.ids.add(to);
  }

  /** What Delete on a table's row removes: the selection when the row is in it, else the row's point alone. */
  forRow(id: string): string[] {
    return this.ids.has(id) ? [...this.ids] : [id];
  }
}
