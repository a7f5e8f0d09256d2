/** The New project dialog: a name, and the map's kind and units (planar in km unless asked otherwise). */
import {
  emptyProject,
  GEOGRAPHIC_MAP,
  KM_MAP,
  kmPerUnitProblem,
  mapSetupProblem,
  projectNameProblem,
  type MapSetup,
} from "../../state";
import { el } from "../dom";
import { runDialog } from "../data/import-dialog";

/** What New asks for: the project's name and its map. */
export interface NewProject {
  readonly name: string;
  readonly map: MapSetup;
}

/** The map's kinds as the dialog offers them: km, other units, geographic. */
type MapChoice = "km" | "units" | "geographic";

/** A choice of map: its radio's id is apart from the fields' (new-project-units, new-project-km). */
const radio = (value: MapChoice, checked: boolean, ...text: (Node | string)[]) => {
  const input = el("input", { type: "radio", name: "new-project-map", value, id: `new-project-map-${value}` });
  input.checked = checked;
  return { input, label: el("label", { for: input.id }, input, " ", ...text) };
};

/**
 * The map a choice and the other-units fields as typed make, or why they cannot be used.
 *
 * @example newProjectMap("units", "nmi", "1.852") // { kind: "planar", units: "nmi", kmPerUnit: 1.852 }
 */
export function newProjectMap(choice: string | undefined, units: string, km: string): MapSetup | string {
  if (choice === "geographic") return GEOGRAPHIC_MAP;
  if (choice !== "units") return KM_MAP;
  const map: MapSetup = { kind: "planar", units: units.trim(), kmPerUnit: Number(km) };
  if (map.units === "") return "Name the map's unit (or choose kilometres).";
  return kmPerUnitProblem(km) ?? mapSetupProblem(emptyProject("", map), map) ?? map;
}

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
  const inKm = radio("km", true, "planar, in kilometres (1 map unit = 1 km)"),
    inUnits = radio("units", false, "planar, in other units: "),
    geographic = radio("geographic", false, "geographic: longitude and latitude over map tiles (OpenStreetMap's)");
  // Typing in (or going to) the other units' fields chooses them: what is typed is what is made.
  for (const f of [units, km])
    for (const type of ["focus", "input"]) f.addEventListener(type, () => (inUnits.input.checked = true));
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
      el("p", {}, inKm.label),
      el(
        "p",
        {},
        inUnits.label,
        el("label", { for: "new-project-units" }, "unit "),
        units,
        " ",
        el("label", { for: "new-project-km" }, "km per unit "),
        km,
      ),
      el("p", {}, geographic.label),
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
    const choice = [inKm, inUnits, geographic].find((r) => r.input.checked)?.input.value;
    const map = newProjectMap(choice, units.value, km.value);
    return typeof map === "string" ? map : { name: name.value.trim(), map };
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
