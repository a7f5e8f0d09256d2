/** The Data menu's tracks items: the drift legs as CSV and the tracks as GeoJSON (written by src/tracks' writers, in the lazy view). */
import { el } from "../dom";
import { download } from "../data/download";
import { fileStem } from "../data/file-names";

/** A file of the tracks shown, and how many legs and floes it holds. */
export interface TracksFile {
  readonly text: string;
  readonly type: string;
  readonly legs: number;
  readonly floes: number;
}

/** The tracks shown and what names and says for them. */
export interface TracksSource {
  /** How many legs are shown, on which kind of map, and why GeoJSON is refused on a planar one; undefined before any. */
  state(): { readonly legs: number; readonly geographic: boolean; readonly planarGeoJson: string } | undefined;
  /** The tracks shown as CSV (writeTracksCsv) or GeoJSON (writeTracksGeoJson). */
  file(format: "csv" | "geojson"): TracksFile | undefined;
  /** The project's name, for the files' names. */
  name(): string;
  say(text: string, problem?: boolean): void;
}

/** The files' names: `<project>-tracks.csv`, `<project>-tracks.geojson`. */
export const tracksFileNames = (name: string) => {
  const stem = fileStem(name);
  return { csv: `${stem}-tracks.csv`, geojson: `${stem}-tracks.geojson` };
};

/**
 * "Tracks (CSV)" and "Tracks (GeoJSON)", list items for the Data menu's exports: enabled when
 * there is at least one leg (and GeoJSON on a geographic map only), each with the reason beside
 * it when it is not.
 */
export class TracksExports {
  readonly items: readonly HTMLLIElement[];
  private readonly csv = el("button", { type: "button", id: "export-tracks-csv" }, "Tracks (CSV)");
  private readonly geojson = el("button", { type: "button", id: "export-tracks-geojson" }, "Tracks (GeoJSON)");
  private readonly csvWhy = el("span", { id: "export-tracks-csv-why", class: "unbend-hint" });
  private readonly geojsonWhy = el("span", { id: "export-tracks-geojson-why", class: "unbend-hint" });

  constructor(private readonly source: TracksSource) {
    this.csv.addEventListener("click", () => this.save("csv"));
    this.geojson.addEventListener("click", () => this.save("geojson"));
    this.items = [el("li", {}, this.csv, " ", this.csvWhy), el("li", {}, this.geojson, " ", this.geojsonWhy)];
    this.render();
  }

  /** Why a format cannot be written now, as the item says it, or undefined when it can. */
  private problem(format: "csv" | "geojson"): string | undefined {
    const state = this.source.state();
    if (!state || state.legs === 0) return "Not now: no drift legs yet (a floe seen on two strips makes one).";
    if (format === "geojson" && !state.geographic) return `Not for a planar map: ${state.planarGeoJson}.`;
    return undefined;
  }

  /** Keep both items' states (and their reasons) in step with the tracks shown. */
  render(): void {
    for (const [button, why, format] of [
      [this.csv, this.csvWhy, "csv"],
      [this.geojson, this.geojsonWhy, "geojson"],
    ] as const) {
      const problem = this.problem(format);
      button.disabled = problem !== undefined;
      why.textContent = problem ?? "";
    }
  }

  private save(format: "csv" | "geojson"): void {
    const problem = this.problem(format),
      file = problem ? undefined : this.source.file(format);
    if (!file) {
      this.source.say(`The tracks cannot be exported. ${problem ?? "Not now: none shown."}`, true);
      return;
    }
    const name = tracksFileNames(this.source.name())[format];
    download(name, file.text, file.type);
    const { legs, floes } = file;
    this.source.say(
      `Saved ${legs} drift leg${legs === 1 ? "" : "s"} of ${floes} floe${floes === 1 ? "" : "s"} to ${name}.`,
    );
  }
}
