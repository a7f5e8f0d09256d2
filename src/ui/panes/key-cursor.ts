/** A keyboard cursor on a pane: arrows move a cross-hair, Enter or Space clicks there, + and − zoom about it. */
import L from "leaflet";

/** Screen pixels an arrow key moves the cursor, and with Shift. */
const CURSOR_STEP_PX = 4;
const CURSOR_STEP_PX_LARGE = 40;
/** The view follows the cursor once it comes this close to the pane's edge (screen pixels). */
const EDGE_PX = 24;
/** The key that takes the keyboard to the other pane (O for "other"; no tool has it). */
export const OTHER_PANE_KEY = "o";

const ARROWS: Readonly<Record<string, readonly [number, number]>> = {
  ArrowLeft: [-1, 0],
  ArrowRight: [1, 0],
  ArrowUp: [0, -1],
  ArrowDown: [0, 1],
};
const ZOOM_KEYS: Readonly<Record<string, number>> = { "+": 1, "=": 1, "-": -1, _: -1 };

/** What the cursor asks of its pane and of the tools. */
export interface CursorHost {
  /** Where `at` is, in the pane's own frame (the pointer readout shows it too). */
  describe(at: L.LatLng): string;
  /** What Enter at the cursor does with the current tool ("adds a target"), or undefined when nothing. */
  action(): string | undefined;
  /** Enter, before it clicks: true when the tools took it (a pending pair's predicted end accepted). */
  enter(): boolean;
  say(text: string): void;
  /** O: the keyboard goes to the other pane. */
  other(): void;
}

/**
 * A cross-hair on a pane, shown while the pane has the keyboard focus from the keyboard (a
 * click hides it: the pointer is then the cursor). Arrows move it a few screen pixels (Shift:
 * ten times as far) and the view follows it at the edges, so Leaflet's own arrow panning is
 * not used on the panes; Enter or Space does what a click there would (Enter on the pane of a
 * pair's placed end accepts its predicted counterpart instead); + and − zoom about it. Without
 * the cursor shown, Enter is left to the app (which accepts a prediction too).
 */
export class KeyCursor {
  private at: L.LatLng | undefined;
  private shown = false;
  /** A pointer was just pressed on the pane: the focus it brings is the pointer's, and shows no cursor. */
  private pressed = false;
  private readonly marker: L.Marker;
  private readonly listening = new AbortController();

  constructor(
    readonly map: L.Map,
    /** "strip" or "map", for what the status line says. */
    private readonly name: string,
    private readonly host: CursorHost,
  ) {
    this.marker = L.marker([0, 0], {
      icon: L.divIcon({ className: "unbend-key-cursor", html: "", iconSize: [24, 24], iconAnchor: [12, 12] }),
      interactive: false,
      keyboard: false,
      zIndexOffset: 1000,
    });
    const box = map.getContainer(),
      signal = this.listening.signal;
    box.addEventListener("keydown", (e) => this.onKey(e), { signal });
    // Tab into the pane shows the cursor; a click focuses the pane too, but then the pointer is the cursor.
    // (Chromium counts that focus as :focus-visible when a key was pressed last, so the press is tracked.)
    box.addEventListener("focus", () => !this.pressed && box.matches(":focus-visible") && this.show(), { signal });
    box.addEventListener("blur", () => this.hide(), { signal });
    box.addEventListener(
      "pointerdown",
      () => {
        this.pressed = true;
        this.hide();
        // The focus a press brings comes in the same task as the press; a timer runs after it.
        setTimeout(() => (this.pressed = false), 0);
      },
      { signal },
    );
  }

  /** Is the cursor on show (the pane has the keyboard)? */
  get active(): boolean {
    return this.shown;
  }

  /** Where the cursor is, when it has been placed. */
  get position(): L.LatLng | undefined {
    return this.at;
  }

  /** Stop listening (the pane's map is being replaced in the same container). */
  dispose(): void {
    this.listening.abort();
    this.marker.remove();
  }

