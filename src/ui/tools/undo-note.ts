/** What undo and redo say they did: a step's label in the past tense ("Undid: added target T6."). */

/** The first words of the steps' labels, in the past tense. */
const PAST: Readonly<Record<string, string>> = {
  add: "added",
  choose: "chose",
  delete: "deleted",
  describe: "described",
  disable: "disabled",
  draw: "drew",
  enable: "enabled",
  let: "let",
  measure: "measured",
  mirror: "mirrored",
  move: "moved",
  open: "opened",
  place: "placed",
  remove: "removed",
  rename: "renamed",
  replace: "replaced",
  reset: "reset",
  set: "set",
  switch: "switched",
  unmirror: "unmirrored",
  use: "used",
};

/**
 * A step's label (an imperative: "add target T6") in the past tense ("added target T6"); a label
 * that does not start with a known verb is kept as it is.
 */
export function pastTense(label: string): string {
  const space = label.indexOf(" ");
  const first = space < 0 ? label : label.slice(0, space);
  const past = Object.hasOwn(PAST, first) ? PAST[first] : undefined;
  return past === undefined ? label : past + label.slice(first.length);
}

/** What the status line says after an undo or a redo of the step labelled `label`. */
export const undoNote = (did: "undo" | "redo", label: string): string =>
  `${did === "undo" ? "Undid" : "Redid"}: ${pastTense(label)}.`;
