/** The app's floes and their drift: the parts the page has from the start, and the view (arrows, table, prediction) loaded with the first tracks. */
import type L from "leaflet";
import type { MapFrame } from "../../crs";
import type { Command, Project } from "../../state";
import type { Sighting, Tracks } from "../../tracks";
import { el } from "../dom";
import type { acceptFloe } from "./accept-floe";
import type { FloePick, PredictedFloe, PredictOn } from "./floe-prediction";
import { TracksExports } from "./tracks-exports";
import type { TracksView } from "./tracks-view";

/** A floe sighting as the project gives it (planar map X, Y of a target with a floe id), and its true position where known. */
export interface FloeSighting extends Sighting {
  /** The true planar position at the strip's time (a simulated sample), map frame units. */
  readonly truth?: readonly [number, number];
}

/** What the tracks ask of the app. */
export interface TracksHost {
  /** The project: its name (the files'), its map's kind and km per unit, its strips (a prediction's sighting goes on one). */
  project(): Project;
  /** Run an edit (one undoable step): Enter on a prediction adds the sighting. */
  run(label: string, command: Command): void;
  /** The planar frame the sightings' X, Y are in (the fit's map frame), when there is one. */
  frame(): MapFrame | undefined;
  say(text: string, problem?: boolean): void;
}

/**
 * The floes' tracks in the app. `show` takes the project's floe sightings (every strip's targets
 * with a floe id, at their strip's time) and draws their legs as arrows on the map and rows in the
 * tracks table, and enables the tracks exports; `predict` rings where a floe picked on one strip
 * is expected on another. The page has `element` (where the app puts the tracks table) and
 * `exports` (the Data menu's items) from the start; the arithmetic, the arrows and the table are
 * fetched with the first sightings shown (the first load stays small: README, "bundle").
 */
export class TracksUi {
  /** Where the tracks table goes, with the other tables. */
  readonly element = el("div", { class: "unbend-tracks" });
  readonly exports: TracksExports;
  private view: TracksView | undefined;
  private loading: Promise<TracksView> | undefined;
  /** What the view is to follow once it is here: the panes, the arrows' switch. */
  private panes: { map: L.Map; strip: L.Map | undefined } | undefined;
  private arrowsShown = true;
  /** acceptFloe, fetched with the view (a prediction is the view's: it is here before one is made). */
  private accept: typeof acceptFloe | undefined;
  /** Enter on a prediction: the sighting added there (acceptFloe), one undoable step, and said; or why not. */
  onAccepted: (p: PredictedFloe) => void = (p) => {
    if (!this.accept) return;
    const done = this.accept(this.host.project(), p);
    if ("problem" in done) return this.host.say(done.problem, true);
    this.host.run(done.label, done.command);
    this.host.say(done.said);
  };

  constructor(private readonly host: TracksHost) {
    this.exports = new TracksExports({
      state: () => this.view?.state,
      file: (format) => this.view?.file(format),
      name: () => host.project().name,
      say: (text, problem) => host.say(text, problem),
    });
  }

  /** Draw on this map pane's map (and the strip pane's, for a prediction's ring there); again when the map pane is rebuilt. */
  attach(map: L.Map, strip?: L.Map): void {
    this.panes = { map, strip: strip ?? this.panes?.strip };
    this.view?.attach(map, this.panes.strip);
  }

  /** Show or hide the drift arrows (the toolbar's "tracks" switch). */
  setShown(on: boolean): void {
    this.arrowsShown = on;
    this.view?.setShown(on);
  }

  /**
   * Show the tracks of these sightings (none: no arrow, the table hidden, the exports disabled),
   * measured in the host's frame; the first with sightings fetches the view. Sightings the
   * arithmetic refuses are said (once) and nothing is shown. Resolves to the tracks shown.
   */
  async show(sightings: readonly FloeSighting[]): Promise<Tracks | undefined> {
    if (!this.view && !this.loading && sightings.length === 0) return undefined;
    let view = this.view;
    if (!view) {
      try {
        view = await this.load();
      } catch (e) {
        this.loading = undefined; // the next show tries again
        this.host.say(`The floes' tracks could not be loaded: ${e instanceof Error ? e.message : String(e)}.`, true);
        return undefined;
      }
    }
    const tracks = view.show(sightings);
    this.exports.render();
    return tracks;
  }

  /** The view, fetched once, following the panes and the switch set before it came. */
  private load(): Promise<TracksView> {
    this.loading ??= import("./tracks-view").then(({ TracksView, acceptFloe }) => {
      this.accept = acceptFloe;
      const view = new TracksView(this.host, (p) => this.onAccepted(p));
      if (this.panes) view.attach(this.panes.map, this.panes.strip);
      view.setShown(this.arrowsShown);
      this.element.replaceChildren(view.table.element);
      return (this.view = view);
    });
    return this.loading;
  }

  /** The leg selected (its legKey), if any. */
  get selection(): string | undefined {
    return this.view?.selection;
  }

  /** Select a leg (by legKey): its row and its arrow marked, the map panned to the arrow when it is out of view. */
  select(key: string | undefined): void {
    this.view?.select(key);
  }

  /**
   * Predict the floe picked at `pick` on the strip `on` from the legs on show and ring it;
   * undefined (and said) when no tracked floe is near. `on.toPixel` rings it on the strip pane too.
   */
  predict(pick: FloePick, on: PredictOn): PredictedFloe | undefined {
    if (this.view) return this.view.predict(pick, on);
    this.host.say(`No floe is tracked yet: no prediction for ${pick.floe}; pick it on strip ${on.strip} by eye.`);
    return undefined;
  }

  /** Enter: take the floe's prediction on show. */
  acceptPrediction(): boolean {
    return this.view?.acceptPrediction() ?? false;
  }

  /** Esc: drop the floe's prediction on show. */
  cancelPrediction(): boolean {
    return this.view?.cancelPrediction() ?? false;
  }
}
