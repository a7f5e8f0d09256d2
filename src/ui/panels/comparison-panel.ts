/** Every model on the project's controls side by side, as the paper's Table 2 (in a worker). */
import {
  MODELS,
  type Control,
  type ErrorSummary,
  type FlightpathOptions,
  type KnownPoint,
  type ModelReport,
} from "../../geometry";
import type { CompareRequest } from "../fit/compare-worker";
import { LatestWorker } from "../fit/latest-worker";
import { el } from "../dom";
import { loadFailure } from "../lazy";
import { fixed } from "./format";
import type { Solution } from "../fit/fitting";

const km = (e: ErrorSummary | undefined, kmPerUnit: number) =>
  e ? `${fixed(e.rms * kmPerUnit, 2)} / ${fixed(e.max * kmPerUnit, 2)}` : "–";

/**
 * The comparison on this thread, where no worker starts: its code fetched then (it is the
 * worker's otherwise); should that fail, every row says why.
 */
async function compareHere(request: CompareRequest): Promise<readonly ModelReport[]> {
  try {
    return await (await import("../fit/compare-all")).compareAll(request);
  } catch (e) {
    const refused = loadFailure("comparison", e);
    return Object.keys(MODELS).map((model) => ({ model, refused, warnings: [], condition: NaN }));
  }
}

/**
 * Every model on the project's controls, like the paper's Table 2: leave-one-out error over the
 * enabled controls and error on the targets with a known map position (RMS / max, km). A model
 * that refuses the controls says why instead of showing numbers.
 */
export class ComparisonPanel {
  readonly element: HTMLElement;
  private readonly body = el("tbody");
  private readonly state = el("p", { id: "comparison-state" });
  private readonly worker = new LatestWorker<CompareRequest, readonly ModelReport[]>(
    () => new Worker(new URL("../fit/compare-worker.ts", import.meta.url), { type: "module" }),
    (request) => compareHere(request),
    (reports) => this.show(reports),
  );
  private kmPerUnit = 1;

  constructor() {
    this.element = el(
      "section",
      { id: "comparison" },
      el("h2", {}, "Every model on these controls"),
      this.state,
      el(
        "table",
        { id: "comparison-table" },
        el(
          "caption",
          {},
          "RMS / max in km: left-one-out over the enabled controls, and on the targets with a measured map position",
        ),
        el(
          "thead",
          {},
          el("tr", {}, ...["model", "leave-one-out", "targets", "notes"].map((h) => el("th", { scope: "col" }, h))),
        ),
        this.body,
      ),
    );
  }

  /**
   * Every model on the solution's controls and its targets with a truth, each fitted with
   * `options` (the project's k and crab; the full flightpath fit's choices, so its row is the fit shown).
   */
  render(solution: Solution, options: FlightpathOptions = {}): void {
    const { derived, truth } = solution;
    const known =
      derived.controls.length === 0
        ? []
        : Array.from(derived.targetS, (S, i) => ({
            S,
            t: derived.targetT[i]!,
            X: truth[2 * i]!,
            Y: truth[2 * i + 1]!,
          })).filter((p) => Number.isFinite(p.X));
    this.kmPerUnit = derived.map.kmPerUnit;
    this.request(derived.controls, known, options);
  }

  /** End the comparison's worker for good (the app is destroyed). */
  stop(): void {
    this.worker.stop();
  }

  /** Ask the worker for the comparison; only the latest answer is shown. */
  private request(controls: readonly Control[], known: readonly KnownPoint[], options: FlightpathOptions): void {
    this.state.textContent = "Refitting every model…";
    this.element.setAttribute("aria-busy", "true");
    this.worker.ask({ controls, known, options });
  }

  private show(reports: readonly ModelReport[]): void {
    this.state.textContent = "";
    this.element.removeAttribute("aria-busy");
    this.rows(reports);
  }

  private rows(reports: readonly ModelReport[]): void {
    const kmPerUnit = this.kmPerUnit;
    const rows = reports.map((r) =>
      el(
        "tr",
        { "data-model": r.model },
        el("td", {}, r.model),
        el("td", {}, r.refused ? "refused" : km(r.leaveOneOut, kmPerUnit)),
        el("td", {}, r.refused ? "refused" : km(r.targets, kmPerUnit)),
        el("td", {}, r.refused ?? r.warnings.join(" ")),
      ),
    );
    this.body.replaceChildren(...rows);
  }
}
