/** The strip setup under the strip pane: mirrored film, pixel sizes, a measured k, a crab from the log. */
import { crabProblem, SCALE_MISMATCH, sig } from "../../geometry";
import { isDecimal } from "../../io";
import type { Project } from "../../state";
import { el, field } from "../dom";
import { CRAB_SIGN } from "../panels/advice";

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

/** Beside the crab field: its sign with a log's example, and whether the fit holds it. */
/**
 * One text, whatever the field holds: a text that changed with it moved the row's wrap, and the
 * strip pane's size with it, after a reload had put back the view (e2e/autosave.spec.ts). The
 * diagnostics say the crab is held ("crab as given").
 */
const CRAB_SENSE_SHORT = `° (empty: estimated; ${CRAB_SIGN})`;

/** Text typed, as a message echoes it: a paste of a page is cut, not read out whole by a screen reader. */
const shortly = (s: string) => (s.length > 40 ? `${s.slice(0, 40)}…` : s);

/** The crab as typed, made plain: a typographic minus as "-", a trailing degree sign and spaces dropped. */
const crabTyped = (typed: string) =>
  typed
    .trim()
    .replace(/^\u2212/, "-")
    .replace(/\s*°$/, "");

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
    id: "crab-given",
    size: "6",
    placeholder: "estimated",
    title: CRAB_SENSE,
    "aria-describedby": "crab-sense",
  });
  private readonly crabSense = el("span", { class: "unbend-note", id: "crab-sense" }, CRAB_SENSE_SHORT);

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
      const typed = this.crab.value,
        raw = crabTyped(typed);
      if (raw === "") {
        this.problem.textContent = "";
        this.commit();
        handlers.onCrab(undefined);
        return;
      }
      if (!isDecimal(raw)) {
        const comma = /^[-+]?\d*,\d+$/.test(raw) ? " (with a decimal point: 4.5, not 4,5)" : "";
        this.problem.textContent = `The crab must be a number of degrees${comma}, not '${shortly(typed.trim())}'; nothing changed.`;
        return;
      }
      const why = crabProblem(Number(raw));
      if (why) {
        this.problem.textContent = `The crab ${why}; nothing changed.`;
        return;
      }
      this.problem.textContent = "";
      this.commit();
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

  /** The crab field now shows what the project holds (or is about to: its change was taken). */
  private commit(): void {
    this.crab.dataset.committed = this.crab.value;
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
    // A field that shows what the project holds follows it, focused or not (Ctrl+Z there is the app's undo: keys.ts).
    if (document.activeElement !== this.crab || this.crab.value === this.crab.dataset.committed) {
      this.crab.value = project.crabDegrees === undefined ? "" : String(project.crabDegrees);
      this.commit();
    }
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
