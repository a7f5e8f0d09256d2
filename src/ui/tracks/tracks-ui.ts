/** The app's floes and their drift: the arrows on the map, the tracks table, the prediction, the Data menu's tracks items. */
import L from "leaflet";
import { planarFrame, wrapNear, type MapFrame } from "../../crs";
import type { Project } from "../../state";
import {
  buildTracks,
  legErrors,
  TrackInputError,
  type Leg,
  type LegError,
  type Sighting,
  type Tracks,
} from "../../tracks";
import { ll } from "../panes/pane";
import { TracksTable } from "../panels/tracks-table";
import { DriftLayer } from "./drift-layer";
import { FloePrediction, type FloePick, type PredictedFloe, type PredictOn } from "./floe-prediction";
import { TracksExports } from "./tracks-exports";
import "./tracks.css";

/** A floe sighting as the project gives it (planar map X, Y of a target with a floe id), and its true position where known. */
export interface FloeSighting extends Sighting {
  /** The true planar position at the strip's time (a simulated sample), map frame units. */
  readonly truth?: readonly [number, number];
}

/** What the tracks ask of the app. */
export interface TracksHost {
  /** The project: its name (the files'), its map's kind and km per unit. */
  project(): Project;
  /** The planar frame the sightings' X, Y are in (the fit's map frame), when there is one. */
  frame(): MapFrame | undefined;
  say(text: string, problem?: boolean): void;
}

/** The tracks on show: as built, the frame they were measured in, and each leg's error against the truth. */
interface Shown {
  readonly tracks: Tracks;
  readonly frame: MapFrame;
  readonly errors: ReadonlyMap<Leg, LegError>;
}

/**
 * The floes' tracks in the app. `show` takes the project's floe sightings (every strip's targets
 * with a floe id, at their strip's time) and draws their legs as arrows on the map and rows in the
 * tracks table, and enables the tracks exports; `predict` rings where a floe picked on one strip
 * is expected on another. The parts: `table` (placed by the app with the other tables),
 * `exports` (the Data menu's items), and the arrows and rings, drawn on the panes given to `attach`.
 */
export class TracksUi {
  readonly table: TracksTable;
  readonly exports: TracksExports;
  private readonly layer: DriftLayer;
  private readonly prediction: FloePrediction;
  private shown: Shown | undefined;
  private selected: string | undefined;
  /** The last refusal said, so a redraw does not say it again. */
  private refusal = "";
  private map: L.Map | undefined;
  /** Enter on a prediction: what the app does with it (until floes are a project's, the status line says it). */
  onAccepted: (p: PredictedFloe) => void = (p) =>
    this.host.say(`Floe ${p.floe} predicted on strip ${p.strip} at X ${p.X.toFixed(3)}, Y ${p.Y.toFixed(3)}.`);

  constructor(private readonly host: TracksHost) {
    this.table = new TracksTable((key) => this.select(key));
    this.layer = new DriftLayer((key) => this.select(key));
    this.exports = new TracksExports({
      shown: () => this.shown,
      name: () => host.project().name,
      say: (text, problem) => host.say(text, problem),
    });
    this.prediction = new FloePrediction({ say: (t, p) => host.say(t, p), accepted: (p) => this.onAccepted(p) });
  }

  /** Draw on this map pane's map (and the strip pane's, for a prediction's ring there); again when the map pane is rebuilt. */
  attach(map: L.Map, strip?: L.Map): void {
    this.map = map;
    this.layer.attach(map);
    this.prediction.attach(map, strip);
  }

  /**
   * Show the tracks of these sightings (none: no arrow, the table hidden, the exports disabled),
   * measured in the host's frame. Sightings the arithmetic refuses are said (once) and nothing
   * is shown. Returns the tracks shown.
   */
  show(sightings: readonly FloeSighting[]): Tracks | undefined {
    const project = this.host.project(),
      geographic = project.map.kind === "geographic";
    const frame = this.host.frame() ?? (geographic ? undefined : planarFrame(project.map.kmPerUnit));
    this.shown = undefined;
    if (frame && sightings.length) {
      try {
        const tracks = buildTracks(sightings, frame, geographic);
        const truth = sightings.flatMap((s) =>
          s.truth ? [{ floe: s.floe, strip: s.strip, X: s.truth[0], Y: s.truth[1] }] : [],
        );
        this.shown = { tracks, frame, errors: legErrors(tracks, truth, frame) };
        this.refusal = "";
      } catch (e) {
        if (!(e instanceof TrackInputError)) throw e;
        if (e.message !== this.refusal) this.host.say(`The floes' tracks cannot be drawn: ${e.message}.`, true);
        this.refusal = e.message;
      }
    }
    this.layer.set(this.shown?.tracks, this.shown?.errors);
    this.table.render(this.shown?.tracks, this.shown?.errors ?? new Map(), this.selected);
    this.exports.render();
    return this.shown?.tracks;
  }

  /** Show or hide the drift arrows (the toolbar's "tracks" switch). */
  setShown(on: boolean): void {
    this.layer.setShown(on);
  }

  /** Select a leg (by legKey): its row and its arrow marked, the map panned to the arrow when it is out of view. */
  select(key: string | undefined): void {
    this.selected = key;
    this.layer.select(key);
    this.table.render(this.shown?.tracks, this.shown?.errors ?? new Map(), key);
    const ends = key === undefined ? undefined : this.layer.endsOf(key);
    if (ends && this.map && !this.map.getBounds().intersects(L.latLngBounds(ends)))
      this.map.panTo(L.latLngBounds(ends).getCenter(), { animate: false });
  }

  /** The leg selected (its legKey), if any. */
  get selection(): string | undefined {
    return this.selected;
  }

  /**
   * Predict the floe picked at `pick` on the strip `on` from the legs on show (predictDrift) and
   * ring it; undefined (and said) when no tracked floe is near. `toPixel` on `on` rings it on the
   * strip pane too.
   */
  predict(pick: FloePick, on: PredictOn): PredictedFloe | undefined {
    const shown = this.shown;
    const legs = (shown?.tracks.tracks ?? []).flatMap((t) => t.legs);
    const frame = shown?.frame;
    const toLatLng = (X: number, Y: number) => {
      if (!frame || !shown.tracks.geographic) return ll(X, Y);
      const [lon, lat] = frame.fromPlanar(X, Y);
      return L.latLng(lat, wrapNear(lon, this.map?.getCenter().lng ?? 0));
    };
    return this.prediction.show(pick, on, legs, frame?.kmPerUnit ?? 1, toLatLng);
  }

  /** Enter: take the floe's prediction on show. */
  acceptPrediction(): boolean {
    return this.prediction.accept();
  }

  /** Esc: drop the floe's prediction on show. */
  cancelPrediction(): boolean {
    return this.prediction.cancel();
  }
}
