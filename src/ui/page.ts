/** The app's page: where each part goes, the paper's tables fetched into their place, and what the page says on opening. */
import { repairedNote, type Autosave, type Saved } from "../state";
import { el } from "./dom";
import { lazyPart } from "./lazy";
import type { PaneBoxes } from "./panes/panes";
import { splitter } from "./panes/splitter";
import type { PassingNote } from "./panels/diagnostics-panel";
import type { ProjectsUi } from "./projects/projects-ui";
import type { Sample } from "./sample";

/** The paper's tables (the Ling sample and its copies), fetched with the published method's code. */
const paperPart = lazyPart("paper's tables", () => import("./panels/paper-tables"));

/** A part of the page that is one element. */
interface Part {
  readonly element: HTMLElement;
}

/** The parts of the page, each made by its own module; layOut puts each one's elements where they go. */
export interface PageParts {
  /** The projects' bar, where there is a list of projects. */
  readonly projects: { readonly bar: Part } | undefined;
  /** The toolbar, and its layer switches (under the panes). */
  readonly toolbar: Part & { readonly layers: HTMLElement };
  /** The Data menu, and the autosave's notice. */
  readonly data: Part & { readonly notice: HTMLElement };
  readonly status: HTMLElement;
  /** The two panes and their boxes, which the splitter between them sizes. */
  readonly panes: PaneBoxes;
  readonly panels: { readonly [K in "controlsTable" | "targetsTable" | "strips" | "diagnostics" | "comparison"]: Part };
  readonly tracks: Part;
}

/**
 * The page: header, status, panes and their splitter, layers, tables, diagnostics, comparison,
 * and the paper's tables where the sample has them. `ended` ends the splitter's listeners and a
 * late fetch of the paper's tables.
 */
export function layOut(
  root: HTMLElement,
  parts: PageParts,
  paper: Sample["paper"],
  say: (text: string, problem?: boolean) => void,
  ended: AbortSignal,
): void {
  const { panes, panels } = parts;
  root.replaceChildren(
    el(
      "header",
      {},
      el("h1", {}, "unbend"),
      parts.projects?.bar.element ?? "",
      parts.toolbar.element,
      parts.data.element,
    ),
    parts.status,
    parts.data.notice,
    panes.element,
    splitter(panes.element, [panes.strip, panes.map], ended),
    parts.toolbar.layers,
    el(
      "div",
      { class: "unbend-panels" },
      // The targets scroll in a box of their own, no taller than the window: its sideways scrollbar is in reach.
      el(
        "div",
        {},
        panels.controlsTable.element,
        el("div", { class: "unbend-targets-box" }, panels.targetsTable.element),
      ),
      // Beside the tables, not above them: a row's click scrolls its table into view, not the panes out of it.
      el("div", {}, panels.strips.element, panels.diagnostics.element),
    ),
    // The drift legs' table is wide (both strips, both times, a dozen figures): it takes the page's width.
    parts.tracks.element,
    panels.comparison.element,
    ...(paper ? [paperTables(paper, say, ended)] : []),
  );
}

/** The paper's tables in their place once fetched (below the rest: nothing moves above them). */
function paperTables(
  paper: NonNullable<Sample["paper"]>,
  say: (text: string, problem?: boolean) => void,
  ended: AbortSignal,
): HTMLElement {
  const place = el("div");
  void paperPart(say).then((tables) => {
    if (tables && !ended.aborted) place.replaceWith(tables.paperTables(paper));
  });
  return place;
}

/** The autosave the app saves into, and what it found when the page opened. */
export interface Kept {
  readonly autosave: Autosave;
  readonly saved: Saved;
}

/**
 * What the page says on opening: the project reopened or refused, and storage that cannot be
 * used. A new project's advice is a PassingNote: it goes once it no longer holds, the rest stays.
 */
export function openingNote(projects: ProjectsUi | undefined, kept: Kept | undefined): string | PassingNote {
  const saved = kept?.saved.project;
  const opened =
    projects?.openingNote(saved) ??
    (saved instanceof Error
      ? `The autosaved project could not be used (${saved.message}); opened the sample instead.`
      : saved
        ? "Reopened your autosaved project; Reset to sample puts the sample back."
        : "");
  const storage = kept?.autosave.unavailable
    ? `This browser's IndexedDB cannot be used (${kept.autosave.unavailable}): the project is kept in localStorage, but opened images are not kept across a reload.`
    : "";
  const repaired = kept?.saved.repaired ? repairedNote(kept.saved.repaired).trim() : "";
  if (typeof opened === "string") {
    const notes = [opened, storage].filter((n) => n);
    // The repairs follow the first note as its next sentence.
    if (repaired && notes.length) notes[0] += ` ${repaired}`;
    return notes.join(" ");
  }
  const lasting = [repaired, storage].filter((n) => n).join(" ");
  let passing: PassingNote | undefined = opened;
  return (p) => {
    const text = passing?.(p);
    // Gone for good once it no longer holds.
    if (text === undefined) passing = undefined;
    const said = [text ?? "", lasting].filter((n) => n).join(" ");
    return said || undefined;
  };
}
