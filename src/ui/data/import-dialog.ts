/** The column-mapping dialog for a CSV whose header does not name the needed fields. */
import type { ColumnMapping, Field } from "../../io";
import { el } from "../dom";

/** What each field is, as the column-mapping dialog says it. */
const MEANING: Readonly<Partial<Record<Field, string>>> = {
  id: "id (a name per point)",
  label: "label",
  floe: "floe id (the same floe on other strips makes a track)",
  time: "time",
  col: "col (image column, pixels)",
  row: "row (image row, pixels, down)",
  X: "X (map east)",
  Y: "Y (map north)",
  lon: "lon (degrees east)",
  lat: "lat (degrees north)",
  enabled: "enabled",
};

/** A first row's value is shown to this many characters, then an ellipsis. */
const FIRST_SHOWN = 24;

/**
 * Ask which of a CSV's columns holds each required field: a modal `<dialog>` with one `<select>`
 * per field listing the header's columns, the guesses chosen, and beside each what the chosen
 * column holds on the first row (`first`, the file's first data row). Resolves to the mapping on
 * OK, undefined on Cancel or Esc. Column names and values from the file reach the page as text only.
 */
export function chooseColumns(
  file: string,
  header: readonly string[],
  required: readonly Field[],
  guess: ColumnMapping,
  missing: readonly Field[],
  first?: readonly string[],
): Promise<ColumnMapping | undefined> {
  const selects = required.map((field) => {
    const select = el("select", { id: `map-column-${field}`, name: field, required: "" });
    select.append(el("option", { value: "" }, "choose a column…"));
    header.forEach((h, i) => select.append(el("option", { value: String(i) }, h)));
    const guessed = guess[field];
    const at = guessed === undefined ? -1 : header.indexOf(guessed);
    select.value = at === -1 ? "" : String(at);
    const sample = el("span", { class: "unbend-hint", id: `map-column-${field}-first` });
    const show = () => {
      const v = select.value === "" ? undefined : first?.[Number(select.value)];
      sample.textContent =
        v === undefined ? "" : ` first row: ${v.length > FIRST_SHOWN ? `${v.slice(0, FIRST_SHOWN)}…` : v}`;
    };
    select.addEventListener("change", show);
    show();
    return { field, select, sample };
  });
  const problem = el("p", { class: "unbend-error", role: "alert" });
  const ok = el("button", { type: "submit", id: "map-columns-ok" }, "Read the file");
  const cancel = el("button", { type: "button", id: "map-columns-cancel" }, "Cancel");
  const form = el(
    "form",
    { method: "dialog" },
    el("h2", { id: "map-columns-title" }, "Which column is which?"),
    el("p", {}, `${file}: no column found for ${missing.join(", ")}. Choose the column for each field.`),
    ...selects.map(({ field, select, sample }) =>
      el("p", {}, el("label", { for: select.id }, `${MEANING[field] ?? field} `), select, sample),
    ),
    problem,
    el("p", {}, ok, " ", cancel),
  );
  return runDialog<ColumnMapping>("map-columns", form, cancel, (finish) => {
    form.addEventListener("submit", (e) => {
      e.preventDefault();
      const mapping: ColumnMapping = { ...guess };
      const used = new Map<string, Field>();
      for (const { field, select } of selects) {
        if (select.value === "") {
          problem.textContent = `Choose a column for ${field}.`;
          select.focus();
          return;
        }
        const before = used.get(select.value);
        if (before !== undefined) {
          problem.textContent = `${field} and ${before} cannot both be column ${header[Number(select.value)]}.`;
          select.focus();
          return;
        }
        used.set(select.value, field);
        mapping[field] = header[Number(select.value)]!;
      }
      // A guessed optional field must not share a column chosen for a required one.
      for (const f of Object.keys(mapping) as Field[]) {
        if (!required.includes(f) && [...used.keys()].some((i) => header[Number(i)] === mapping[f])) delete mapping[f];
      }
      finish(mapping);
    });
    return selects.find((s) => s.select.value === "")?.select ?? ok;
  });
}

/** What a dropped CSV can be read as. */
export type CsvUse = "controls" | "add targets" | "replace targets";

