/** The floes' drift drawn: the arrows on the map, the tracks table, the prediction; the tracks' files (loaded on the first tracks shown). */
import L from "leaflet";
import { planarFrame, wrapNear, type MapFrame } from "../../crs";
import {
  buildTracks,
  legErrors,
  PLANAR_TRACKS_GEOJSON,
  TrackInputError,
  writeTracksCsv,
  writeTracksGeoJson,
  type Leg,
  type LegError,
  type Tracks,
} from "../../tracks";
import { ll } from "../panes/pane";
import { TracksTable } from "../panels/tracks-table";
import { DriftLayer } from "./drift-layer";
import { FloePrediction, type FloePick, type PredictedFloe, type PredictOn } from "./floe-prediction";
import type { FloeSighting, TracksHost } from "./tracks-ui";
import type { TracksFile } from "./tracks-exports";
import "./tracks.css";

/** What Enter on the view's prediction adds (tracks-ui.ts runs it), fetched with the view. */
export { acceptFloe } from "./accept-floe";

/** The tracks on show: as built, the frame they were measured in, and each leg's error against the truth. */
interface Shown {
  readonly tracks: Tracks;
  readonly frame: MapFrame;
  readonly errors: ReadonlyMap<Leg, LegError>;
}

/**
 * What TracksUi (tracks-ui.ts) loads on the first tracks shown: `show` draws the legs of the
 * sightings as arrows on the map and rows in `table`; `predict` rings where a floe picked on one
 * strip is expected on another; `file` writes the tracks shown for the Data menu.
 */
export class TracksView {
  readonly table: TracksTable;
  private readonly layer: DriftLayer;
  private readonly prediction: FloePrediction;
  private shown: Shown | undefined;
  private selected: string | undefined;
  /** The last refusal said, so a redraw does not say it again. */
  private refusal = "";
  private map: L.Map | undefined;

  /** `accepted`: Enter on a prediction. */
  constructor(
    private readonly host: TracksHost,
    accepted: (p: PredictedFloe) => void,
  ) {
    this.table = new TracksTable((key) => this.select(key));
    this.layer = new DriftLayer((key) => this.select(key));
    this.prediction = new FloePrediction({ say: (t, p) => host.say(t, p), accepted });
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
    return this.shown?.tracks;
  }

  /** The tracks shown as a file: the legs as CSV, or the tracks as GeoJSON (throws PLANAR_TRACKS_GEOJSON on a planar map). */
  file(format: "csv" | "geojson"): TracksFile | undefined {
    const shown = this.shown;
    if (!shown) return undefined;
    const legs = shown.tracks.tracks.reduce((n, t) => n + t.legs.length, 0),
      floes = shown.tracks.tracks.filter((t) => t.legs.length).length;
    return format === "csv"
      ? { text: writeTracksCsv(shown.tracks), type: "text/csv", legs, floes }
      : { text: writeTracksGeoJson(shown.tracks, shown.frame), type: "application/geo+json", legs, floes };
  }

  /** What the Data menu's items need: how many legs, on which kind of map (and why GeoJSON is refused on a planar one). */
  get state(): { legs: number; geographic: boolean; planarGeoJson: string } | undefined {
    const tracks = this.shown?.tracks;
    if (!tracks) return undefined;
    const legs = tracks.tracks.reduce((n, t) => n + t.legs.length, 0);
    return { legs, geographic: tracks.geographic, planarGeoJson: PLANAR_TRACKS_GEOJSON };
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
