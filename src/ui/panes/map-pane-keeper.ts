/** The map pane kept across setup changes: built once, rebuilt on a new kind, updated in place. */
import type { MapCoord } from "../../crs";
import type { Project } from "../../state";
import { MapPane, type MapLayerName } from "./map-pane";

/** The layers a rebuilt pane takes over from the old one. */
const KEPT_LAYERS = ["path", "envelope", "normals", "residuals"] as const satisfies readonly MapLayerName[];

/** What the map pane reports, and who follows a new pane. */
export interface MapPaneEvents {
  drop(id: string, at: MapCoord): void;
  drag(id: string, at: MapCoord): void;
  select(id: string, additive: boolean): void;
  /**
   * A new kind of map replaced the pane (its layer toggles carried over): what works on the pane
   * moves to the new one. The container is the same, so listeners on it stay, attached once.
   */
  rebuilt(pane: MapPane, project: Project): void;
}

/**
 * The map pane across map setups, with its caption. Leaflet cannot change a map's CRS, so a new
 * kind of map (planar or geographic) gets a new pane in the same container; a new setup of the
 * same kind (units, km per unit, tiles, CRS, raster) changes in place, keeping the pane and its
 * view.
 */
export class MapPaneKeeper {
  private current: MapPane;
  /** The map setup the pane was built for or last followed. */
  private setup: Project["map"];

  /** The pane for the project's map setup, in `box` (in the page already: Leaflet sizes the view by it), with its `caption`. */
  constructor(
    private readonly box: HTMLElement,
    private readonly caption: HTMLElement,
    project: Project,
    private readonly events: MapPaneEvents,
  ) {
    this.setup = project.map;
    this.current = this.build(project);
  }

  /** The pane for the current map setup. */
  get pane(): MapPane {
    return this.current;
  }

  /** Follow the project's map setup; true when it changed. */
  follow(project: Project): boolean {
    if (project.map === this.setup) return false;
    const newKind = this.setup.kind !== project.map.kind;
    this.setup = project.map;
    if (newKind) this.rebuild(project);
    else {
      this.captionFor(project);
      this.current.setBackdrop(project);
    }
    return true;
  }

  /** The pane for a project's map setup, and its caption. */
  private build(project: Project): MapPane {
    this.captionFor(project);
    const e = this.events;
    return new MapPane(
      this.box,
      project,
      (id, at) => e.drop(id, at),
      (id, at) => e.drag(id, at),
      (id, additive) => e.select(id, additive),
    );
  }

  /** A new pane (keeping the layer toggles), and those working on the old one moved over. */
  private rebuild(project: Project): void {
    const old = this.current;
    const layers = KEPT_LAYERS.map((n) => [n, old.isShown(n)] as const);
    old.map.remove();
    const pane = (this.current = this.build(project));
    for (const [n, on] of layers) pane.setLayer(n, on);
    this.events.rebuilt(pane, project);
  }

  /** The caption and the pane's label, for the project's map setup. */
  private captionFor(project: Project): void {
    const m = project.map;
    this.caption.textContent =
      m.kind === "planar"
        ? `Map: X east, Y north, in ${m.units} (1 unit = ${Number(m.kmPerUnit.toPrecision(4))} km)`
        : "Map: lon/lat (the geometry runs in the projected CRS below)";
    this.box.setAttribute("aria-label", m.kind === "planar" ? "map (X east, Y north)" : "map (lon/lat)");
  }
}
