import L from "leaflet";
import type { Control } from "../geometry";
import type { Frame } from "./project";
import { controlMarker, ll } from "./pane";

/** Screen pixels an arrow key moves a focused control marker, and with Shift. */
const KEY_STEP_PX = 1;
const KEY_STEP_PX_LARGE = 10;
const ARROWS: Readonly<Record<string, readonly [number, number]>> = { ArrowLeft: [-1, 0], ArrowRight: [1, 0], ArrowUp: [0, -1], ArrowDown: [0, 1] };

/** Where a control sits in a frame: (S, t) on the strip, (X, Y) on the map. */
const position = (c: Control, frame: Frame): [number, number] => (frame === "strip" ? [c.S, c.t] : [c.X, c.Y]);

/**
 * The draggable control markers of one pane, kept by id. sync() moves existing markers rather
 * than rebuilding them, so a marker being dragged is never torn down under the pointer.
 */
export class ControlLayer {
  private readonly markers = new Map<string, L.Marker>();
  private readonly group = L.layerGroup();

  constructor(
    private readonly map: L.Map,
    private readonly frame: Frame,
    private readonly onDrop: (id: string, x: number, y: number) => void,
    private readonly onDrag?: (id: string, x: number, y: number) => void,
  ) {
    this.group.addTo(map);
  }

  sync(controls: readonly Control[]): void {
    const seen = new Set<string>();
    for (const c of controls) {
      seen.add(c.id);
      const [x, y] = position(c, this.frame);
      let m = this.markers.get(c.id);
      if (!m) {
        const where = this.frame === "strip" ? "strip" : "map";
        m = controlMarker(ll(x, y), `control ${c.id} on the ${where}`, c.id,
          (nx, ny) => this.onDrop(c.id, nx, ny),
          this.onDrag ? (nx, ny) => this.onDrag!(c.id, nx, ny) : undefined);
        this.markers.set(c.id, m);
        this.group.addLayer(m);
        this.keyboard(c.id, m);
      } else {
        m.setLatLng(ll(x, y));
      }
      m.getElement()?.classList.toggle("unbend-disabled", c.enabled === false);
    }
    for (const [id, m] of this.markers) {
      if (!seen.has(id)) {
        this.group.removeLayer(m);
        this.markers.delete(id);
      }
    }
  }

  /** Arrow keys on a focused marker move it by a pixel (ten with Shift), each press a drop. */
  private keyboard(id: string, m: L.Marker): void {
    m.getElement()?.addEventListener("keydown", (e) => {
      const step = e.shiftKey ? KEY_STEP_PX_LARGE : KEY_STEP_PX;
      const d = ARROWS[e.key];
      if (!d || e.ctrlKey || e.metaKey || e.altKey) return;
      e.preventDefault();
      e.stopPropagation();
      // project/unproject, not latLngToContainerPoint: that rounds to whole pixels.
      const z = this.map.getZoom();
      const q = this.map.unproject(this.map.project(m.getLatLng(), z).add(L.point(d[0] * step, d[1] * step)), z);
      this.onDrop(id, q.lng, q.lat);
    });
  }

  /** Centre the pane on control `id`, keeping the zoom. */
  centre(id: string): void {
    const m = this.markers.get(id);
    if (m) this.map.panTo(m.getLatLng(), { animate: false });
  }

  /** The marker's element, for tests and focus. */
  element(id: string): HTMLElement | undefined {
    return this.markers.get(id)?.getElement();
  }
}
