/**
 * The two panes side by side and what is on them: the strip (image pixels) and the map (rebuilt
 * on a new kind of map), their images and the bars under them, the other strips on the map, and
 * what an empty project's panes ask for.
 */
import type { MapCoord } from "../../crs";
import { stripFrameOf, type Autosave, type Frame, type Project } from "../../state";
import type { Pixel } from "../../strip";
import { el } from "../dom";
import type { Edits } from "../edits";
import type { Solution } from "../fit/fitting";
import type { StripFits } from "../fit/strip-fits";
import { ImageUi } from "../image/open-image";
import { StripsOnMap } from "../overlay/strips-on-map";
import { PaneInvites } from "../projects/invite";
import { TOOLS, type ToolName } from "../tools/tool-list";
import type { MapLayerName, MapPane } from "./map-pane";
import { MapPaneKeeper } from "./map-pane-keeper";
import { StripPane } from "./strip-pane";

/** The panes' boxes in their figures, each with its caption and setup: in the page before the panes are made (Leaflet sizes a view by its box). */
export interface PaneBoxes {
  /** Both figures, which the splitter between them sizes. */
  readonly element: HTMLElement;
  readonly strip: HTMLElement;
  readonly map: HTMLElement;
  readonly mapCaption: HTMLElement;
}

/** The boxes, the strip's with its caption and setup above and below it, the map's with the map's setup. */
export function paneBoxes(
  stripSetup: { caption: HTMLElement; element: HTMLElement },
  mapSetup: HTMLElement,
): PaneBoxes {
  const strip = el("div", {
    class: "unbend-pane",
    id: "strip-pane",
    "aria-label": "strip (image pixels; S along track, t across, positive left of flight)",
  });
  const map = el("div", { class: "unbend-pane", id: "map-pane" }),
    mapCaption = el("figcaption");
  const element = el(
    "div",
    { class: "unbend-panes" },
    el("figure", {}, stripSetup.caption, strip, stripSetup.element),
    el("figure", {}, mapCaption, map, mapSetup),
  );
  return { element, strip, map, mapCaption };
}

/** What the panes ask of the app, besides its edits. */
export interface PanesHost extends Edits {
  /** A control dropped on a pane (a command), dragged over it (a live refit), or clicked (`additive`: Shift). */
  drop(id: string, frame: Frame, at: Pixel | MapCoord): void;
  drag(id: string, frame: Frame, at: Pixel | MapCoord): void;
  select(id: string, additive: boolean): void;
  /**
   * A new kind of map replaced the map pane (see MapPaneKeeper), which draws what the old one did:
   * its image, the layers switched on (`layers`), the rectified strip at its `opacity`. What else
   * works on the old pane moves over.
   */
  rebuilt(pane: MapPane): void;
  layers(): Record<string, boolean>;
  opacity(): number;
  /** Keeps opened image files across reloads (the autosave); none: they must be opened again. */
  readonly keeper: Autosave | undefined;
  /** A map point is about to be picked (placing the map image): the tools go to select. */
  beforePick(): void;
  /** Files dropped that are data, not images (a project, .points, CSV). */
  dropData(files: File[]): void;
  /** The strip image decoded (or gone): the Data menu's GeoTIFF item follows it. */
  stripShown(): void;
  /** A control is being dragged: a strip image decoded meanwhile is drawn at the drop. */
  dragging(): boolean;
  /** A strip was shown or hidden on the map by its box. */
  switched(): void;
}

/** The panes, made in their boxes (in the page already). */
export class Panes {
  readonly strip: StripPane;
  /** The map pane and its caption, rebuilt on a new kind of map. */
  private readonly maps: MapPaneKeeper;
  /** The strip and map images: shown, opened, placed. */
  readonly images: ImageUi;
  /** The strips other than the current one on the map, each strip's colour and switch. */
  readonly stripsOnMap: StripsOnMap;
  /** What an empty project's panes ask for. */
  private readonly invites: PaneInvites;

