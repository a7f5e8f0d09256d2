/** What each key does in the app (keys.ts's KeyHandlers): Esc and Enter go to the first part waiting on one. */
import { fitPanes } from "../panes/framing";
import type { Panes } from "../panes/panes";
import type { Selection } from "../selection";
import type { TracksUi } from "../tracks/tracks-ui";
import type { HelpDialog } from "./help-dialog";
import type { KeyHandlers } from "./keys";
import type { Toolbar } from "./toolbar";
import type { Tools } from "./tools";

/** The app's parts the keys act on. */
export interface KeyedParts {
  readonly help: HelpDialog;
  readonly tracks: TracksUi;
  readonly panes: Panes;
  readonly tools: Tools;
  readonly selection: Selection;
  readonly toolbar: Toolbar;
  /** Undo or redo one step, saying what it was. */
  step(way: "undo" | "redo"): void;
  /** Remove these controls and targets, one undoable step. */
  remove(ids: readonly string[]): void;
}

/**
 * The keys' actions. Esc: the help dialog closes itself; else a floe's prediction is dropped, or a
 * map point's pick, the tool's half-done step (or the tool, back to select), or the selection.
 * Enter: a pair's predicted counterpart is placed, or a floe's predicted sighting.
 */
export function keyActions(app: KeyedParts): KeyHandlers {
  const { help, tracks, panes, tools, selection, toolbar } = app;
  return {
    undo: () => app.step("undo"),
    redo: () => app.step("redo"),
    help: () => help.toggle(),
    cancel: () => {
      if (help.open) return false; // the dialog closes itself
      if (tracks.cancelPrediction()) return true;
      panes.images.cancelPick();
      if (!tools.cancel()) selection.clear();
      return true;
    },
    accept: () => tools.acceptPrediction() || tracks.acceptPrediction(),
    deleteSelection: () => {
      if (!selection.ids.size) return false;
      app.remove([...selection.ids]);
      return true;
    },
    fit: () => fitPanes([panes.strip.framing, panes.mapPane.framing]),
    rectified: () => toolbar.setLayer("rectified", !toolbar.layerStates()["rectified"]),
    tool: (name) => tools.use(name),
  };
}
