/** Opening images on the panes: the open buttons and drops, decoding, keeping the files, and showing the project's images. */
import type L from "leaflet";
import { fitWorld, type World } from "../../crs";
import { isWorldFileName, parseWorldFile } from "../../io";
import {
  keepsLine,
  lineFits,
  openStripImage,
  rasterBoundsProblem,
  setMap,
  type Command,
  type Project,
  type Step,
} from "../../state";
import { PaneImage } from "./pane-image";
import type { Pyramid } from "./messages";
import { boundsPlace } from "./raster-place";
import { ImageStore, newImageKey, type ImageKeeper } from "./store";
import { viewOf } from "../panes/framing";
import { fitTo } from "../panes/pane";
import { ViewMemory } from "../panes/view-memory";
import { catchStrayDrops, dropTarget, mapImageBar, stripImageBar } from "./file-intake";
import { fitImage, STRIP_PLACE, viewBounds, worldBounds, worldPlace } from "./image-place";
import { MapPlacement } from "./map-placement";

export { worldPlace } from "./image-place";

/** What the image controls ask of the app. */
export interface ImageHost {
  project(): Project;
  run(label: string, command: Command): void;
  say(text: string, problem?: boolean): void;
  /** A map point is about to be picked: put the tools in select mode so the click is only a pick. */
  beforePick(): void;
  /** Keeps opened image files across reloads (the autosave); none: they must be opened again. */
  readonly keeper?: ImageKeeper | undefined;
  /** Files dropped that are data, not images (a project, .points, CSV), or dropped off the panes. */
  dropData(files: File[]): void;
}

const message = (e: unknown) => (e instanceof Error ? e.message : String(e));

/**
 * The images in both panes: showing the project's strip and map images, opening a person's own
 * (a button and drag-and-drop on each pane), and placing a map image (MapPlacement). Every
 * change to the project is a command; a file that cannot be used changes nothing and says why.
 */
export class ImageUi {
  readonly store: ImageStore;
  readonly strip: PaneImage;
  map: PaneImage;
  readonly stripBar: HTMLElement;
  readonly mapBar: HTMLElement;
  /** The map image's placement: its panel, and picking its points on the map. */
  private readonly placing: MapPlacement;
  /** The views before and after each image opened or placed, for undo and redo. */
  private readonly views = new ViewMemory<Project>();
  /** Ends the page-wide listeners (see stop). */
  private readonly ended = new AbortController();

  constructor(
    private readonly host: ImageHost,
    stripMap: L.Map,
    mapMap: L.Map,
  ) {
    this.store = new ImageStore(host.keeper);
    this.strip = new PaneImage(stripMap, this.store, "strip");
    this.map = new PaneImage(mapMap, this.store, "map");
    this.placing = new MapPlacement({
      project: () => host.project(),
      say: (text, problem) => host.say(text, problem),
      beforePick: () => host.beforePick(),
      map: () => this.map.map,
      framed: (label, command, frame) => this.framed(this.map, label, command, frame),
      ended: this.ended.signal,
    });
    this.placing.hookMap(mapMap);
    // Once: a rebuilt map pane is a new Leaflet map in the same container (a second listener would open every drop twice).
    dropTarget(
      mapMap.getContainer(),
      (fs) => void this.openMap(fs),
      (files) => host.dropData(files),
    );
    this.stripBar = stripImageBar((fs) => void this.openStrip(fs));
    this.mapBar = mapImageBar((fs) => void this.openMap(fs), this.placing.placementSlot);
    // A file dropped beside the panes would make the browser leave the app to show it: the
    // Data menu takes it instead (and says what it cannot read).
    catchStrayDrops((files) => host.dropData(files), this.ended.signal);
    dropTarget(
      stripMap.getContainer(),
      (fs) => void this.openStrip(fs),
      (files) => host.dropData(files),
    );
  }

  /** The map pane was rebuilt (a new map setup): show the map image in the new one. */
  attachMap(mapMap: L.Map, p: Project): void {
    this.cancelPick();
    this.map.dispose();
    this.map = new PaneImage(mapMap, this.store, "map");
    this.placing.hookMap(mapMap);
    this.sync(p);
  }

