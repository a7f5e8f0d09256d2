/** The marker of a half-done point: a tool's pending point, a predicted counterpart, a floe's predicted place. */
import L from "leaflet";

/** A marker for a tool's half-done point (a DOM element, so it can be named and inspected). */
export function dot(at: L.LatLng, className: string, title: string, text = ""): L.Marker {
  const span = document.createElement("span");
  span.textContent = text;
  return L.marker(at, {
    icon: L.divIcon({ className, html: span, iconSize: [18, 18], iconAnchor: [9, 9] }),
    interactive: false,
    keyboard: false,
    title,
    alt: title,
  });
}
