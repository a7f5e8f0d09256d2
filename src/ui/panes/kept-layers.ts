/**
 * Lines and labels kept from one drawing to the next by a key, their points (or place and text)
 * changed in place: a drag's frames made every path, residual and label again, about a tenth of
 * a frame in SVG elements made and removed (docs/overlay.md, "Drag frames").
 */
import L from "leaflet";
import { label } from "./pane";

export class KeptLayers {
  readonly group = L.layerGroup();
  private readonly kept = new Map<string, L.Polyline | L.Marker>();
  private readonly drawn = new Set<string>();

  /** A drawing starts: what it does not draw again before `done` goes. */
  begin(): void {
    this.drawn.clear();
  }

  /** The line under `key` through `at` (a line keeps the style it was made with: one key, one style). */
  line(key: string, at: L.LatLng[], style: L.PolylineOptions): void {
    this.drawn.add(key);
    const kept = this.kept.get(key);
    if (kept instanceof L.Polyline) {
      kept.setLatLngs(at);
      return;
    }
    this.make(key, L.polyline(at, style));
  }

  /** The label under `key` at `at` saying `text` (one key, one class). */
  label(key: string, at: L.LatLng, text: string, className: string): void {
    this.drawn.add(key);
    const kept = this.kept.get(key);
    if (kept instanceof L.Marker) {
      kept.setLatLng(at);
      // The icon's html is the label's span itself (pane.ts, label).
      const span = (kept.options.icon?.options as L.DivIconOptions | undefined)?.html;
      if (span instanceof HTMLElement && span.textContent !== text) span.textContent = text;
      return;
    }
    this.make(key, label(at, text, className));
  }

  /** The drawing is over: what it did not draw goes. */
  done(): void {
    for (const [key, layer] of this.kept)
      if (!this.drawn.has(key)) {
        this.group.removeLayer(layer);
        this.kept.delete(key);
      }
  }

  clear(): void {
    this.group.clearLayers();
    this.kept.clear();
  }

  private make(key: string, layer: L.Polyline | L.Marker): void {
    this.kept.get(key)?.remove();
    this.kept.set(key, layer);
    this.group.addLayer(layer);
  }
}
