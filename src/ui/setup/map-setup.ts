/** The map setup under the map pane: kind, units, CRS, tile URL, raster bounds. */
import { KNOWN_EPSG } from "../../crs";
import {
  checkCrs,
  KM_MAP,
  kmPerUnitProblem,
  OSM_TILES,
  projectionInUse,
  tileUrlProblem,
  type MapSetup,
  type Project,
} from "../../state";
import { el, field } from "../dom";
import { RasterFields } from "./raster-fields";

/** What the map setup asks of the app. */
export interface MapSetupHandlers {
  /**
   * A new map setup, already checked field by field; returns why the project cannot take it
   * (e.g. controls of the other kind), or undefined when it did.
   */
  onMap(next: MapSetup, label: string): string | undefined;
  /** The person confirmed a change of kind that removes the controls and true positions (undoable). */
  onSwitchClearing(next: MapSetup, label: string): void;
}

/**
 * Under the map: planar (unit name, km per unit) or geographic (the projected CRS, an XYZ tile
 * URL and its attribution, OpenStreetMap by default, or no tiles), and which projection the
 * geometry runs in. A bad value is reported next to its field and changes nothing.
 */
export class MapSetupPanel {
  readonly element: HTMLElement;
  private readonly planarKind = el("input", {
    type: "radio",
    name: "map-kind",
    id: "map-kind-planar",
    value: "planar",
  });
  private readonly geoKind = el("input", {
    type: "radio",
    name: "map-kind",
    id: "map-kind-geographic",
    value: "geographic",
  });
  private readonly units = el("input", { type: "text", id: "map-units", size: "8", maxlength: "64" });
  private readonly km = el("input", { type: "number", id: "map-km", min: "0", step: "any", size: "7" });
  private readonly kmProblem = el("span", { class: "unbend-error", role: "alert", id: "map-km-problem" });
  private readonly crs = el("input", {
    type: "text",
    id: "map-crs",
    size: "14",
    placeholder: "empty: local",
    title: `EPSG:code (${KNOWN_EPSG}), "UTM 4N", or +proj=…`,
  });
  private readonly crsProblem = el("span", { class: "unbend-error", role: "alert", id: "map-crs-problem" });
  /** Not a problem: the CRS waits for the projection library to be checked (said in plain text, not as an error). */
  private readonly crsNote = el("span", { class: "unbend-hint", id: "map-crs-note" });
  private readonly noTiles = el("input", { type: "checkbox", id: "map-no-tiles" });
  private readonly tileUrl = el("input", { type: "url", id: "tile-url", size: "36", value: OSM_TILES.url });
  private readonly attribution = el("input", {
    type: "text",
    id: "tile-attribution",
    size: "24",
    value: OSM_TILES.attribution,
  });
  private readonly osm = el("button", { type: "button", id: "tile-osm" }, "OpenStreetMap");
  private readonly tileProblem = el("span", { class: "unbend-error", role: "alert", id: "tile-url-problem" });
  private readonly projection = el("span", { id: "map-projection" });
  private readonly problem = el("p", { class: "unbend-error", role: "alert", id: "map-setup-problem" });
  private readonly clearing = el(
    "button",
    { type: "button", id: "map-switch-clearing", hidden: "" },
    "switch and remove them",
  );
  private readonly rasterFields = new RasterFields((next, label) => this.submit(() => next, label));
  private readonly planarFields: HTMLElement;
  private readonly geoFields: HTMLElement;
  private project: Project | undefined;
  /** The map setup the fields were last filled from: they are refilled only when it changes. */
  private shownFor: MapSetup | undefined;
  /** The change of kind refused for controls in the way, kept for "switch and remove them". */
  private refused: MapSetup | undefined;

  constructor(private readonly handlers: MapSetupHandlers) {
    this.planarFields = el(
      "span",
      { class: "unbend-setup", id: "map-planar-fields" },
      field(el("label", { for: "map-units" }, "unit"), this.units),
      field(el("label", { for: "map-km" }, "km per unit"), this.km),
      this.kmProblem,
    );
    this.geoFields = el(
      "span",
      { class: "unbend-setup", id: "map-geo-fields" },
      field(el("label", { for: "map-crs" }, "projected CRS"), this.crs),
      this.crsProblem,
      this.crsNote,
      el("label", {}, this.noTiles, " no tiles"),
      field(el("label", { for: "tile-url" }, "tile URL"), this.tileUrl),
      field(el("label", { for: "tile-attribution" }, "attribution"), this.attribution),
      this.osm,
      this.tileProblem,
      this.rasterFields.element,
    );
    this.element = el(
      "div",
      { class: "unbend-setup", id: "map-setup" },
      el(
        "span",
        { role: "radiogroup", "aria-label": "map kind" },
        el("label", {}, this.planarKind, " planar map"),
        " ",
        el("label", {}, this.geoKind, " geographic (lon/lat)"),
      ),
      this.planarFields,
      this.geoFields,
      el("span", {}, "Geometry runs in: ", this.projection),
      this.problem,
      this.clearing,
    );
    this.planarKind.addEventListener("change", () => this.choose("planar"));
    this.geoKind.addEventListener("change", () => this.choose("geographic"));
    for (const f of [this.units, this.km])
      f.addEventListener("change", () => this.submit(() => this.planarDraft(), "set the map units"));
    this.crs.addEventListener("change", () => this.submit(() => this.geoDraft(), "set the CRS"));
    for (const f of [this.tileUrl, this.attribution, this.noTiles])
      f.addEventListener("change", () => this.submit(() => this.geoDraft(), "set the tiles"));
    this.osm.addEventListener("click", () => {
      this.tileUrl.value = OSM_TILES.url;
      this.attribution.value = OSM_TILES.attribution;
      this.noTiles.checked = false;
      this.submit(() => this.geoDraft(), "use OpenStreetMap tiles");
    });
    this.clearing.addEventListener("click", () => {
      const next = this.refused;
      if (!next) return;
      this.refused = undefined;
      this.handlers.onSwitchClearing(next, `use a ${next.kind} map (removing the controls)`);
    });
  }

