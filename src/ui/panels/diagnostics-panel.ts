/** The diagnostics panel: the model's warnings, k and crab with their uncertainty, conditioning. */
import { el } from "../dom";
import { roundingFloor, type Outcome, type Solution } from "../fit/fitting";
import { crabUnused, givenOptions, sig, withSd, type FlightpathDetails } from "../../geometry";
import { adviceFor, cautionsIn } from "./advice";
import { planarUnitName, withUnit } from "../setup/units";
import { figures } from "../numbers";
import type { Project } from "../../state";

/**
 * A notice that holds while the project is as it says (a new project's advice, while it is
 * empty): its text for the project as it is, or undefined once it no longer holds.
 */
export type PassingNote = (p: Project) => string | undefined;

/**
 * What the fit says about itself: the model's warnings as sentences, its k and conditioning;
 * or, when the model refused the controls, its message (the map keeps the last good path, marked, for reference).
 */
export class DiagnosticsPanel {
  readonly element: HTMLElement;
  private readonly list = el("ul");
  private readonly status = el("p", { id: "fit-status" });
  private readonly notice = el("p", { id: "notice" });
  /** The notice shown, while it follows the project. */
  private passing: PassingNote | undefined;

  constructor() {
    this.element = el(
      "section",
      { id: "diagnostics" },
      el("h2", {}, "Diagnostics"),
      this.status,
      this.list,
      this.notice,
    );
  }

  /**
   * A line about the project rather than the fit (e.g. a saved project that could not be used);
   * a PassingNote is said for `p` and follows the project (follow) until it no longer holds.
   */
  setNotice(text: string | PassingNote, p?: Project): void {
    this.passing = typeof text === "function" ? text : undefined;
    this.notice.textContent = typeof text === "function" ? "" : text;
    if (p) this.follow(p);
  }

  /** The notice for the project as it is now: a passing one that no longer holds goes, for good (an undo does not bring it back). */
  follow(p: Project): void {
    if (!this.passing) return;
    const text = this.passing(p);
    if (text === undefined) this.passing = undefined;
    if (this.notice.textContent !== (text ?? "")) this.notice.textContent = text ?? "";
  }

  /** What `outcome` says; `reference`, a refused fit's last good one, drawn dashed on the map. */
  render(outcome: Outcome, reference?: Solution): void {
    if (!outcome.ok) {
      this.status.removeAttribute("aria-busy");
      this.status.textContent =
        "The fit was refused, so no target is placed on the map and the tables show no fitted figures." +
        (reference
          ? ` The dotted grey line on the map is the last fit that worked (${reference.project.model}), for reference only.`
          : "");
      // The geometry's message says what is wrong; the page adds what to do here, where it has a tool for it.
      const advice = refusalAdvice(outcome.message, outcome.placed?.project);
      // Followed by advice, the message ends as a sentence.
      const message = advice && !/[.!?]$/.test(outcome.message) ? `${outcome.message}.` : outcome.message;
      const text = advice ? `${message} ${advice}` : message;
      // Announced once: every redraw (a drag, the worker's answer) keeps the same alert while its message stands.
      const shown = this.list.firstElementChild;
      if (!(shown?.getAttribute("role") === "alert" && shown.textContent === text))
        this.list.replaceChildren(
          el(
            "li",
            { role: "alert", class: "unbend-error" },
            message,
            ...(advice ? [el("span", { class: "unbend-advice" }, ` ${advice}`)] : []),
          ),
        );
      return;
    }
    const d = outcome.solution.diagnostics;
    if (!outcome.solution.checked) this.status.setAttribute("aria-busy", "true");
    else this.status.removeAttribute("aria-busy");
    const said = d.model === "flightpath" ? describeEstimates(d.details) : "";
    const condition = sig(d.condition, 3);
    this.status.textContent = said
      ? `Model ${d.model}, condition ${condition}. ${said}`
      : `Model ${d.model}: k = ${sig(d.k, 4)}, condition ${condition}.`;
    const cautions = cautionsIn(d);
    const unit = planarUnitName(outcome.solution.project.map, outcome.solution.derived.map.kmPerUnit);
    // The warnings, then the page's own cautions (residuals zero by construction), which no warning says.
    const sentences = [...d.warnings, ...cautions.filter((c) => !d.warnings.includes(c.text)).map((c) => c.text)];
    const items = sentences.map((w) => {
      const c = cautions.find((x) => x.text === w);
      // The geometry says "map units"; the page names them.
      const named = w.replace(/(\d[\d.,]*(?:e[+-]?\d+)?) map units/g, (_, n: string) => withUnit(n, unit));
      return el(
        "li",
        { class: "unbend-warning" },
        `${named[0]?.toUpperCase() ?? ""}${named.slice(1)}${/[.!?]$/.test(named) ? "" : "."}`,
        ...(c ? [el("span", { class: "unbend-advice" }, ` ${adviceFor(c)}`)] : []),
      );
    });
    // A crab from the log under a model without one: said, not silently dropped.
    const unused = crabUnused(d.model, givenOptions(outcome.solution.project));
    if (unused)
      items.push(
        el("li", { class: "unbend-warning", id: "crab-unused" }, `${unused[0]!.toUpperCase()}${unused.slice(1)}.`),
      );
    if (items.length === 0) items.push(el("li", {}, "No warnings."));
    // What the method is, not what this fit found: after the warnings, set apart.
    for (const note of d.notes ?? []) items.push(el("li", { class: "unbend-note" }, note));
    const tangency = tangencySentence(outcome.solution);
    if (tangency) items.push(el("li", { id: "tangency" }, tangency));
    this.list.replaceChildren(...items);
  }
}

