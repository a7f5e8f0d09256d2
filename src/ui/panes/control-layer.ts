/** Control markers on a pane: drag, select, nudge with the arrow keys. */
import L from "leaflet";
import type { ControlPair } from "../../state";
import { controlMarker } from "./pane";

/** Screen pixels an arrow key moves a focused control marker, and with Shift. */
const KEY_STEP_PX = 1;
const KEY_STEP_PX_LARGE = 10;
const ARROWS: Readonly<Record<string, readonly [number, number]>> = {
  ArrowLeft: [-1, 0],
  ArrowRight: [1, 0],
  ArrowUp: [0, -1],
  ArrowDown: [0, 1],
};

/** How a pane places a control, and what it calls itself in a marker's name. */
export interface Placement {
  /** "strip" or "map", for the markers' accessible names. */
  readonly where: string;
  at(c: ControlPair): L.LatLng;
}

/**
 * The draggable control markers of one pane, kept by id. sync() moves existing markers rather
 * than rebuilding them, so a marker being dragged is never torn down under the pointer.
 */
export class ControlLayer {
  private readonly markers = new Map<string, L.Marker>();
  private readonly group = L.layerGroup();
  private selected = new Set<string>();

  constructor(
    private readonly map: L.Map,
    private readonly place: Placement,
    private readonly onDrop: (id: string, at: L.LatLng) => void,
    private readonly onDrag?: (id: string, at: L.LatLng) => void,
    private readonly onClick?: (id: string, additive: boolean) => void,
  ) {
    this.group.addTo(map);
  }

  sync(controls: readonly ControlPair[], selected: ReadonlySet<string> = this.selected): void {
    this.selected = new Set(selected);
    const seen = new Set<string>();
    for (const c of controls) {
      seen.add(c.id);
      let m = this.markers.get(c.id);
      if (!m) {
        m = controlMarker(
          this.place.at(c),
          `control ${c.id} on the ${this.place.where}`,
          c.id,
          (at) => this.onDrop(c.id, at),
          this.onDrag ? (at) => this.onDrag!(c.id, at) : undefined,
        );
        m.on("click", (e: L.LeafletMouseEvent) => this.onClick?.(c.id, e.originalEvent.shiftKey));
        this.markers.set(c.id, m);
        this.group.addLayer(m);
        this.keyboard(c.id, m);
      } else {
        m.setLatLng(this.place.at(c));
      }
      const node = m.getElement();
      node?.classList.toggle("unbend-disabled", !c.enabled);
      node?.classList.toggle("unbend-selected", this.selected.has(c.id));
    }
    for (const [id, m] of this.markers) {
      if (!seen.has(id)) {
        this.group.removeLayer(m);
        this.markers.delete(id);
      }
    }
  }

  /** Arrow keys on a focused marker move it by a screen pixel (ten with Shift), each press a drop. */
  private keyboard(id: string, m: L.Marker): void {
    m.getElement()?.addEventListener("keydown", (e) => {
      const step = e.shiftKey ? KEY_STEP_PX_LARGE : KEY_STEP_PX;
      const d = ARROWS[e.key];
      if (!d || e.ctrlKey || e.metaKey || e.altKey) return;
      e.preventDefault();
      e.stopPropagation();
      // project/unproject, not latLngToContainerPoint: that rounds to whole pixels.
      const z = this.map.getZoom();
      this.onDrop(id, this.map.unproject(this.map.project(m.getLatLng(), z).add(L.point(d[0] * step, d[1] * step)), z));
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
