import { DEFAULT_MODEL, MODELS } from "../geometry";
import { el } from "./dom";

/** What the toolbar asks of the app. */
export interface ToolbarHandlers {
  onModel(name: string): void;
  onEnvelope(on: boolean): void;
  onUndo(): void;
  onRedo(): void;
  onReset(): void;
}

/** The model selector (every name in MODELS), the envelope toggle, undo and redo. */
export class Toolbar {
  readonly element: HTMLElement;
  private readonly select = el("select", { id: "model" });
  private readonly undoButton = el("button", { type: "button", id: "undo" }, "Undo");
  private readonly redoButton = el("button", { type: "button", id: "redo" }, "Redo");

  constructor(handlers: ToolbarHandlers) {
    for (const name of Object.keys(MODELS)) {
      this.select.append(el("option", { value: name }, name === DEFAULT_MODEL ? `${name} (default)` : name));
    }
    this.select.addEventListener("change", () => handlers.onModel(this.select.value));
    const envelope = el("input", { type: "checkbox", id: "show-envelope" });
    envelope.addEventListener("change", () => handlers.onEnvelope(envelope.checked));
    this.undoButton.addEventListener("click", handlers.onUndo);
    this.redoButton.addEventListener("click", handlers.onRedo);
    const reset = el("button", { type: "button", id: "reset", title: "put the sample's controls and model back (undoable)" }, "Reset to sample");
    reset.addEventListener("click", handlers.onReset);
    this.element = el("div", { class: "unbend-toolbar", role: "toolbar", "aria-label": "fit" },
      el("label", { for: "model" }, "Model "), this.select,
      el("label", {}, envelope, " envelope of circles"),
      this.undoButton, this.redoButton, reset);
  }

  /** Show the project's model and what undo and redo would do. */
  render(model: string, undo: string | undefined, redo: string | undefined): void {
    this.select.value = model;
    this.undoButton.disabled = undo === undefined;
    this.undoButton.title = undo === undefined ? "nothing to undo" : `undo ${undo} (Ctrl+Z)`;
    this.redoButton.disabled = redo === undefined;
    this.redoButton.title = redo === undefined ? "nothing to redo" : `redo ${redo} (Ctrl+Shift+Z)`;
  }
}