  /** The planar setup the fields describe, or undefined (with the field's message) when one is bad. */
  private planarDraft(): MapSetup | undefined {
    const why = kmPerUnitProblem(this.km.value);
    this.kmProblem.textContent = why ? ` ${why}; nothing changed.` : "";
    if (why) return undefined;
    const old = this.project?.map;
    const image = old?.kind === "planar" ? old.image : undefined;
    return {
      kind: "planar",
      kmPerUnit: Number(this.km.value),
      units: this.units.value.trim() || "map units",
      ...(image ? { image } : {}),
    };
  }

  /** The geographic setup the fields describe, or undefined (with the field's message) when one is bad. */
  private geoDraft(): MapSetup | undefined {
    // A proj string while proj4 loads is not marked wrong: the setup waits for proj4 (onMap), and
    // retry reads the fields again, checking it then.
    const crs = checkCrs(this.crs.value);
    const crsWhy = crs.kind === "bad" ? crs.problem : undefined;
    this.crsProblem.textContent = crsWhy ? ` ${crsWhy}; nothing changed.` : "";
    this.crsNote.textContent = crs.kind === "loading" ? ` ${crs.note}.` : "";
    const url = this.noTiles.checked ? "" : this.tileUrl.value.trim();
    const tileWhy = tileUrlProblem(url);
    this.tileProblem.textContent = tileWhy ? ` ${tileWhy}; nothing changed.` : "";
    this.tileUrl.disabled = this.noTiles.checked;
    this.attribution.disabled = this.noTiles.checked;
    if (crsWhy || tileWhy) return undefined;
    const old = this.project?.map;
    const raster = old?.kind === "geographic" ? old.raster : undefined;
    return {
      kind: "geographic",
      crs: this.crs.value.trim(),
      tiles: { url, attribution: url === "" ? "" : this.attribution.value.trim() },
      ...(raster ? { raster } : {}),
    };
  }

  /**
   * A kind ticked. The project's own kind shows its setup as it is (nothing to change); the other
   * kind's fields show at once, ticked, so that a problem in one of them can be seen and fixed.
   */
  private choose(kind: MapSetup["kind"]): void {
    if (kind === this.project?.map.kind) {
      this.showProject();
      return;
    }
    this.showFields(kind);
    this.submit(() => (kind === "planar" ? this.planarDraft() : this.geoDraft()), `use a ${kind} map`);
  }

  /** Submit the last change again, its fields read afresh (after the projection library arrived: a proj string is checked now). */
  retry(): void {
    if (this.lastSubmit) this.submit(...this.lastSubmit);
  }

  /** Show the project's map setup as it is, every field refilled and no message (a change was given up). */
  showProject(): void {
    this.lastSubmit = undefined;
    this.shownFor = undefined;
    if (this.project) this.render(this.project);
  }

  private lastSubmit: [() => MapSetup | undefined, string] | undefined;

  /** The setup `draft` reads from the fields (undefined: a field is bad, and says so), given to onMap. */
  private submit(draft: () => MapSetup | undefined, label: string): void {
    this.lastSubmit = [draft, label];
    const next = draft();
    this.refused = undefined;
    this.clearing.hidden = true;
    // A bad field: nothing changed; its fields stay, ticked, with the field's message.
    if (!next) {
      this.problem.textContent = "";
      return;
    }
    const kind = this.project?.map.kind ?? "planar";
    const why = this.handlers.onMap(next, label);
    if (why && next.kind !== kind) {
      // Refused for the project's controls: the panel shows the project as it is, and offers the
      // switch that removes them (the refused setup is kept for it).
      this.showProject();
      this.refused = next;
      this.clearing.hidden = false;
    }
    this.problem.textContent = why ?? "";
  }

  private checkKind(kind: MapSetup["kind"]): void {
    this.planarKind.checked = kind === "planar";
    this.geoKind.checked = kind === "geographic";
  }

  private showFields(kind: MapSetup["kind"]): void {
    this.planarFields.hidden = kind !== "planar";
    this.geoFields.hidden = kind !== "geographic";
  }

  render(project: Project): void {
    this.project = project;
    const m = project.map;
    this.projection.textContent = projectionInUse(project);
    if (m === this.shownFor) return;
    this.shownFor = m;
    this.rasterFields.render(m);
    this.checkKind(m.kind);
    this.showFields(m.kind);
    this.refused = undefined;
    this.clearing.hidden = true;
    for (const p of [this.problem, this.kmProblem, this.crsProblem, this.crsNote, this.tileProblem]) p.textContent = "";
    if (m.kind === "planar") {
      this.units.value = m.units;
      this.km.value = String(m.kmPerUnit);
      return;
    }
    // The planar fields, should the person switch: a new project's map (KM_MAP) until they were ever filled.
    if (this.km.value === "" && KM_MAP.kind === "planar") {
      this.units.value = KM_MAP.units;
      this.km.value = String(KM_MAP.kmPerUnit);
    }
    this.crs.value = m.crs;
    this.noTiles.checked = m.tiles.url === "";
    // No tiles: the URL field keeps what was there, for when they come back.
    if (m.tiles.url !== "") {
      this.tileUrl.value = m.tiles.url;
      this.attribution.value = m.tiles.attribution;
    }
    this.tileUrl.disabled = this.noTiles.checked;
    this.attribution.disabled = this.noTiles.checked;
  }
}