  constructor(boxes: PaneBoxes, start: Project, stripFits: StripFits, host: PanesHost) {
    this.strip = new StripPane(
      boxes.strip,
      start,
      () => stripFrameOf(host.project()),
      (id, at) => host.drop(id, "strip", at),
      (id, at) => host.drag(id, "strip", at),
      (id, additive) => host.select(id, additive),
    );
    this.maps = new MapPaneKeeper(boxes.map, boxes.mapCaption, start, {
      drop: (id, at) => host.drop(id, "map", at),
      drag: (id, at) => host.drag(id, "map", at),
      select: (id, additive) => host.select(id, additive),
      rebuilt: (pane, project) => {
        this.images.attachMap(pane.map, project);
        for (const [name, on] of Object.entries(host.layers()))
          if (name !== "strip-frame" && name !== "tracks") pane.setLayer(name as MapLayerName, on);
        pane.setOpacity(host.opacity());
        pane.setStripImage(this.images.strip.pyramid());
        host.rebuilt(pane);
      },
    });
    this.images = this.newImages(host, boxes);
    this.stripsOnMap = new StripsOnMap(
      {
        project: () => host.project(),
        pane: () => this.mapPane,
        dragging: () => host.dragging(),
        switched: () => host.switched(),
      },
      stripFits,
      this.images.store,
    );
    this.invites = new PaneInvites(boxes.strip, boxes.map);
  }

  /** The strip and map images, their bars under the panes, the strip's pyramid drawn rectified on the map. */
  private newImages(host: PanesHost, boxes: PaneBoxes): ImageUi {
    const images = new ImageUi(
      {
        project: () => host.project(),
        run: (label, command) => host.run(label, command),
        say: (text, problem) => host.say(text, problem),
        beforePick: () => host.beforePick(),
        keeper: host.keeper,
        dropData: (files) => host.dropData(files),
      },
      this.strip.map,
      this.mapPane.map,
    );
    // The strip decoded (or gone): the rectified strip and the GeoTIFF item follow it, with no fit or edit needed.
    images.strip.onShown = (pyramid) => {
      this.mapPane.setStripImage(pyramid);
      host.stripShown();
    };
    this.mapPane.setStripImage(images.strip.pyramid());
    boxes.strip.after(images.stripBar);
    boxes.map.after(images.mapBar);
    return images;
  }

  /** The map pane for the current map setup. */
  get mapPane(): MapPane {
    return this.maps.pane;
  }

  /** Follow the project's map setup (a new kind of map: a new pane); true when it changed. */
  follow(project: Project): boolean {
    return this.maps.follow(project);
  }

  /** A layer switched on the toolbar: the strip's S, t frame, or one of the map pane's. */
  setLayer(name: "strip-frame" | MapLayerName, on: boolean): void {
    if (name === "strip-frame") this.strip.setFrameShown(on);
    else this.mapPane.setLayer(name, on);
  }

  /** The tool in use, on both panes' cursors. */
  showTool(tool: ToolName): void {
    for (const pane of [this.strip.map.getContainer(), this.mapPane.map.getContainer()]) {
      for (const t of Object.keys(TOOLS)) pane.classList.toggle(`unbend-tool-${t}`, t === tool);
    }
  }

  /**
   * Draw a project and its fit (`current`; none when refused, then `reference`, the last good one,
   * marked as such) on both panes, with the selection; the images follow the project.
   */
  draw(
    project: Project,
    current: Solution | undefined,
    reference: Solution | undefined,
    selected: ReadonlySet<string>,
    dragging: boolean,
  ): void {
    this.invites.render(project);
    this.images.sync(project);
    this.strip.draw(project, selected);
    this.mapPane.dragging = dragging;
    this.mapPane.currentLook = this.stripsOnMap.currentLook(project);
    this.mapPane.draw(project, current, selected, reference);
  }

  /** After a drop or an edit (not on a drag's frames): the other strips drawn, and the panes' zoom limits and framing follow the content. */
  followContent(project: Project): void {
    this.stripsOnMap.draw(project);
    this.strip.followContent(project);
    this.mapPane.followContent(project);
  }

  /** Stop for good: the images (and their worker), the other strips' following of them, both maps. */
  stop(): void {
    this.images.stop();
    this.stripsOnMap.dispose();
    this.strip.map.remove();
    this.mapPane.map.remove();
  }
}
