/** The New project dialog: a name, and the map's kind and units (planar in km unless asked otherwise). */
import { emptyProject, GEOGRAPHIC_MAP, KM_MAP, mapSetupProblem, projectNameProblem, type MapSetup } from "../../state";
import { el } from "../dom";
import { runDialog } from "../data/import-dialog";

/** What New asks for: the project's name and its map. */
export interface NewProject {
  readonly name: string;
  readonly map: MapSetup;
}

const radio = (value: string, checked: boolean, ...text: (Node | string)[]) => {
  const input = el("input", { type: "radio", name: "new-project-map", value, id: `new-project-${value}` });
  input.checked = checked;
  return el("label", { for: `new-project-${value}` }, input, " ", ...text);
};

/**
 * Ask for a new project's name and map: a planar map in km (the default, said so), a planar map
 * in other units (their name and km per unit), or a geographic one. Resolves undefined on Cancel
 * or Esc. A name or units that cannot be used are said in the dialog, which stays open.
 */
export function askNewProject(defaultName: string): Promise<NewProject | undefined> {
  const id = "new-project";
  const name = el("input", { type: "text", id: "new-project-name", maxlength: "200", size: "36" });
  name.value = defaultName;
  const units = el("input", { type: "text", id: "new-project-units", maxlength: "64", size: "10" });
  units.value = "unit";
  const km = el("input", { type: "number", id: "new-project-km", step: "any", min: "0", size: "8" });
  km.value = "1";
  const problem = el("p", { id: "new-project-problem", class: "unbend-error", role: "alert" });
  const ok = el("button", { type: "submit", id: "new-project-ok" }, "Create the project");
  const cancel = el("button", { type: "button", id: "new-project-cancel" }, "Cancel");
  const form = el(
    "form",
    { method: "dialog", class: "unbend-new-project" },
    el("h2", { id: "new-project-title" }, "New project"),
    el("p", {}, el("label", { for: "new-project-name" }, "Name "), name),
    el(
      "fieldset",
      {},
      el("legend", {}, "The map"),
      el("p", {}, radio("km", true, "planar, in kilometres (1 map unit = 1 km)")),
      el(
        "p",
        {},
        radio("units", false, "planar, in other units: "),
        el("label", { for: "new-project-units" }, "unit "),
        units,
        " ",
        el("label", { for: "new-project-km" }, "km per unit "),
        km,
      ),
      el("p", {}, radio("geographic", false, "geographic: longitude and latitude over map tiles (OpenStreetMap's)")),
      el("p", { class: "unbend-hint" }, "The map's kind and units can be changed later, under the map."),
    ),
    el(
      "p",
      { class: "unbend-hint" },
      "The project starts empty: no strip, no map image, no controls, no targets. It is kept in this browser, with its own autosave.",
    ),
    problem,
    el("p", {}, ok, " ", cancel),
  );
  const chosen = (): NewProject | string => {
    const why = projectNameProblem(name.value);
    if (why) return why;
    const kind = form.querySelector<HTMLInputElement>("input[name=new-project-map]:checked")?.value;
    const map: MapSetup =
      kind === "geographic"
        ? GEOGRAPHIC_MAP
        : kind === "units"
          ? { kind: "planar", units: units.value.trim(), kmPerUnit: Number(km.value) }
          : KM_MAP;
    if (map.kind === "planar" && map.units === "") return "Name the map's unit (or choose kilometres).";
    return mapSetupProblem(emptyProject(name.value, map), map) ?? { name: name.value.trim(), map };
  };
  return runDialog<NewProject>(id, form, cancel, (finish) => {
    form.addEventListener("submit", (e) => {
      e.preventDefault();
      const got = chosen();
      if (typeof got === "string") problem.textContent = got;
      else finish(got);
    });
    queueMicrotask(() => name.select());
    return name;
  });
}