/**
 * Ask what a CSV dropped on the page holds: a modal `<dialog>` with three choices (controls
 * added; targets added; targets in place of the project's), `likely` chosen to begin with.
 * Resolves to the choice, undefined on Cancel or Esc. The file name reaches the page as text only.
 */
export function askWhatCsvHolds(file: string, likely: CsvUse = "controls"): Promise<CsvUse | undefined> {
  const choices: readonly [CsvUse, string][] = [
    ["controls", "control pairs (pixel and map position each), added to the project's"],
    ["add targets", "targets (pixels), added to the project's"],
    ["replace targets", "targets (pixels), in place of the project's"],
  ];
  const radios = choices.map(([value, text]) => {
    const input = el("input", { type: "radio", name: "csv-use", id: `csv-use-${value.replace(" ", "-")}`, value });
    input.checked = value === likely;
    return el("p", {}, input, " ", el("label", { for: input.id }, text));
  });
  const ok = el("button", { type: "submit", id: "csv-use-ok" }, "Read the file");
  const cancel = el("button", { type: "button", id: "csv-use-cancel" }, "Cancel");
  const form = el(
    "form",
    { method: "dialog" },
    el("h2", { id: "csv-use-title" }, "What does this file hold?"),
    el("p", {}, `${file} is a CSV. Read it as:`),
    ...radios,
    el("p", {}, ok, " ", cancel),
  );
  return runDialog<CsvUse>("csv-use", form, cancel, (finish) => {
    form.addEventListener("submit", (e) => {
      e.preventDefault();
      const chosen = form.querySelector<HTMLInputElement>("input[name=csv-use]:checked");
      finish((chosen?.value as CsvUse | undefined) ?? undefined);
    });
    return ok;
  });
}

/**
 * Ask before a step that replaces a person's work: a modal `<dialog>` with the question, OK and
 * Cancel. Resolves true on OK, false on Cancel or Esc. The text reaches the page as text only.
 */
export async function confirmReplace(id: string, title: string, text: string, okText: string): Promise<boolean> {
  const ok = el("button", { type: "submit", id: `${id}-ok` }, okText);
  const cancel = el("button", { type: "button", id: `${id}-cancel` }, "Cancel");
  const form = el(
    "form",
    { method: "dialog" },
    el("h2", { id: `${id}-title` }, title),
    el("p", {}, text),
    el("p", {}, ok, " ", cancel),
  );
  const answer = await runDialog<true>(id, form, cancel, (finish) => {
    form.addEventListener("submit", (e) => {
      e.preventDefault();
      finish(true);
    });
    return cancel;
  });
  return answer === true;
}

/**
 * Show a modal `<dialog>` (id `id`, titled by `${id}-title`) around `form`: resolves with what
 * `wire`'s submit handler passes to `finish`, or undefined on Cancel, Esc or `signal`'s abort (the
 * app destroyed); the dialog is then removed. `wire` hooks the form up and returns the element to focus first.
 */
export function runDialog<T>(
  id: string,
  form: HTMLFormElement,
  cancel: HTMLElement,
  wire: (finish: (value: T | undefined) => void) => HTMLElement,
  signal?: AbortSignal,
): Promise<T | undefined> {
  const dialog = el("dialog", { id, "aria-labelledby": `${id}-title` }, form);
  document.body.append(dialog);
  return new Promise((resolve) => {
    const finish = (value: T | undefined) => {
      dialog.close();
      dialog.remove();
      resolve(value);
    };
    // The page's own keys (tools, Delete, Esc's cancel) stay out of the dialog; Esc cancels it.
    dialog.addEventListener("keydown", (e) => {
      e.stopPropagation();
      if (e.key === "Escape") {
        e.preventDefault();
        finish(undefined);
      }
    });
    dialog.addEventListener("cancel", (e) => {
      e.preventDefault();
      finish(undefined);
    });
    cancel.addEventListener("click", () => finish(undefined));
    signal?.addEventListener("abort", () => finish(undefined), { once: true });
    const first = wire(finish);
    dialog.showModal();
    first.focus();
  });
}
