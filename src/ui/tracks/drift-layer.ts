/** Drift arrows on the map pane: one per leg, from a floe's first sighting to its next, the speed on hover. */
import L from "leaflet";
import { wrapNear } from "../../crs";
import type { Fix, Leg, LegError, Tracks } from "../../tracks";
import { ll } from "../panes/pane";
import { arrowShape, HEAD_LENGTH_PX, HEAD_PATH, HEAD_WIDTH_PX } from "./arrow-shape";
import { legKey, legLines, legName } from "./leg-text";

const SVG_NS = "http://www.w3.org/2000/svg";
/**
 * The head's box, screen pixels: its tip at the centre, so Leaflet places the tip on the leg's end;
 * 24 px at least, WCAG 2.2's smallest target (2.5.8).
 */
const HEAD_BOX_PX = Math.max(24, 2 * HEAD_LENGTH_PX);

/** One leg's arrow: the shaft (an SVG path), the head (a focusable marker), and the group the hover text is bound to. */
interface Arrow {
  readonly key: string;
  /** The leg as last given, and what its arrow says (kept with the arrow across redraws). */
  leg: Leg;
  lines: readonly string[];
  readonly shaft: L.Polyline;
  readonly head: L.Marker;
  /** The head's drawing, rotated to the leg's direction on screen. */
  readonly svg: SVGSVGElement;
  readonly group: L.FeatureGroup;
}

/** The head's drawing: a triangle pointing right with its tip at the box's centre. */
function headSvg(): SVGSVGElement {
  const svg = document.createElementNS(SVG_NS, "svg");
  const half = HEAD_BOX_PX / 2;
  svg.setAttribute("viewBox", `${-half} ${-half} ${HEAD_BOX_PX} ${HEAD_BOX_PX}`);
  svg.setAttribute("width", String(HEAD_BOX_PX));
  svg.setAttribute("height", String(HEAD_BOX_PX));
  svg.setAttribute("aria-hidden", "true");
  const path = document.createElementNS(SVG_NS, "path");
  path.setAttribute("d", HEAD_PATH);
  // A leg of no motion has no direction: a dot instead of the triangle (see unbend-drift-still).
  const dot = document.createElementNS(SVG_NS, "circle");
  dot.setAttribute("r", String(HEAD_WIDTH_PX / 2));
  svg.append(path, dot);
  return svg;
}

/** The hover text, a line each, put in through textContent. */
function tipElement(lines: readonly string[]): HTMLElement {
  const box = document.createElement("div");
  for (const line of lines) {
    const div = document.createElement("div");
    div.textContent = line;
    box.append(div);
  }
  return box;
}

/**
 * Every leg of every track as an arrow in the map pane's coordinates: a planar map's X, Y as they
 * are (L.CRS.Simple), a geographic map's sightings at their lon/lat (web Mercator; each arrow's
 * end wrapped next to its start, its start next to the view's centre). The head has a fixed size
 * on screen and its tip on the later sighting; the shaft is redrawn to meet it after each zoom.
 * The heads are markers: Tab reaches each, its name says the floe, speed and direction, focus or
 * hover shows the full text, and Enter or a click selects the leg.
 */
export class DriftLayer {
  private readonly group = L.layerGroup();
  /** The shafts as SVG, so they can be inspected. */
  private readonly renderer = L.svg();
  /** The arrows in leg order, kept by legKey across redraws (so a focused head stays focused). */
  private arrows: Arrow[] = [];
  private readonly byKey = new Map<string, Arrow>();
  private map: L.Map | undefined;
  private shown = true;
  private selected: string | undefined;
  private geographic = false;
  private readonly replace = () => this.place();

  constructor(private readonly onSelect: (key: string) => void) {}

  /** Draw on `map` (a map pane rebuilt for a new kind of map takes the arrows over). */
  attach(map: L.Map): void {
    if (this.map === map) return;
    this.map?.off("zoomend viewreset moveend", this.replace);
    this.group.remove();
    this.map = map;
    map.on("zoomend viewreset moveend", this.replace);
    if (this.shown) this.group.addTo(map);
    this.place();
  }

  /** The legs to draw (undefined: none), with their errors against the truth for the hover text. */
  set(tracks: Tracks | undefined, errors: ReadonlyMap<Leg, LegError> = new Map()): void {
    this.geographic = tracks?.geographic ?? false;
    // A geographic fix always has its lon/lat (buildTracks); one without could not be placed.
    const placeable = (f: Fix) => !this.geographic || (Number.isFinite(f.lon) && Number.isFinite(f.lat));
    const legs = (tracks?.tracks ?? []).flatMap((t) => t.legs).filter((l) => placeable(l.from) && placeable(l.to));
    const seen = new Set<string>();
    this.arrows = legs.map((leg) => {
      const key = legKey(leg);
      seen.add(key);
      let a = this.byKey.get(key);
      if (!a) {
        this.byKey.set(key, (a = this.arrow(key, leg)));
        this.group.addLayer(a.group);
      }
      this.describe(a, leg, errors.get(leg));
      return a;
    });
    for (const [key, a] of this.byKey) {
      if (seen.has(key)) continue;
      this.group.removeLayer(a.group);
      this.byKey.delete(key);
    }
    this.place();
    this.select(this.selected);
  }

