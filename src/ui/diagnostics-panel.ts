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

  constructor() {
    this.element = el("section", { id: "diagnostics", "aria-live": "polite" }, el("h2", {}, "Diagnostics"), this.status, this.list);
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
    this.list.replaceChildren(...warnings.map((w) => el("li", {}, w)));
  }
}
