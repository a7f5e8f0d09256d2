/** The keyboard: tool keys, Esc, undo and redo, deletion, fit to view, the shortcuts dialog. */
import { TOOLS, type ToolName } from "./tool-list";

/** The fit-to-view key (no tool has it: V, L, P, T, K are theirs). */
export const FIT_KEY = "f";
/** The key that shows or hides the rectified strip on the map. */
export const RECTIFIED_KEY = "r";

/** What the keyboard asks of the app; each returns whether it did something (and the key is used). */
export interface KeyHandlers {
  undo(): void;
  redo(): void;
  help(): void;
  /** Esc; false when the shortcuts dialog is open (it closes itself). */
  cancel(): boolean;
  /** Enter: place a pending pair's predicted end. */
  accept(): boolean;
  /** Delete or Backspace: remove the selection. */
  deleteSelection(): boolean;
  /** F: fit the pane under the pointer (or with the focus, or both) to its content. */
  fit(): void;
  /** R: show or hide the rectified strip. */
  rectified(): void;
  tool(name: ToolName): void;
}

/** Is the keyboard focus in a field that takes text (where letters are typing, not shortcuts)? */
const typing = (t: EventTarget | null) =>
  t instanceof HTMLElement &&
  (t.isContentEditable || ["INPUT", "SELECT", "TEXTAREA"].includes(t.tagName)) &&
  !(t instanceof HTMLInputElement && ["checkbox", "radio", "button"].includes(t.type));

/**
 * A field whose text is what the project holds (its panel keeps that in data-committed): nothing
 * typed there to undo, so Ctrl+Z is the app's undo. The strip setup's crab field: the field's own
 * undo took back its text while the fit kept the crab.
 */
const showsProject = (t: EventTarget | null) =>
  t instanceof HTMLInputElement && t.dataset.committed !== undefined && t.value === t.dataset.committed;

/**
 * Is the focus on the page itself or in a pane (where Enter means "accept the prediction")? On a
 * button, a row, a menu, Enter is theirs.
 */
const onPanes = (t: EventTarget | null) =>
  !(t instanceof HTMLElement) ||
  t === document.body ||
  t === document.documentElement ||
  t.closest(".leaflet-container") !== null;

/**
 * The app's shortcuts (the `?` dialog lists them): Ctrl+Z / Ctrl+Shift+Z / Ctrl+Y, ?, Esc,
 * Enter (on the panes), Delete / Backspace, F (fit to view), R (the rectified strip), one letter per tool. Keys typed into
 * a field are left to the field.
 */
export function onShortcut(e: KeyboardEvent, h: KeyHandlers): void {
  if (typing(e.target) && !((e.ctrlKey || e.metaKey) && showsProject(e.target))) return;
  const key = e.key.toLowerCase();
  if (e.ctrlKey || e.metaKey) {
    if (e.altKey) return;
    if (key === "z" && !e.shiftKey) h.undo();
    else if ((key === "z" && e.shiftKey) || key === "y") h.redo();
    else return;
    e.preventDefault();
    return;
  }
  if (e.altKey) return;
  if (e.key === "?") h.help();
  else if (e.key === "Escape") {
    if (!h.cancel()) return;
  } else if (e.key === "Enter") {
    if (!onPanes(e.target) || !h.accept()) return;
  } else if (e.key === "Delete" || e.key === "Backspace") {
    if (!h.deleteSelection()) return;
  } else if (key === FIT_KEY && !e.shiftKey) {
    h.fit();
  } else if (key === RECTIFIED_KEY && !e.shiftKey) {
    h.rectified();
  } else {
    const tool = (Object.keys(TOOLS) as ToolName[]).find((t) => TOOLS[t].key === key);
    if (!tool || e.shiftKey) return;
    h.tool(tool);
  }
  e.preventDefault();
}
