/** In an empty project, each pane says what to open there: the strip image, then the map, its units plainly shown. */
import type { Project } from "../../state";
import { el } from "../dom";
import { planarUnitName } from "../setup/units";

/** Nothing placed yet: no controls, no targets. */
const nothingPlaced = (p: Project) => p.controls.length === 0 && p.targets.length === 0;

/**
 * The invitations laid over the panes while a project is empty: the strip pane asks for the
 * strip image (a drop, or the picker below it); the map pane for a map image or a geographic
 * map, and says the map's kind and units. Each goes once its pane has what it asked for. Drops
 * pass through to the pane (the invitation takes no pointer events but its button's).
 */
export class PaneInvites {
  private readonly strip = el("div", { class: "unbend-invite", id: "strip-invite", role: "note" });
  private readonly map = el("div", { class: "unbend-invite", id: "map-invite", role: "note" });
  /** The map setup the map's invitation was written for. */
  private shownMap: Project["map"] | undefined;

  constructor(stripBox: HTMLElement, mapBox: HTMLElement) {
    this.strip.append(
      el("strong", {}, "Start with the strip image."),
      el("br"),
      "Drop the scan here, or ",
      el("label", { for: "open-strip-image", class: "unbend-file-label" }, "open strip image…"),
      el("br"),
      "PNG, JPEG, WebP or TIFF; it stays in this browser.",
    );
    stripBox.append(this.strip);
    mapBox.append(this.map);
  }

  render(p: Project): void {
    this.strip.hidden = p.strip.image !== undefined || !nothingPlaced(p);
    const m = p.map;
    this.map.hidden = !nothingPlaced(p) || m.kind !== "planar" || m.image !== undefined;
    if (this.map.hidden || m.kind !== "planar" || this.shownMap === m) return;
    this.shownMap = m;
    const units = `${planarUnitName(m, m.kmPerUnit)} (${m.kmPerUnit} km per unit)`;
    this.map.replaceChildren(
      el("strong", {}, "Then the map."),
      el("br"),
      "Drop a scanned map here (with its world file), or ",
      el("label", { for: "open-map-image", class: "unbend-file-label" }, "open map image…"),
      "; or choose a geographic map under the map.",
      el("br"),
      `This map is planar, in ${units}: change its units under the map.`,
    );
  }
}