  /** Put the cursor at `at` (a predicted counterpart), seen when the pane next has the keyboard. */
  moveTo(at: L.LatLng): void {
    this.at = at;
    if (this.shown) this.marker.setLatLng(at);
  }

  /** Give this pane the keyboard, its cursor shown. */
  takeKeyboard(): void {
    this.map.getContainer().focus();
    this.show();
  }

  private show(): void {
    if (!this.shown) {
      this.shown = true;
      if (!this.at || !this.map.getBounds().contains(this.at)) this.at = this.map.getCenter();
      this.marker.setLatLng(this.at).addTo(this.map);
      this.marker.getElement()?.setAttribute("aria-hidden", "true");
    }
    this.host.say(`${this.where()} Arrows move it (Shift: farther); ? lists the keys.`);
  }

  private hide(): void {
    this.shown = false;
    this.marker.remove();
  }

  /** The cursor's position, and what Enter does there. */
  private where(): string {
    const action = this.host.action();
    return `${this.name[0]!.toUpperCase()}${this.name.slice(1)} cursor at ${this.host.describe(this.at!)}${action ? `: Enter ${action}` : ""}.`;
  }

  private onKey(e: KeyboardEvent): void {
    if (e.target !== this.map.getContainer() || e.ctrlKey || e.metaKey || e.altKey) return;
    const arrow = ARROWS[e.key],
      zoom = ZOOM_KEYS[e.key];
    if (arrow) {
      if (!this.shown) this.show();
      this.step(
        arrow[0] * (e.shiftKey ? CURSOR_STEP_PX_LARGE : CURSOR_STEP_PX),
        arrow[1] * (e.shiftKey ? CURSOR_STEP_PX_LARGE : CURSOR_STEP_PX),
      );
    } else if (e.key === "Enter" || e.key === " ") {
      // Enter without the cursor is the app's (a pending pair's predicted end); Space shows the cursor.
      if (!this.shown) {
        if (e.key === "Enter") return;
        this.show();
      } else if (!(e.key === "Enter" && this.host.enter())) this.click(e);
    } else if (zoom !== undefined && this.shown) {
      this.map.setZoomAround(this.at!, this.map.getZoom() + zoom * (this.map.options.zoomDelta ?? 1), {
        animate: false,
      });
    } else if (e.key.toLowerCase() === OTHER_PANE_KEY && !e.shiftKey) {
      this.host.other();
    } else return;
    e.preventDefault();
    e.stopPropagation();
  }

  /** Move the cursor by (dx, dy) screen pixels; at the edge the view moves with it. */
  private step(dx: number, dy: number): void {
    const m = this.map,
      z = m.getZoom();
    // The view moved away from the cursor (a zoom, a fit to view, a drag): it starts again from the centre.
    if (!m.getBounds().contains(this.at!)) this.at = m.getCenter();
    // project/unproject, not latLngToContainerPoint: that rounds to whole pixels.
    const to = m.unproject(m.project(this.at!, z).add(L.point(dx, dy)), z);
    const p = m.latLngToContainerPoint(to),
      size = m.getSize();
    const over = (v: number, n: number) => (v < EDGE_PX ? v - EDGE_PX : v > n - EDGE_PX ? v - (n - EDGE_PX) : 0);
    const pan = L.point(over(p.x, size.x), over(p.y, size.y));
    if (pan.x || pan.y) m.panBy(pan, { animate: false });
    this.moveTo(to);
    this.host.say(this.where());
  }

  /** What a click at the cursor does: the pane's click listeners (the tools, selection) get it. */
  private click(e: KeyboardEvent): void {
    const m = this.map,
      at = this.at!;
    m.fire("click", {
      latlng: at,
      layerPoint: m.latLngToLayerPoint(at),
      containerPoint: m.latLngToContainerPoint(at),
      originalEvent: e,
    });
  }
}
