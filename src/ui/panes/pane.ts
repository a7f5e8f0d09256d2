/** What both panes share: the Leaflet map, fitting the view to content, layers by name. */
import L from "leaflet";
import { gridLines } from "./grid";
import "leaflet/dist/leaflet.css";
import { declutter } from "./declutter";

export { gridLines, gridStep } from "./grid";

/** Padding around the content when a pane fits its bounds, in screen pixels. */
export const FIT_PADDING_PX = 24;

/** A planar Leaflet map (L.CRS.Simple: lng = x to the right, lat = y up). No tiles, no network. */
export function simpleMap(container: HTMLElement): L.Map {
  const map = L.map(container, {
    crs: L.CRS.Simple,
    zoomSnap: 0.25,
    minZoom: -4,
    maxZoom: 8,
    attributionControl: false,
    renderer: L.canvas(),
  });
  declutter(map);
  return map;
}

/** A pane's coordinate readout: its box, and `show`, which writes a position there (the keyboard cursor's) and returns the text. */
export interface Readout {
  readonly element: HTMLElement;
  show(at: L.LatLng): string;
}

/**
 * Where the pointer is, in the pane's own frame (as `format` writes it), bottom left; blank
 * when the pointer leaves. Text through textContent.
 */
export function coordinateReadout(map: L.Map, format: (at: L.LatLng) => string): Readout {
  const box = document.createElement("div");
  box.className = "unbend-readout";
  box.setAttribute("aria-live", "off");
  const control = new L.Control({ position: "bottomleft" });
  control.onAdd = () => box;
  control.addTo(map);
  map.on("mousemove", (e: L.LeafletMouseEvent) => {
    box.textContent = format(e.latlng);
  });
  map.on("mouseout", () => {
    box.textContent = "";
  });
  return {
    element: box,
    show: (at) => (box.textContent = format(at)),
  };
}

/** The planar point (x, y) as a Leaflet LatLng on a CRS.Simple map. */
export const ll = (x: number, y: number): L.LatLng => L.latLng(y, x);

/** Fit the view to [x0, x1] x [y0, y1]. */
export function fitTo(map: L.Map, x0: number, x1: number, y0: number, y1: number): void {
  map.fitBounds(L.latLngBounds(ll(x0, y0), ll(x1, y1)), { padding: [FIT_PADDING_PX, FIT_PADDING_PX], animate: false });
}

/**
 * A grid over [x0, x1] x [y0, y1] with labelled lines every `step`, in the map's canvas renderer
 * (of `pane`, if given). `xName` and `yName` label the axes (e.g. "S" and "t").
 */
export function gridLayer(
  x0: number,
  x1: number,
  y0: number,
  y1: number,
  step: number,
  xName: string,
  yName: string,
  pane?: string,
): L.LayerGroup {
  const g = L.layerGroup();
  const style = { color: "#9aa5b1", weight: 0.6, interactive: false, ...(pane ? { pane } : {}) } as const;
  for (const x of gridLines(x0, x1, step)) {
    g.addLayer(L.polyline([ll(x, y0), ll(x, y1)], style));
    g.addLayer(label(ll(x, y0), `${xName} ${round(x)}`, "unbend-grid-label unbend-grid-label-x"));
  }
  for (const y of gridLines(y0, y1, step)) {
    g.addLayer(L.polyline([ll(x0, y), ll(x1, y)], style));
    g.addLayer(label(ll(x0, y), `${yName} ${round(y)}`, "unbend-grid-label unbend-grid-label-y"));
  }
  return g;
}

const round = (v: number) => String(Number(v.toPrecision(6)));

/** A non-interactive text label at a point. The text goes in through textContent. */
export function label(at: L.LatLng, text: string, className: string): L.Marker {
  const span = document.createElement("span");
  span.textContent = text;
  return L.marker(at, {
    icon: L.divIcon({ className, html: span, iconSize: [0, 0] }),
    interactive: false,
    keyboard: false,
  });
}

/**
 * A draggable control marker with an accessible name (title, role=button). `onDrop` gets the
 * new position when the drag ends, `onDrag` while it moves.
 */
export function controlMarker(
  at: L.LatLng,
  title: string,
  text: string,
  onDrop: (at: L.LatLng) => void,
  onDrag?: (at: L.LatLng) => void,
): L.Marker {
  const span = document.createElement("span");
  span.textContent = text;
  // The title names the button; the letter inside is only what the eye reads.
  span.setAttribute("aria-hidden", "true");
  const m = L.marker(at, {
    icon: L.divIcon({ className: "unbend-control", html: span, iconSize: [18, 18], iconAnchor: [9, 9] }),
    title,
    draggable: true,
    autoPan: false,
  });
  m.on("dragend", () => onDrop(m.getLatLng()));
  if (onDrag) m.on("drag", () => onDrag(m.getLatLng()));
  return m;
}
