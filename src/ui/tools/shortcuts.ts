/** The help dialog that ? opens: getting started, then the keyboard shortcuts. */
import { el } from "../dom";
import { gettingStarted } from "./getting-started";
import { OTHER_PANE_KEY } from "../panes/key-cursor";
import { FIT_KEY, RECTIFIED_KEY } from "./keys";
import { TOOLS } from "./tool-list";

/** Getting started and the keyboard shortcuts, as a dialog that `?` opens and Esc closes. */
export function shortcutsDialog(): HTMLDialogElement {
  const rows: [string, string][] = [
    ...Object.values(TOOLS).map((t): [string, string] => [t.key.toUpperCase(), t.name]),
    ["Esc", "cancel the half-done step; again: back to Select"],
    [
      "Arrow keys (on a pane)",
      "move the pane's cross-hair cursor 4 screen pixels, with Shift 40; the view follows it at the edges (arrows do not pan the pane: drag it, or take the cursor to its edge)",
    ],
    [
      "Enter / Space (on a pane, its cursor shown)",
      "what a click at the cursor does with the current tool; Enter on the pane of a pair's placed end accepts the predicted counterpart",
    ],
    ["+ / − (on a pane, its cursor shown)", "zoom in or out about the cursor"],
    [
      `${OTHER_PANE_KEY.toUpperCase()} (on a pane)`,
      "take the keyboard to the other pane (its cursor on the predicted counterpart, when there is one)",
    ],
    ["Enter (elsewhere, or after a click)", "place a pending control's counterpart where the fit predicts it"],
    [
      "Delete / Backspace",
      "remove the selected controls and targets; on a table's row, that row's (with the selection it is in)",
    ],
    [
      FIT_KEY.toUpperCase(),
      "fit to view: the pane under the pointer (or with the focus; else both) shows all its content; each pane's ⤢ button does too",
    ],
    [
      RECTIFIED_KEY.toUpperCase(),
      "show or hide the rectified strip on the map (its opacity: the slider beside its box)",
    ],
    ["Ctrl+Z", "undo"],
    ["Ctrl+Shift+Z, Ctrl+Y", "redo"],
    ["Arrow keys (on a focused control)", "move it one screen pixel; with Shift, ten"],
    ["F2 (on a control's row)", "rename it"],
    [
      "E (on a control's row)",
      "type its position: col, row on the strip, X, Y (or lon, lat) on the map; Enter moves it",
    ],
    ["?", "this help"],
  ];
  const close = el("button", { type: "button" }, "Close");
  const dialog = el(
    "dialog",
    { id: "shortcuts", "aria-label": "help: getting started and keyboard shortcuts" },
    // First, so the focus the dialog opens with (its first button) leaves it scrolled to its top.
    close,
    gettingStarted(),
    el("h2", { id: "shortcuts-title" }, "Keyboard shortcuts"),
    el(
      "table",
      {},
      el(
        "tbody",
        {},
        ...rows.map(([k, what]) => el("tr", {}, el("th", { scope: "row" }, el("kbd", {}, k)), el("td", {}, what))),
      ),
    ),
  );
  close.addEventListener("click", () => dialog.close());
  return dialog;
}
