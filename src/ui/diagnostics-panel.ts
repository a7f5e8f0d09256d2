import { el } from "./dom";
import type { Outcome } from "./fitting";
import { fixed } from "./format";

/**
 * What the fit says about itself: the model's warnings as sentences, its k and conditioning;
 * or, when the model refused the controls, its message (the drawing keeps the last good fit).
 */
export class DiagnosticsPanel {
  readonly element: HTMLElement;
  private readonly list = el("ul");
  private readonly status = el("p", { id: "fit-status" });
  private readonly notice = el("p", { id: "notice" });

  constructor() {
    this.element = el("section", { id: "diagnostics", "aria-live": "polite" }, el("h2", {}, "Diagnostics"), this.status, this.list, this.notice);
  }

  /** A line about the project rather than the fit (e.g. a saved project that could not be used). */
  setNotice(text: string): void {
    this.notice.textContent = text;
  }

  render(outcome: Outcome): void {
    if (!outcome.ok) {
      this.status.textContent = "The fit was refused; the panes and tables show the last good fit.";
      this.list.replaceChildren(el("li", { role: "alert", class: "unbend-error" }, outcome.message));
      return;
    }
    const d = outcome.solution.fit.diagnostics;
    this.status.textContent = `Model ${d.model}: k = ${fixed(d.k, 4)}, condition ${d.condition.toPrecision(3)}.`;
    const warnings = d.warnings.length > 0 ? d.warnings : ["No warnings."];
    const items = warnings.map((w) => el("li", {}, w));
    const worst = outcome.solution.envelope.circles.reduce<{ id: string; e: number } | undefined>(
      (w, c) => (w === undefined || Math.abs(c.tangencyError) > Math.abs(w.e) ? { id: c.id, e: c.tangencyError } : w), undefined);
    if (worst) {
      items.push(el("li", { id: "tangency" }, `Envelope of circles: the flight path is tangent to every control's circle within ${Math.abs(worst.e).toPrecision(2)} map units (worst: ${worst.id}).`));
    }
    this.list.replaceChildren(...items);
  }
}
