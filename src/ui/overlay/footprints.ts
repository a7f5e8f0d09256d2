/**
 * The strips' footprints on the map pane: each strip's drawn part outlined through its fit, in the
 * strip's colour, as SVG (so a test can read the vertices). The current strip's line is solid and
 * thicker, and on top; the others' are dashed, so that the current one stands out without its colour.
 */
import L from "leaflet";
import type { Pt } from "./frame";

/** The current strip's line, CSS pixels wide; the others' are thinner (and dashed). */
const CURRENT_WEIGHT = 3;
const OTHER_WEIGHT = 2;
const OTHER_DASH = "7 4";

/** One footprint: its strip, its colour, its outline in world pixels at zoom 0. */
export interface FootprintDrawn {
  readonly id: string;
  readonly colour: string;
  readonly outline: readonly Pt[];
}

interface Shown {
  readonly polygon: L.Polygon;
  outline: readonly Pt[];
  colour: string;
}

/** Every strip's footprint, in one SVG renderer in its own pane: the current strip's and the others', each set on its own. */
export class Footprints {
  private readonly renderer: L.Renderer;
  private readonly others = new Map<string, Shown>();
  private current: (Shown & { id: string }) | undefined;

  constructor(
    private readonly map: L.Map,
    pane: string,
  ) {
    this.renderer = L.svg({ pane });
  }

  /** The current strip's footprint (undefined: none), redrawn in a drag's frames. */
  setCurrent(f: FootprintDrawn | undefined): void {
    if (!f || f.outline.length < 3) {
      this.current?.polygon.remove();
      this.current = undefined;
      return;
    }
    if (this.current?.id === f.id) return this.update(this.current, f);
    this.current?.polygon.remove();
    this.current = { id: f.id, ...this.shown(f, true) };
    this.current.polygon.bringToFront();
  }

  /** The other strips' footprints, the first drawn first (under the later ones, all under the current one). */
  setOthers(list: readonly FootprintDrawn[]): void {
    const wanted = new Set(list.filter((f) => f.outline.length >= 3).map((f) => f.id));
    for (const [id, s] of this.others)
      if (!wanted.has(id)) {
        s.polygon.remove();
        this.others.delete(id);
      }
    for (const f of list) {
      if (!wanted.has(f.id)) continue;
      const s = this.others.get(f.id);
      if (s) this.update(s, f);
      else this.others.set(f.id, this.shown(f, false));
      this.others.get(f.id)!.polygon.bringToFront();
    }
    this.current?.polygon.bringToFront();
  }

  /** The pane positions of world pixels at zoom 0. */
  private latLngs(outline: readonly Pt[]): L.LatLng[] {
    return outline.map(([x, y]) => this.map.unproject([x, y], 0));
  }

  private shown(f: FootprintDrawn, current: boolean): Shown {
    const polygon = L.polygon(this.latLngs(f.outline), {
      renderer: this.renderer,
      color: f.colour,
      weight: current ? CURRENT_WEIGHT : OTHER_WEIGHT,
      ...(current ? {} : { dashArray: OTHER_DASH }),
      fill: false,
      interactive: false,
      // Every vertex kept: a test reads them against the fit.
      smoothFactor: 0,
      className: current ? "unbend-footprint unbend-footprint-current" : "unbend-footprint",
    }).addTo(this.map);
    polygon.getElement()?.setAttribute("data-strip", f.id);
    return { polygon, outline: f.outline, colour: f.colour };
  }

  private update(s: Shown, f: FootprintDrawn): void {
    if (s.outline !== f.outline) s.polygon.setLatLngs(this.latLngs(f.outline));
    if (s.colour !== f.colour) s.polygon.setStyle({ color: f.colour });
    s.outline = f.outline;
    s.colour = f.colour;
  }
}
