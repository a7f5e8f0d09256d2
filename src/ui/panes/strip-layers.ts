/** The strips on the map pane: the current strip and the others rectified, and every strip's footprint. */
import type { Pyramid } from "../image/messages";
import type { Solution } from "../fit/fitting";
import { footprint, type Outlined } from "../overlay/footprint";
import { Footprints } from "../overlay/footprints";
import { RectifiedLayer, type RectifiedInput } from "../overlay/rectified-layer";
import { STRIP_PALETTE } from "../overlay/strip-colours";
import { stripOutlined } from "../overlay/strip-input";
import type { MapLayerName } from "./fitted-layers";
import type { MapView } from "./map-view";

/** The current strip's footprint before the app gives it a colour (the palette's first). */
const CURRENT_COLOUR = STRIP_PALETTE[0]!;

/** The Leaflet pane of the rectified strip: over the tiles and the map image, under the grid and everything fitted. */
export const RECTIFIED_PANE = "unbend-rectified";
/** The other strips rectified: under the current one's. */
export const OTHERS_PANE = "unbend-rectified-others";
/** Every strip's footprint: over the rectified strips and the grid, under everything fitted. */
export const FOOTPRINTS_PANE = "unbend-footprints";

/** A strip drawn on the map: what its outlines take, with its image's pyramid when it has one decoded. */
export type StripOutlined = Outlined & { readonly pyramid?: Pyramid };

/** A strip other than the current one, as the map draws it: its id, colour, and outlines' input. */
export interface OtherStrip {
  readonly id: string;
  readonly colour: string;
  readonly outlined: StripOutlined;
}

/** How the current strip is drawn: its id, its colour, and whether it is shown (the strips' switches). */
export interface CurrentLook {
  readonly id: string;
  readonly colour: string;
  readonly shown: boolean;
  /** The project has other strips: a strip without an image is outlined too, to tell where it lies among them. */
  readonly several: boolean;
}

const hasImage = (o: StripOutlined): o is RectifiedInput => o.pyramid !== undefined;

/** The strips rectified and outlined on the map, through `view`, as the "rectified" toggle of `shown` says. */
export class StripLayers {
  /** The strip drawn through the current fit, and the strip's image (its pyramid) once it is there. */
  readonly rectified = new RectifiedLayer(RECTIFIED_PANE);
  image: Pyramid | undefined;
  /** The other strips rectified, each through its own fit (set by the app, not in a drag's frames). */
  readonly others = new RectifiedLayer(OTHERS_PANE, { legend: false, className: "unbend-rectified-others" });
  /** Every strip's footprint: the current one's follows each fit, the others' are set with them. */
  readonly footprints: Footprints;
  private otherStrips: readonly OtherStrip[] = [];
  /** The current strip's colour and switch (set by the app before each draw). */
  currentLook: CurrentLook | undefined;
  /** A drag's frames are drawn (the rectified strip roughly; the drop draws it exact). */
  dragging = false;

  constructor(
    private readonly view: MapView,
    private readonly shown: Readonly<Record<MapLayerName, boolean>>,
  ) {
    this.footprints = new Footprints(view.map, FOOTPRINTS_PANE);
  }

  /** The other strips to draw (each in its colour, the first under the later ones, all under the current one). */
  setOthers(strips: readonly OtherStrip[]): void {
    const was = this.otherStrips;
    const same = (a: OtherStrip, b: OtherStrip | undefined) =>
      a.id === b?.id && a.colour === b.colour && a.outlined === b.outlined;
    if (strips.length === was.length && strips.every((s, i) => same(s, was[i]))) return;
    this.otherStrips = strips;
    this.drawOthers();
  }

  /** The other strips drawn again (the "rectified" toggle changed). */
  drawOthers(): void {
    const strips = this.shown.rectified ? this.otherStrips : [];
    this.others.setAll(strips.map((s) => s.outlined).filter(hasImage));
    this.footprints.setOthers(strips.map((s) => ({ id: s.id, colour: s.colour, outline: footprint(s.outlined) })));
  }

  /** Every rectified strip's opacity, 0 to 1 (the slider's). */
  setOpacity(opacity: number): void {
    this.rectified.setOpacity(opacity);
    this.others.setOpacity(opacity);
  }

  /**
   * The current strip through this fit (strip pixels -> S, t -> planar X, Y -> the pane's world
   * pixels at zoom 0), with its image when it is decoded; undefined when it is not drawn.
   */
  currentOutlined(solution: Solution): StripOutlined | undefined {
    const look = this.currentLook;
    if (!this.shown.rectified || look?.shown === false || (!this.image && !look?.several)) return undefined;
    const { fit, derived } = solution;
    return stripOutlined(
      { fit, strip: derived.strip, map: derived.map, controls: derived.controls, targetT: derived.targetT },
      this.view.paneWorld(),
      this.image,
    );
  }

  /** The current strip's rectified image and footprint (none: undefined). */
  drawCurrent(outlined: StripOutlined | undefined): void {
    this.rectified.set(outlined && hasImage(outlined) ? outlined : undefined, this.dragging);
    const look = this.currentLook;
    this.footprints.setCurrent(
      outlined && { id: look?.id ?? "", colour: look?.colour ?? CURRENT_COLOUR, outline: footprint(outlined) },
    );
  }
}
