/** The toolbar: one button per tool, the model menu, undo and redo. */
import { DEFAULT_MODEL, MODELS } from "../../geometry";
import { el } from "../dom";
import type { MapLayerName } from "../panes/map-pane";
import { TOOLS, type ToolName } from "./tool-list";
import { RECTIFIED_OPACITY } from "../overlay/rectified-layer";

/** The layers the toolbar switches: the map pane's, the strip's frame, the floes' drift arrows. */
export type LayerName = MapLayerName | "strip-frame" | "tracks";

/** What the toolbar asks of the app. */
export interface ToolbarHandlers {
  onModel(name: string): void;
  onTool(tool: ToolName): void;
  onLayer(name: LayerName, on: boolean): void;
  /** The rectified strip's opacity, 0 to 1. */
  onOpacity(opacity: number): void;
  onUndo(): void;
  onRedo(): void;
  onReset(): void;
  onHelp(): void;
}

/** The layers drawn for checking, with what they are called on the toolbar. */
const LAYERS: readonly [LayerName, string, boolean][] = [
  ["strip-frame", "S/t grid and lines on the strip", true],
  ["rectified", "rectified strip (R)", true],
  ["path", "flight path and control line", true],
  ["envelope", "envelope of circles", false],
  ["normals", "normals from targets to the path", true],
  ["residuals", "residual vectors", true],
  ["tracks", "floes' drift arrows", true],
];

/** The tools, the model selector, the checking layers, undo and redo. */
export class Toolbar {
  readonly element: HTMLElement;
  /** The checking layers' switches, placed by the app under the panes. */
  readonly layers: HTMLElement;
  private readonly select = el("select", { id: "model" });
  private readonly undoButton = el("button", { type: "button", id: "undo" }, "Undo");
  private readonly redoButton = el("button", { type: "button", id: "redo" }, "Redo");
  private readonly reset = el(
    "button",
    { type: "button", id: "reset", title: "put the sample's controls and model back (undoable)" },
    "Reset to sample",
  );
  private readonly toolButtons = new Map<ToolName, HTMLButtonElement>();
  private readonly layerBoxes = new Map<LayerName, HTMLInputElement>();
  /** The rectified strip's opacity, in per cent. */
  private readonly opacity = el("input", {
    type: "range",
    id: "rectified-opacity",
    min: "0",
    max: "100",
    step: "5",
    "aria-label": "rectified strip's opacity",
    title: "the rectified strip's opacity",
  });

  constructor(handlers: ToolbarHandlers) {
    for (const name of Object.keys(MODELS)) {
      this.select.append(el("option", { value: name }, name === DEFAULT_MODEL ? `${name} (default)` : name));
    }
    this.select.addEventListener("change", () => handlers.onModel(this.select.value));
    const tools = el("div", { class: "unbend-tools", role: "group", "aria-label": "tools" });
    for (const [name, t] of Object.entries(TOOLS) as [ToolName, (typeof TOOLS)[ToolName]][]) {
      const b = el(
        "button",
        {
          type: "button",
          id: `tool-${name}`,
          "aria-pressed": "false",
          title: `${t.hint} (key ${t.key.toUpperCase()})`,
        },
        `${t.name} (${t.key.toUpperCase()})`,
      );
      b.addEventListener("click", () => handlers.onTool(name));
      this.toolButtons.set(name, b);
      tools.append(b);
    }
    const layers = el(
      "div",
      { class: "unbend-layers", role: "group", "aria-label": "drawn for checking" },
      el("span", {}, "Show:"),
    );
    for (const [name, text, on] of LAYERS) {
      const box = el("input", { type: "checkbox", id: `show-${name}` });
      box.checked = on;
      box.addEventListener("change", () => handlers.onLayer(name, box.checked));
      this.layerBoxes.set(name, box);
      layers.append(el("label", {}, box, ` ${text}`));
      if (name === "rectified") layers.append(this.opacity);
    }
    this.opacity.value = String(Math.round(100 * RECTIFIED_OPACITY));
    this.opacity.addEventListener("input", () => handlers.onOpacity(this.opacityValue()));
    this.layers = layers;
    this.undoButton.addEventListener("click", handlers.onUndo);
    this.redoButton.addEventListener("click", handlers.onRedo);
    const reset = this.reset;
    reset.addEventListener("click", handlers.onReset);
    const help = el(
      "button",
      { type: "button", id: "help", title: "getting started and keyboard shortcuts (?)", "aria-label": "help" },
      "?",
    );
    help.addEventListener("click", handlers.onHelp);
    this.element = el(
      "div",
      { class: "unbend-toolbar", role: "toolbar", "aria-label": "fit" },
      tools,
      el("label", { for: "model" }, "Model "),
      this.select,
      this.undoButton,
      this.redoButton,
      reset,
      help,
    );
  }

  /** Offer Reset to sample (only a project made from a sample has one to go back to). */
  showReset(on: boolean): void {
    this.reset.hidden = !on;
  }

  /** Which checking layers are switched on, by name. */
  layerStates(): Record<string, boolean> {
    return Object.fromEntries([...this.layerBoxes].map(([n, b]) => [n, b.checked]));
  }

  /** The rectified strip's opacity, 0 to 1. */
  opacityValue(): number {
    return Number(this.opacity.value) / 100;
  }

  /** Set the rectified strip's opacity as its slider would (a value out of [0, 1] is ignored). */
  setOpacity(opacity: number): void {
    if (!(opacity >= 0 && opacity <= 1) || this.opacityValue() === opacity) return;
    this.opacity.value = String(Math.round(100 * opacity));
    this.opacity.dispatchEvent(new Event("input"));
  }

  /** Switch a checking layer as its box would (unknown names are ignored). */
  setLayer(name: string, on: boolean): void {
    const box = this.layerBoxes.get(name as LayerName);
    if (!box || box.checked === on) return;
    box.checked = on;
    box.dispatchEvent(new Event("change"));
  }

  /** Show the project's model, the tool in use, and what undo and redo would do. */
  render(model: string, tool: ToolName, undo: string | undefined, redo: string | undefined): void {
    this.select.value = model;
    for (const [name, b] of this.toolButtons) b.setAttribute("aria-pressed", String(name === tool));
    this.undoButton.disabled = undo === undefined;
    this.undoButton.title = undo === undefined ? "nothing to undo" : `undo ${undo} (Ctrl+Z)`;
    this.redoButton.disabled = redo === undefined;
    this.redoButton.title = redo === undefined ? "nothing to redo" : `redo ${redo} (Ctrl+Shift+Z)`;
  }
}