/** The geometry's refusal for too few controls, for any model: "need at least 2 enabled controls, got 0", "affine: needs at least 3 enabled controls for its 6 parameters, got 1". */
const TOO_FEW = /\bneeds? at least (\d+) enabled controls\b[^:]*?, got (\d+)/;

/**
 * What to do on this page about a refused fit, where the page has a tool for it: too few enabled
 * controls, placed with Control pair (or ticked back in the controls table, where `project` has
 * controls left out). Undefined for other refusals, whose message says what to change.
 */
export function refusalAdvice(message: string, project: Project | undefined): string | undefined {
  const m = TOO_FEW.exec(message);
  if (!m) return undefined;
  const need = Number(m[1]),
    got = Number(m[2]);
  const missing = need - got;
  if (!(missing > 0)) return undefined;
  const pairs =
    got === 0 ? `${need} control pairs` : missing === 1 ? "one more control pair" : `${missing} more control pairs`;
  const off = project?.controls.some((c) => c.enabled === false)
    ? ` Or tick "enabled" in the controls table for a control left out.`
    : "";
  return `On this page: place ${pairs} with Control pair (P): click a point on the strip, then the same point on the map.${off}`;
}

/**
 * How closely the fitted path touches every control's circle (the envelope of circles), in the
 * geometry's own unit: the planar map's, or the projected CRS's ("m") on a geographic map.
 * Under the controls' rounding floor (roundingFloor) it is tangent to rounding. Undefined when there are no circles.
 */
export function tangencySentence(solution: Solution): string | undefined {
  const worst = solution.envelope.circles.reduce<{ id: string; e: number } | undefined>(
    (w, c) => (w === undefined || Math.abs(c.tangencyError) > Math.abs(w.e) ? { id: c.id, e: c.tangencyError } : w),
    undefined,
  );
  if (!worst) return undefined;
  const unit = planarUnitName(solution.project.map, solution.derived.map.kmPerUnit);
  const error = withUnit(figures(Math.abs(worst.e)), unit);
  return Math.abs(worst.e) <= roundingFloor(solution)
    ? `Envelope of circles: the flight path is tangent to every control's circle to rounding (worst: ${worst.id}, ${error}).`
    : `Envelope of circles: the flight path is tangent to every control's circle within ${error} (worst: ${worst.id}).`;
}

/** The parts of a flightpath fit's details that describeEstimates reads, any of them missing. */
type Estimates = { readonly [K in "k" | "crab" | "wind" | "path"]?: Partial<FlightpathDetails[K]> };
const num = (v: number | undefined): number | undefined => (v !== undefined && Number.isFinite(v) ? v : undefined);

/** k and the crab angle with their uncertainty and where they came from, and the path model, in words. */
export function describeEstimates(details: Estimates): string {
  const parts: string[] = [];
  const { k, crab } = details;
  const how = (e: { readonly source?: string } | undefined) =>
    e?.source === "estimated" ? "estimated" : e?.source === "given" ? "as given" : "assumed";
  const kv = num(k?.value),
    ksd = num(k?.sd);
  // Each to its uncertainty's two figures: "3° ± 63°", not "3.24° ± 63°".
  if (kv !== undefined) parts.push(`k ${how(k)}: ${withSd(kv, ksd)}`);
  const cd = num(crab?.degrees),
    csd = num(crab?.sdDegrees);
  if (cd !== undefined)
    parts.push(`crab ${how(crab)}: ${csd !== undefined ? withSd(cd, csd, "°") : `${cd.toFixed(2)}°`}`);
  const wind = details.wind;
  if (wind?.crabDegrees?.length === 2) {
    const [a, b] = wind.crabDegrees.map(num);
    if (a !== undefined && b !== undefined)
      parts.push(`the crab follows a steady wind (${a.toFixed(2)}° to ${b.toFixed(2)}° along the strip)`);
  }
  if (details.path === "arc") parts.push("path: heading spline along the distance flown");
  else if (details.path === "spline") parts.push("path: smoothing spline in S");
  return parts.length ? `${parts.join("; ")}.` : "";
}
