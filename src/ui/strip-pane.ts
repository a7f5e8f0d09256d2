import L from "leaflet";
import { ControlLayer } from "./control-layer";
import { boxAround, type Box } from "./extent";
import type { Solution } from "./fitting";
import type { Project } from "./project";
import { PointsLayer } from "./points-layer";
import { LABEL_LIMIT } from "./limits";
import { coordinateReadout, fitTo, gridLayer, gridStep, label, ll, simpleMap } from "./pane";

/**
 * The strip in its own frame: x = S along track, y = t across track, t positive to the left
 * of the flight, which is up on screen. Shows an S/t grid, the flight line t = 0, the controls
 * (draggable) and the targets.
 */
export class StripPane {
  readonly map: L.Map;
  readonly controls: ControlLayer;
  private readonly targets = new PointsLayer({ color: "#b3261e", radius: 4 });
  private readonly labels = L.layerGroup();
  readonly box: Box;
  /** The targets last drawn: they change only by command, not while a control is dragged. */
  private drawn: Project["targets"] | undefined;

  constructor(container: HTMLElement, project: Project, onDrop: (id: string, S: number, t: number) => void, onDrag?: (id: string, S: number, t: number) => void) {
    this.map = simpleMap(container);
    coordinateReadout(this.map, "S", "t");
    this.box = boxAround([...project.controls, ...project.targets].map((p) => [p.S, p.t]));
    const { x0, x1, y0, y1 } = this.box;
    // A view first: the renderers need one before the first layer.
    fitTo(this.map, x0, x1, y0, y1);
    gridLayer(x0, x1, y0, y1, gridStep(Math.max(x1 - x0, y1 - y0)), "S", "t").addTo(this.map);
    L.polyline([ll(x0, 0), ll(x1, 0)], { color: "#0b6bcb", weight: 2, interactive: false }).addTo(this.map);
    label(ll(x1, 0), "flight line t = 0 →", "unbend-line-label").addTo(this.map);
    this.targets.addTo(this.map);
    this.labels.addTo(this.map);
    this.controls = new ControlLayer(this.map, "strip", onDrop, onDrag);
  }

  /** Draw the project's controls and targets (the strip needs no fit to draw them). */
  draw(project: Project, _solution: Solution | undefined): void {
    this.controls.sync(project.controls);
    if (project.targets === this.drawn) return;
    this.drawn = project.targets;
    const xy = new Float64Array(2 * project.targets.length);
    project.targets.forEach((p, i) => {
      xy[2 * i] = p.S;
      xy[2 * i + 1] = p.t;
    });
    this.targets.setData(xy);
    this.labels.clearLayers();
    if (project.targets.length <= LABEL_LIMIT) {
      for (const p of project.targets) this.labels.addLayer(label(ll(p.S, p.t), p.id, "unbend-target-label"));
    }
  }
}
