/** Placing a map image: the placement panel (fetched when first needed), picking its points on the map, world files. */
import type L from "leaflet";
import type { World } from "../../crs";
import { parseWorldFile } from "../../io";
import { setMap, type Command, type Project } from "../../state";
import { el } from "../dom";
import type { PlacementHandlers, PlacementPanel } from "./placement-panel";
import { lazyPart } from "../lazy";
import { fitImage } from "./image-place";

/** The placement panel, fetched when a map image is first there to place (docs/performance.md, "First load"). */
const placementPart = lazyPart("map image's placement panel", () => import("./placement-panel"));

const message = (e: unknown) => (e instanceof Error ? e.message : String(e));

/** What placing a map image asks of the images. */
export interface PlacementHost {
  project(): Project;
  say(text: string, problem?: boolean): void;
  /** A map point is about to be picked: put the tools in select mode so the click is only a pick. */
  beforePick(): void;
  /** The map pane's Leaflet map as it is now (a rebuilt pane is a new one). */
  map(): L.Map;
  /** Run a command that places the map image, then frame the map pane by `frame` (undoably). */
  framed(label: string, command: Command, frame: (map: L.Map) => void): void;
  /** The images stopped for good: a panel fetched since is not shown. */
  readonly ended: AbortSignal;
}

/**
 * The map image's placement under the map (PlacementPanel): by a world file, its six numbers, or
 * two known points picked on the map pane. Each placement is a command; a bad one changes nothing.
 */
export class MapPlacement {
  /** The placement panel, once a map image has been there to place; `placementSlot` holds its place till then. */
  private placement: PlacementPanel | undefined;
  readonly placementSlot = el("div", { hidden: "" });
  private readonly placementHandlers: PlacementHandlers;
  /** Open the panel as soon as it is here (a map image opened without a world file meanwhile). */
  private placementOpen = false;
  private picking: ((X: number, Y: number) => void) | undefined;

  constructor(private readonly host: PlacementHost) {
    this.placementHandlers = {
      current: () => {
        const m = host.project().map;
        return m.kind === "planar" && m.image
          ? { world: m.image.world, width: m.image.width, height: m.image.height }
          : undefined;
      },
      place: (world, how) => this.place(world, how),
      pick: (n, done) => {
        host.beforePick();
        this.picking = done;
        host.map().getContainer().classList.add("unbend-picking");
        host.say(`Click point ${n} on the map image (Esc or another tool cancels).`);
      },
      worldFile: (f) => void this.openWorldFile(f),
    };
  }

  /** Picking on the map pane. */
  hookMap(mapMap: L.Map): void {
    mapMap.on("click", (e: L.LeafletMouseEvent) => {
      const done = this.picking;
      if (!done) return;
      this.picking = undefined;
      mapMap.getContainer().classList.remove("unbend-picking");
      done(e.latlng.lng, e.latlng.lat);
    });
  }

  /** Stop picking a map point (the tool changed, or Esc). */
  cancelPick(): void {
    this.picking = undefined;
    this.host.map().getContainer().classList.remove("unbend-picking");
  }

  /** The placement panel drawn; made first (fetched) when there is a map image to place. */
  renderPlacement(): void {
    if (this.placement) return this.placement.render();
    if (!this.placementHandlers.current()) return;
    void placementPart((text, problem) => this.host.say(text, problem)).then((part) => {
      if (!part || this.placement || this.host.ended.aborted) return;
      const panel = new part.PlacementPanel(this.placementHandlers);
      this.placement = panel;
      this.placementSlot.replaceWith(panel.element);
      panel.render();
      if (this.placementOpen) (panel.element as HTMLDetailsElement).open = true;
    });
  }

  /** Open the placement panel (now, or when it is here). */
  openPlacement(): void {
    this.placementOpen = true;
    if (this.placement) (this.placement.element as HTMLDetailsElement).open = true;
  }

  /** Place the map image by a world file (dropped alone on the map, or picked in the panel). */
  async openWorldFile(f: File): Promise<void> {
    try {
      this.place(parseWorldFile(await f.text(), f.name), `world file ${f.name}`);
    } catch (e) {
      this.placement?.say(`${message(e)}; nothing changed.`);
      this.host.say(`${message(e)}; nothing changed.`, true);
    }
  }

  private place(world: World, how: string): void {
    const m = this.host.project().map;
    if (m.kind !== "planar" || !m.image) {
      this.host.say("Open a map image first: there is nothing to place.", true);
      return;
    }
    const { width, height } = m.image;
    this.host.framed(`place the map image by ${how}`, setMap({ ...m, image: { ...m.image, world } }), (map) =>
      fitImage(map, world, width, height),
    );
    this.host.say(`Placed the map image by ${how}.`);
  }
}
