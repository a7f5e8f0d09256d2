/** The marker of a half-done point: a tool's pending point, a predicted counterpart, a floe's predicted place. */
import L from "leaflet";

/**
 * Over the markers it can overlap: Leaflet stacks a marker by its y on the pane plus this, and a
 * marker overlapping this one (a control lower down, over the word "predicted") is within a few
 * tens of pixels of its y. Below the keyboard cursor's 1000 (key-cursor.ts).
 */
const DOT_Z_OFFSET = 250;

/** A marker for a tool's half-done point (a DOM element, so it can be named and inspected), drawn over the controls. */
export function dot(at: L.LatLng, className: string, title: string, text = ""): L.Marker {
  const span = document.createElement("span");
  span.textContent = text;
  return L.marker(at, {
    icon: L.divIcon({ className, html: span, iconSize: [18, 18], iconAnchor: [9, 9] }),
    interactive: false,
    keyboard: false,
    zIndexOffset: DOT_Z_OFFSET,
    title,
    alt: title,
  });
}
