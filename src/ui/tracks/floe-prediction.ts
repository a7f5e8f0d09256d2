/** A floe picked on one strip, predicted on a strip of another time: a dashed ring where the drift nearby carries it; Enter accepts. */
import L from "leaflet";
import { parseInstant, predictDrift, PREDICT_RADIUS_KM, type DriftPrediction, type Leg } from "../../tracks";
import { putView, viewOf, type PaneView } from "../panes/framing";
import { px } from "../panes/strip-pane";
import { dot } from "../tools/dot";

/** The floe as it was picked: its id, its strip and that strip's time there, its planar map position. */
export interface FloePick {
  readonly floe: string;
  readonly strip: string;
  readonly time: string;
  readonly X: number;
  readonly Y: number;
}

/** The strip to predict it on: its id and time, and (when the strip pane shows it) its fit's map -> strip pixel. */
export interface PredictOn {
  readonly strip: string;
  readonly time: string;
  toPixel?(X: number, Y: number): readonly [number, number] | undefined;
}

/** A prediction on show: where the floe is expected on the other strip, and how that was found. */
export interface PredictedFloe {
  readonly floe: string;
  readonly strip: string;
  readonly time: string;
  /** Planar map position, map frame units. */
  readonly X: number;
  readonly Y: number;
  /** On the strip pane, when `toPixel` was given and places it. */
  readonly pixel?: readonly [number, number];
  readonly drift: DriftPrediction;
}

/** What the prediction asks of the app. */
export interface PredictionHost {
  say(text: string, problem?: boolean): void;
  /** Enter: the person takes the prediction (the app adds the sighting there). */
  accepted(p: PredictedFloe): void;
}

/**
 * The floe prediction on the panes, as the control pair tool's predicted counterpart: a dashed
 * ring on the map (and on the strip pane, when it shows the other strip), each pane panned to its
 * ring when the ring is out of its view and the page scrolled to the map's when it is off screen
 * (the person may be down at the targets table), the status line saying how it was found; Enter
 * takes it, Esc drops it and puts the views back.
 */
export class FloePrediction {
  private readonly mapRing = L.layerGroup();
  private readonly stripRing = L.layerGroup();
  private pending: PredictedFloe | undefined;
  /** The views the panes had before they were panned to the rings (the map's, the strip pane's). */
  private panned: Panned[] = [];
  private map: L.Map | undefined;
  private strip: L.Map | undefined;

  constructor(private readonly host: PredictionHost) {}

  /** Draw on these panes (a map pane rebuilt takes the ring over). */
  attach(map: L.Map, strip?: L.Map): void {
    this.map = map;
    this.mapRing.remove().addTo(map);
    if (strip) {
      this.strip = strip;
      this.stripRing.remove().addTo(strip);
    }
  }

  /** The prediction on show, if any. */
  get shown(): PredictedFloe | undefined {
    return this.pending;
  }

  /**
   * Predict `pick` on the strip `on` from `legs` (predictDrift) and show it; `toLatLng` places a
   * planar map point on the map pane. Says and returns undefined when no leg is near enough.
   */
  show(
    pick: FloePick,
    on: PredictOn,
    legs: readonly Leg[],
    kmPerUnit: number,
    toLatLng: (X: number, Y: number) => L.LatLng,
  ): PredictedFloe | undefined {
    this.drop();
    const from = parseInstant(pick.time),
      to = parseInstant(on.time);
    if (from instanceof Error || to instanceof Error) {
      this.host.say(
        `Floe ${pick.floe} cannot be predicted: ${(from instanceof Error ? from : (to as Error)).message}.`,
        true,
      );
      return undefined;
    }
    const drift = predictDrift({ X: pick.X, Y: pick.Y, ms: from }, to, legs, kmPerUnit);
    if (!drift) {
      this.host.say(
        `No floe is tracked within ${PREDICT_RADIUS_KM} km of ${pick.floe}: no prediction; pick it on strip ${on.strip} by eye.`,
      );
      return undefined;
    }
    const pixel = on.toPixel?.(drift.X, drift.Y);
    const p: PredictedFloe = {
      ...{ floe: pick.floe, strip: on.strip, time: on.time, X: drift.X, Y: drift.Y, drift },
      ...(pixel && pixel.every(Number.isFinite) ? { pixel } : {}),
    };
    this.pending = p;
    const title = `predicted floe ${p.floe} on strip ${p.strip}`;
    const at = toLatLng(p.X, p.Y),
      onStrip = p.pixel && px(p.pixel[0], p.pixel[1]);
    this.mapRing.addLayer(dot(at, "unbend-predicted", title, "predicted"));
    if (onStrip) this.stripRing.addLayer(dot(onStrip, "unbend-predicted", title, "predicted"));
    this.panned = [this.map && panInto(this.map, at), onStrip && this.strip && panInto(this.strip, onStrip)].filter(
      (v): v is Panned => v !== undefined,
    );
    if (this.map) reveal(this.map, at);
    const n = drift.legs;
    this.host.say(
      `Floe ${p.floe} on strip ${p.strip}: the dashed ring is where the drift of ${n} tracked leg${n === 1 ? "" : "s"} within ${PREDICT_RADIUS_KM} km carries it ` +
        `(nearest ${drift.nearestKm.toFixed(1)} km away; they disagree by ${drift.spreadKm.toFixed(2)} km there). Enter puts it there, Esc drops it.`,
    );
    return p;
  }

  /** Enter: take the prediction on show. True when there was one. */
  accept(): boolean {
    const p = this.pending;
    if (!p) return false;
    this.drop();
    this.host.accepted(p);
    return true;
  }

  /** Esc: drop the prediction on show and put the view back. True when there was one. */
  cancel(): boolean {
    if (!this.pending) return false;
    const panned = this.panned;
    this.drop();
    for (const { map, view } of panned) putView(map, view);
    this.host.say("Dropped the floe's prediction.");
    return true;
  }

  private drop(): void {
    this.pending = undefined;
    this.panned = [];
    this.mapRing.clearLayers();
    this.stripRing.clearLayers();
  }
}

/** A pane panned to a ring, and the view it had before. */
interface Panned {
  readonly map: L.Map;
  readonly view: PaneView;
}

/** Pan `map` to `at` when `at` is out of its view: the view it had, to put back; undefined when `at` was in view. */
function panInto(map: L.Map, at: L.LatLng): Panned | undefined {
  if (map.getBounds().contains(at)) return undefined;
  const view = viewOf(map);
  map.panTo(at, { animate: false });
  return { map, view };
}

/**
 * The map pane's point `at` (inside the map's bounds) on screen: the pane scrolled into view where
 * the page is scrolled away from it, and on to the point itself when the pane is taller than the
 * window. The pane's own box is never scrolled (Leaflet places its layers by it).
 */
function reveal(map: L.Map, at: L.LatLng): void {
  const box = map.getContainer();
  box.scrollIntoView({ block: "nearest", inline: "nearest" });
  const y = box.getBoundingClientRect().top + map.latLngToContainerPoint(at).y;
  if (y < 0 || y > window.innerHeight) window.scrollBy({ top: y - window.innerHeight / 2, behavior: "instant" });
}
