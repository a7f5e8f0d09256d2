/** The strip setup under the strip pane: mirrored film, pixel sizes. */
import type { Project } from "../../state";
import { el } from "../dom";

/** What the strip setup asks of the app. */
export interface StripSetupHandlers {
  onMirrored(on: boolean): void;
  onPixelSizes(along: number, across: number): void;
  onClearK(): void;
}

/**
 * Under the strip: the mirrored-film switch, pixel sizes along and across track, and a
 * measured k (with a button that gives k back to the model). A bad size is reported next to
 * its field and changes nothing.
 */
export class StripSetup {
  readonly element: HTMLElement;
  private readonly mirrored = el("input", { type: "checkbox", id: "mirrored" });
  private readonly along = el("input", { type: "number", id: "pixel-along", min: "0", step: "any", size: "7" });
  private readonly across = el("input", { type: "number", id: "pixel-across", min: "0", step: "any", size: "7" });
  private readonly problem = el("span", { class: "unbend-error", role: "alert", id: "strip-setup-problem" });
  private readonly k = el("span", { id: "measured-k" });
  private readonly clearK = el("button", { type: "button", id: "clear-k" }, "let the model estimate k");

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
    this.element = el(
      "div",
      { class: "unbend-setup", id: "strip-setup" },
      el("label", {}, this.mirrored, " mirrored film (t flips sign)"),
      el("label", { for: "pixel-along" }, "pixel size along"),
      this.along,
      el("label", { for: "pixel-across" }, "across"),
      this.across,
      this.k,
      this.clearK,
      this.problem,
    );
  }

  render(project: Project): void {
    const line = project.strip.line;
    this.mirrored.checked = line.mirrored;
    if (document.activeElement !== this.along) this.along.value = String(line.pixelAlong);
    if (document.activeElement !== this.across) this.across.value = String(line.pixelAcross);
    this.k.textContent = project.k === undefined ? "" : `measured k = ${project.k.toPrecision(4)}`;
    this.clearK.hidden = project.k === undefined;
  }
}
