import L from "leaflet";
import { ControlLayer } from "./control-layer";
import { boxAround, type Box } from "./extent";
import type { Solution } from "./fitting";
import type { Project } from "./project";
import { fitTo, gridLayer, gridStep, label, ll, simpleMap } from "./pane";

/**
 * The strip in its own frame: x = S along track, y = t across track, t positive to the left
 * of the flight, which is up on screen. Shows an S/t grid, the flight line t = 0, the controls
 * (draggable) and the targets.
 */
export class StripPane {
  readonly map: L.Map;
  readonly controls: ControlLayer;
  private readonly targets = L.layerGroup();
  readonly box: Box;

  constructor(container: HTMLElement, project: Project, onDrop: (id: string, S: number, t: number) => void, onDrag?: (id: string, S: number, t: number) => void) {
    this.map = simpleMap(container);
    this.box = boxAround([...project.controls, ...project.targets].map((p) => [p.S, p.t]));
    const { x0, x1, y0, y1 } = this.box;
    // A view first: the renderers need one before the first layer.
    fitTo(this.map, x0, x1, y0, y1);
    gridLayer(x0, x1, y0, y1, gridStep(Math.max(x1 - x0, y1 - y0)), "S", "t").addTo(this.map);
    L.polyline([ll(x0, 0), ll(x1, 0)], { color: "#0b6bcb", weight: 2, interactive: false }).addTo(this.map);
    label(ll(x1, 0), "flight line t = 0 →", "unbend-line-label").addTo(this.map);
    this.targets.addTo(this.map);
    this.controls = new ControlLayer(this.map, "strip", onDrop, onDrag);
  }

  /** Draw the project's controls and targets (the strip needs no fit to draw them). */
  draw(project: Project, _solution: Solution | undefined): void {
    this.controls.sync(project.controls);
    this.targets.clearLayers();
    for (const p of project.targets) {
      this.targets.addLayer(L.circleMarker(ll(p.S, p.t), { radius: 4, color: "#b3261e", weight: 1.5, fillOpacity: 0.6, interactive: false }));
      this.targets.addLayer(label(ll(p.S, p.t), p.id, "unbend-target-label"));
    }
  }
}
