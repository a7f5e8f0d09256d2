/** The strip setup under the strip pane: mirrored film, pixel sizes, a measured k, a crab from the log. */
import { crabProblem, SCALE_MISMATCH, sig } from "../../geometry";
import type { Project } from "../../state";
import { el, field } from "../dom";

/** A plain decimal as typed: Number() alone would take "0x10" and "1e1". */
const DECIMAL = /^[-+]?(\d+\.?\d*|\.\d+)$/;

/** Set text only when it changed (this is drawn on every frame of a drag). */
const setText = (node: HTMLElement, text: string) => {
  if (node.textContent !== text) node.textContent = text;
};

/** What the strip setup asks of the app. */
export interface StripSetupHandlers {
  onMirrored(on: boolean): void;
  onPixelSizes(along: number, across: number): void;
  onClearK(): void;
  /** The crab from the flight's log in degrees, or undefined: the model estimates it again. */
  onCrab(degrees: number | undefined): void;
}

/** What the crab field's sign means, on the field itself (the fit reports the crab in the same sense). */
const CRAB_SENSE =
  "The crab angle from the flight's log, in degrees: track minus heading, + when the track runs left of the " +
  "heading (a wind from the right). A log's drift angle to starboard is negative here. Empty: the model estimates it. " +
  "Controls on the flight line cannot show the crab, and in a crosswind far-range targets move along track by " +
  "range x tan(crab). Only flightpath has a crab.";

/**
 * Under the strip: the mirrored-film switch, pixel sizes along and across track, a measured k
 * (with a button that gives k back to the model) and the crab from the flight's log. A bad size
 * or crab is reported next to its field and changes nothing.
 */
export class StripSetup {
  readonly element: HTMLElement;
  private readonly mirrored = el("input", { type: "checkbox", id: "mirrored" });
  private readonly along = el("input", { type: "number", id: "pixel-along", min: "0", step: "any", size: "7" });
  private readonly across = el("input", { type: "number", id: "pixel-across", min: "0", step: "any", size: "7" });
  private readonly problem = el("span", { class: "unbend-error", role: "alert", id: "strip-setup-problem" });
  private readonly k = el("span", { id: "measured-k" });
  /** A fitted k far from 1 with pixel sizes given: their unit is not the map's. */
  private readonly unitCheck = el("span", { class: "unbend-note", id: "pixel-unit-check" });
  /** The pixel sizes' unit: the geometry's (the map's), since k is then near 1. */
  private readonly unit = el("span", { id: "pixel-unit" });
  /** The strip pane's heading, naming the unit S and t are in. */
  readonly caption = el("figcaption", { id: "strip-caption" });
  private readonly clearK = el("button", { type: "button", id: "clear-k" }, "let the model estimate k");
  private readonly crab = el("input", {
    type: "text",
    inputmode: "decimal",
    id: "crab-given",
    size: "6",
    placeholder: "estimated",
    title: CRAB_SENSE,
    "aria-describedby": "crab-sense",
  });
  private readonly crabSense = el("span", { class: "unbend-note", id: "crab-sense" }, "° (+ track left of heading)");

  constructor(handlers: StripSetupHandlers) {
    this.mirrored.addEventListener("change", () => handlers.onMirrored(this.mirrored.checked));
    const sizes = () => {
      const a = Number(this.along.value),
        c = Number(this.across.value);
      const bad = [
        [a, this.along.value, "along"],
        [c, this.across.value, "across"],
      ].find(([v, raw]) => raw === "" || !Number.isFinite(v) || !((v as number) > 0));
      if (bad) {
        this.problem.textContent = `The pixel size ${bad[2]} track must be a positive number, not '${bad[1]}'; nothing changed.`;
        return;
      }
      this.problem.textContent = "";
      handlers.onPixelSizes(a, c);
    };
    this.along.addEventListener("change", sizes);
    this.across.addEventListener("change", sizes);
    this.clearK.addEventListener("click", handlers.onClearK);
    this.crab.addEventListener("change", () => {
      const raw = this.crab.value.trim();
      if (raw === "") {
        this.problem.textContent = "";
        handlers.onCrab(undefined);
        return;
      }
      if (!DECIMAL.test(raw)) {
        this.problem.textContent = `The crab must be a number of degrees, not '${raw}'; nothing changed.`;
        return;
      }
      const why = crabProblem(Number(raw));
      if (why) {
        this.problem.textContent = `The crab ${why}; nothing changed.`;
        return;
      }
      this.problem.textContent = "";
      handlers.onCrab(Number(raw));
    });
    this.element = el(
      "div",
      { class: "unbend-setup", id: "strip-setup" },
      el("label", {}, this.mirrored, " mirrored film (t flips sign)"),
      field(el("label", { for: "pixel-along" }, "pixel size along"), this.along),
      field(el("label", { for: "pixel-across" }, "across"), this.across, this.unit),
      this.k,
      this.unitCheck,
      this.clearK,
      field(el("label", { for: "crab-given" }, "crab from the log"), this.crab, this.crabSense),
      this.problem,
    );
  }

  /**
   * `unit`: the map's (the geometry's) unit, which pixel sizes other than 1 are taken in; `fittedK`:
   * the fit's k, when there is a fit.
   */
  render(project: Project, unit = "map units", fittedK?: number): void {
    const line = project.strip.line;
    const perPixel = /^[0-9.]/.test(unit) ? `units of ${unit} per pixel` : `${unit} per pixel`;
    setText(this.unit, perPixel);
    const pixels = line.pixelAlong === 1 && line.pixelAcross === 1;
    setText(
      this.caption,
      `Strip: S along the flight line, t across (positive left of flight), in ${
        pixels
          ? `image pixels (the pixel sizes below put S and t in ${unit})`
          : `${unit} (${line.pixelAlong} ${perPixel} along, ${line.pixelAcross} across)`
      }`,
    );
    this.mirrored.checked = line.mirrored;
    if (document.activeElement !== this.along) this.along.value = String(line.pixelAlong);
    if (document.activeElement !== this.across) this.across.value = String(line.pixelAcross);
    this.k.textContent = project.k === undefined ? "" : `measured k = ${project.k.toPrecision(4)}`;
    this.clearK.hidden = project.k === undefined;
    if (document.activeElement !== this.crab)
      this.crab.value = project.crabDegrees === undefined ? "" : String(project.crabDegrees);
    setText(this.unitCheck, unitCheck(project, unit, fittedK));
  }
}

/** What a fitted k far from 1 says of pixel sizes given in another unit than the map's (empty when nothing). */
function unitCheck(project: Project, unit: string, k: number | undefined): string {
  const line = project.strip.line;
  const pixels = line.pixelAlong === 1 && line.pixelAcross === 1;
  if (pixels || project.k !== undefined || k === undefined || !(k > 0)) return "";
  // In the map's unit k is the film's scale error, a few per cent: as far from 1 as a unit mismatch (cautions.ts).
  if (k < SCALE_MISMATCH && k > 1 / SCALE_MISMATCH) return "";
  const fig = (v: number) => sig(v, 3);
  return (
    `The fit's k is ${fig(k)}, where pixel sizes in ${unit} make it near 1: are they in another unit? ` +
    `In ${unit} they would be about ${fig(line.pixelAlong * k)} along and ${fig(line.pixelAcross * k)} across.`
  );
}
