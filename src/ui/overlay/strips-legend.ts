/** The strips' legend beside the layers' switches: each strip's colour and name, and a box to show or hide it on the map. Text through textContent only. */
import { el } from "../dom";

/** One strip in the legend. */
export interface LegendItem {
  readonly id: string;
  readonly name: string;
  readonly colour: string;
  /** The strip the strip pane shows. */
  readonly current: boolean;
  readonly shown: boolean;
  /** Why it is not drawn (its fit refused), if it is not. */
  readonly problem?: string;
}

/**
 * The legend: "Strips on the map:" then, for each strip in the project's order, a box, a swatch
 * of its colour and its name ("(current)" after the current one's). Shown with two strips or more
 * (one strip's switch is the rectified strip's). Rebuilt only when what it shows changes, the
 * focus kept on the box it was on.
 */
export class StripsLegend {
  readonly element = el("span", { class: "unbend-strips-legend", role: "group", "aria-label": "strips on the map" });
  private shown = "";

  constructor(private readonly onToggle: (id: string, shown: boolean) => void) {
    this.element.hidden = true;
  }

  render(items: readonly LegendItem[]): void {
    this.element.hidden = items.length < 2;
    const key = JSON.stringify(items.map((i) => [i.id, i.name, i.colour, i.current, i.shown, i.problem ?? ""]));
    if (key === this.shown) return;
    this.shown = key;
    const focused = document.activeElement,
      refocus =
        focused instanceof HTMLInputElement && this.element.contains(focused) ? focused.dataset.strip : undefined;
    this.element.replaceChildren(el("span", {}, "Strips on the map:"), ...items.map((i) => this.row(i)));
    if (refocus !== undefined)
      [...this.element.querySelectorAll("input")].find((b) => b.dataset.strip === refocus)?.focus();
  }

  private row(i: LegendItem): HTMLElement {
    const box = el("input", { type: "checkbox" });
    box.dataset.strip = i.id;
    box.checked = i.shown;
    box.addEventListener("change", () => this.onToggle(i.id, box.checked));
    const swatch = el("span", { class: "unbend-strip-swatch", "aria-hidden": "true" });
    // A palette colour, through the CSSOM.
    swatch.style.backgroundColor = i.colour;
    const label = el("label", {}, box, swatch, i.name, i.current ? " (current)" : "");
    if (i.current) label.classList.add("unbend-strip-current");
    if (i.problem !== undefined) {
      label.append(" (no fit)");
      label.title = `Not drawn: ${i.problem}`;
    }
    return label;
  }
}