  /** Show or hide the arrows (the toolbar's switch). */
  setShown(on: boolean): void {
    this.shown = on;
    if (on && this.map) {
      this.group.addTo(this.map);
      this.place();
      this.select(this.selected);
    } else this.group.remove();
  }

  /** Mark one leg's arrow (by legKey) as selected, or none. */
  select(key: string | undefined): void {
    this.selected = key;
    for (const a of this.arrows) {
      const on = a.key === key;
      a.head.getElement()?.classList.toggle("unbend-selected", on);
      a.shaft.getElement()?.classList.toggle("unbend-selected", on);
      if (on && this.map?.hasLayer(a.shaft)) a.shaft.bringToFront();
    }
  }

  /** A leg's arrow, both ends, in the pane's coordinates (for panning to it). */
  endsOf(key: string): [L.LatLng, L.LatLng] | undefined {
    const a = this.arrows.find((x) => x.key === key);
    if (!a || !this.map) return undefined;
    const from = this.at(a.leg.from, this.map.getCenter().lng);
    return [from, this.at(a.leg.to, from.lng)];
  }

  /** The head's element of a leg, for tests and focus. */
  element(key: string): HTMLElement | undefined {
    return this.arrows.find((a) => a.key === key)?.head.getElement();
  }

  /** What the arrow says for this leg: its name and its hover text. */
  private describe(a: Arrow, leg: Leg, error: LegError | undefined): void {
    a.leg = leg;
    a.lines = legLines(leg, this.geographic, error);
    a.head.getElement()?.setAttribute("aria-label", legName(leg));
  }

  private arrow(key: string, leg: Leg): Arrow {
    const shaft = L.polyline([], {
      renderer: this.renderer,
      className: "unbend-drift-shaft",
      color: "#0a3069",
      weight: 2,
      bubblingMouseEvents: false,
    });
    const svg = headSvg();
    const head = L.marker([0, 0], {
      icon: L.divIcon({
        className: "unbend-drift-head",
        html: svg,
        iconSize: [HEAD_BOX_PX, HEAD_BOX_PX],
        iconAnchor: [HEAD_BOX_PX / 2, HEAD_BOX_PX / 2],
      }),
      keyboard: true,
      autoPanOnFocus: false,
    });
    head.on("add", () => {
      const node = head.getElement()!;
      node.setAttribute("aria-label", legName(a.leg));
      node.dataset.leg = key;
      node.addEventListener("keydown", (e) => {
        if (e.key !== "Enter" || e.ctrlKey || e.metaKey || e.altKey) return;
        e.preventDefault();
        e.stopPropagation();
        this.onSelect(key);
      });
    });
    const group = L.featureGroup([shaft, head]).bindTooltip(() => tipElement(a.lines), {
      className: "unbend-drift-tip",
      direction: "top",
      offset: [0, -HEAD_LENGTH_PX],
    });
    group.on("click", () => this.onSelect(key));
    const a: Arrow = { key, leg, lines: [], shaft, head, svg, group };
    return a;
  }

  /** A sighting in the pane's coordinates (longitude within 180° of `lonRef` on a geographic map). */
  private at(f: Fix, lonRef: number): L.LatLng {
    if (!this.geographic) return ll(f.X, f.Y);
    return L.latLng(f.lat ?? NaN, wrapNear(f.lon ?? NaN, lonRef));
  }

  /** Each arrow's ends for the current view: the shaft to the head's base, the head turned along the leg. */
  private place(): void {
    const map = this.map;
    if (!map || !this.shown || !this.arrows.length) return;
    const z = map.getZoom(),
      lonRef = map.getCenter().lng;
    for (const a of this.arrows) {
      const from = this.at(a.leg.from, lonRef),
        to = this.at(a.leg.to, from.lng);
      // project/unproject, not latLngToContainerPoint: that rounds to whole pixels.
      const p = map.project(from, z),
        q = map.project(to, z);
      const shape = arrowShape([p.x, p.y], [q.x, q.y]);
      const end = shape.shaftEnd && map.unproject(L.point(shape.shaftEnd[0], shape.shaftEnd[1]), z);
      a.shaft.setLatLngs(end ? [from, end] : []);
      a.head.setLatLng(to);
      a.svg.style.transform = shape.angleDeg === undefined ? "" : `rotate(${shape.angleDeg}deg)`;
      a.svg.classList.toggle("unbend-drift-still", shape.angleDeg === undefined);
    }
  }
}