  /** Stop for good (the app is destroyed): the window's drop listeners go, the panes' images, and the decoding worker. */
  stop(): void {
    this.ended.abort();
    this.cancelPick();
    this.strip.dispose();
    this.map.dispose();
    this.store.stop();
  }

  /** Stop picking a map point (the tool changed, or Esc). */
  cancelPick(): void {
    this.placing.cancelPick();
  }

  /** Show the project's images (cheap when nothing changed). */
  sync(p: Project): void {
    this.strip.show(p.strip.image, p.strip.image ? STRIP_PLACE : undefined);
    const img = p.map.kind === "planar" ? p.map.image : undefined;
    const raster = p.map.kind === "geographic" ? p.map.raster : undefined;
    this.map.show(
      img ?? raster,
      img ? worldPlace(img.world) : raster && boundsPlace(raster.width, raster.height, raster.bounds),
    );
    this.placing.renderPlacement();
  }

  /** Open a strip image: a command once it has decoded; the flight line reset only if it does not fit. */
  async openStrip(files: File[]): Promise<void> {
    const file = files.find((f) => !isWorldFileName(f.name));
    if (!file)
      return this.refuse(
        this.strip,
        `'${files[0]?.name ?? ""}' is a world file: it places a map image, so drop it on the map.`,
      );
    await this.decodeInto(this.strip, file, (pyr, key) => {
      const ref = { name: file.name, width: pyr.width, height: pyr.height, key };
      const fits = keepsLine(this.host.project(), ref),
        placeholder = !fits && lineFits(this.host.project().strip.line, ref);
      this.framed(this.strip, `open strip image ${file.name}`, openStripImage(ref), (m) =>
        fitTo(m, 0, pyr.width, -pyr.height, 0),
      );
      this.host.say(
        `Opened ${file.name} (${pyr.width} x ${pyr.height} pixels) on the strip${pyr.note ? `; ${pyr.note}` : ""}. ` +
          (fits
            ? "The flight line fits it and stays."
            : placeholder
              ? "The flight line is its middle row for now, left to right: draw the real one with the Flight line tool (L)."
              : "The flight line did not fit it, so it is now the middle row, left to right: draw the real one with the Flight line tool."),
      );
    });
  }

  /** Open a map image (placed to fit the view until it is placed properly), a world file, or both. */
  async openMap(files: File[]): Promise<void> {
    if (this.host.project().map.kind === "geographic") return this.openRaster(files);
    const worldFile = files.find((f) => isWorldFileName(f.name)),
      file = files.find((f) => !isWorldFileName(f.name));
    if (!file) {
      if (worldFile) await this.placing.openWorldFile(worldFile);
      return;
    }
    const world = await this.readWorld(worldFile);
    if (world === null) return;
    await this.decodeInto(this.map, file, (pyr, key) => {
      const now = this.host.project().map;
      if (now.kind !== "planar") throw new Error("the map became geographic meanwhile");
      const b = this.map.map.getBounds();
      const placed = world ?? fitWorld(pyr.width, pyr.height, b.getWest(), b.getEast(), b.getSouth(), b.getNorth());
      this.framed(
        this.map,
        `open map image ${file.name}`,
        setMap({ ...now, image: { name: file.name, width: pyr.width, height: pyr.height, key, world: placed } }),
        (m) => fitImage(m, placed, pyr.width, pyr.height),
      );
      this.host.say(
        `Opened ${file.name} (${pyr.width} x ${pyr.height} pixels) on the map${pyr.note ? `; ${pyr.note}` : ""}. ` +
          (world
            ? `Placed by ${worldFile!.name}.`
            : "It is only laid over the view for now: place it by a world file or two known points (Place the map image, below the map)."),
      );
      if (!world) this.placing.openPlacement();
    });
  }

