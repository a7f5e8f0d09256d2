import { compareModels, type ErrorSummary } from "../geometry";
import { el } from "./dom";
import { fixed } from "./format";
import type { Project } from "./project";

const km = (e: ErrorSummary | undefined, kmPerUnit: number) => (e ? `${fixed(e.rms * kmPerUnit, 2)} / ${fixed(e.max * kmPerUnit, 2)}` : "–");

/**
 * Every model on the project's controls, like the paper's Table 2: leave-one-out error over the
 * enabled controls and error on the targets with a known map position (RMS / max, km). A model
 * that refuses the controls says why instead of showing numbers.
 */
export class ComparisonPanel {
  readonly element: HTMLElement;
  private readonly body = el("tbody");

  constructor(private readonly kmPerUnit: number) {
    this.element = el(
      "section",
      { id: "comparison" },
      el("h2", {}, "Every model on these controls"),
      el(
        "table",
        { id: "comparison-table" },
        el("caption", {}, "RMS / max in km: left-one-out over the enabled controls, and on the targets with a measured map position"),
        el("thead", {}, el("tr", {}, ...["model", "leave-one-out", "targets", "notes"].map((h) => el("th", { scope: "col" }, h)))),
        this.body,
      ),
    );
  }

  render(project: Project): void {
    const known = project.targets.flatMap((p) => (p.measured ? [{ S: p.S, t: p.t, X: p.measured.X, Y: p.measured.Y }] : []));
    const rows = compareModels(project.controls, known).map((r) =>
      el(
        "tr",
        { "data-model": r.model },
        el("td", {}, r.model),
        el("td", {}, r.refused ? "refused" : km(r.leaveOneOut, this.kmPerUnit)),
        el("td", {}, r.refused ? "refused" : km(r.targets, this.kmPerUnit)),
        el("td", {}, r.refused ?? r.warnings.join(" ")),
      ),
    );
    this.body.replaceChildren(...rows);
  }
}