  /**
   * Open a map image on a geographic map as its raster, with lon/lat bounds from a world file in
   * degrees dropped with it (no rotation), else the view's: the bounds are then set in the map
   * setup's fields.
   */
  private async openRaster(files: File[]): Promise<void> {
    const worldFile = files.find((f) => isWorldFileName(f.name)),
      file = files.find((f) => !isWorldFileName(f.name));
    if (!file)
      return this.refuse(
        this.map,
        `'${worldFile?.name ?? ""}' is a world file: on a geographic map drop it with its image. The project is unchanged.`,
      );
    const world = await this.readWorld(worldFile);
    if (world === null) return;
    if (world && (world[1] !== 0 || world[2] !== 0 || !(world[0] > 0) || !(world[3] < 0))) {
      return this.refuse(
        this.map,
        `${worldFile!.name} rotates or flips the image: a raster on a geographic map is north up, east right (bounds only). The project is unchanged.`,
      );
    }
    await this.decodeInto(this.map, file, (pyr, key) => {
      const now = this.host.project().map;
      if (now.kind !== "geographic") throw new Error("the map became planar meanwhile.");
      const bounds = world ? worldBounds(world, pyr.width, pyr.height) : viewBounds(this.map.map);
      const why = rasterBoundsProblem(bounds);
      if (why)
        throw new Error(`${world ? worldFile!.name : "The view"} gives bounds that cannot be used: ${why.message}.`);
      // Placed by its world file: framed (it would be a speck on a world view); else it covers the view already.
      this.framed(
        this.map,
        `open map raster ${file.name}`,
        setMap({ ...now, raster: { name: file.name, width: pyr.width, height: pyr.height, key, bounds } }),
        (m) => {
          if (world) fitTo(m, bounds[0], bounds[2], bounds[1], bounds[3]);
        },
      );
      this.host.say(
        `Opened ${file.name} (${pyr.width} x ${pyr.height} pixels) as the map's raster${pyr.note ? `; ${pyr.note}` : ""}. ` +
          (world
            ? `Placed by ${worldFile!.name}.`
            : "It covers the view for now: set its west, south, east and north bounds below the map."),
      );
    });
  }

  /**
   * Decode a file for a pane (its progress shown there) and hand the pyramid and its new key to
   * `use`, which checks it, runs the command and says so; then keep the file for the next visit.
   * A file that cannot be decoded or used changes nothing and says why.
   */
  private async decodeInto(pane: PaneImage, file: File, use: (pyr: Pyramid, key: string) => void): Promise<void> {
    const key = newImageKey();
    pane.follow(key);
    try {
      use(await this.store.open(key, file.name, file), key);
      this.keep(key, file);
      pane.follow(undefined);
    } catch (e) {
      this.store.drop(key);
      this.refuse(pane, `${message(e)} The project is unchanged.`);
    }
  }

  /** The world file dropped with an image: undefined when there is none, null when it was refused (and said so). */
  private async readWorld(worldFile: File | undefined): Promise<World | undefined | null> {
    if (!worldFile) return undefined;
    try {
      return parseWorldFile(await worldFile.text(), worldFile.name);
    } catch (e) {
      this.refuse(this.map, `${message(e)}; the project is unchanged.`);
      return null;
    }
  }

  /** Run a command that brings an image, then frame it in its pane; undo puts the view before it back, redo the framed one. */
  private framed(pane: PaneImage, label: string, command: Command, frame: (map: L.Map) => void): void {
    const from = this.host.project(),
      before = viewOf(pane.map);
    this.host.run(label, command);
    const to = this.host.project();
    // The map pane's image follows a rebuilt pane: the current one, whichever that is.
    const map = pane === this.strip ? () => this.strip.map : () => this.map.map;
    frame(map());
    if (to !== from) this.views.record(to, map, { before, after: viewOf(map()) });
  }

  /** The history moved: across an image opened or placed, the view from before it (undo) or after (redo). */
  moved(p: Project, step: Step<Project> | undefined): void {
    this.views.moved(p, step);
  }

  /** The next action succeeded: a problem said over a pane goes. */
  clearProblems(): void {
    this.strip.clearProblem();
    this.map.clearProblem();
  }

  /** Keep an opened file for the next visit; if the browser will not, say so (the project itself is kept). */
  private keep(key: string, file: File): void {
    if (!this.host.keeper) return;
    void this.store.keep(key, file).then((e) => {
      if (e)
        this.host.say(
          `${file.name} is open, but the browser's storage would not keep it (${e.message}), so after a reload it must be opened again. The points are kept.`,
          true,
        );
    });
  }

  private refuse(pane: PaneImage, text: string): void {
    pane.refuse(text);
    this.host.say(text, true);
  }
}
