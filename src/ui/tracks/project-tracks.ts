/**
 * The project's floe sightings for the tracks (state's `floeSightings`: every strip through its
 * own fit, as `unbend tracks` fits them), each with its target's truth in the sightings' frame.
 * The fits are `fits`' (shared with the strips drawn on the map): a draw refits only the strip
 * that changed.
 */
import type { MapFrame } from "../../crs";
import { floeSightings, StripProblem, stripNameOf, stripsOf, type Project, type StripFitter } from "../../state";
import { StripFits } from "../fit/strip-fits";
import type { FloeSighting, TracksUi } from "./tracks-ui";

/** Floe targets left out of the tracks named one by one, up to this many (a status line, not a list). */
const SAID_IN_FULL = 3;

export class ProjectTracks {
  /** The frame of the last sightings placed. */
  frame: MapFrame | undefined;
  /** The last problem said, so a redraw does not say it again. */
  private said = "";
  /** The project's last sightings shown were some (a project without floes leaves alone what others showed). */
  private showing = false;

  constructor(
    private readonly tracks: Pick<TracksUi, "show">,
    private readonly say: (text: string, problem: boolean) => void,
    private readonly fits = new StripFits(),
  ) {}

  /**
   * Show the project's tracks (none when a strip's sightings cannot be placed; without the floe
   * targets whose time cannot be read), the problem said once.
   */
  draw(p: Project): Promise<unknown> {
    const got = this.sightingsOf(p);
    const problem = got.problem ?? "";
    if (problem && problem !== this.said) this.say(problem, true);
    this.said = problem;
    const sightings = got.sightings;
    if (!sightings.length && !this.showing) return Promise.resolve(undefined);
    this.showing = sightings.length > 0;
    return this.tracks.show(sightings);
  }

  /**
   * The sightings of `p` with their truth, and what keeps any from being placed: a strip's
   * problem (a refused fit) keeps every one out; a floe target without a readable time, its own.
   */
  sightingsOf(p: Project): { sightings: FloeSighting[]; problem?: string } {
    const fit: StripFitter = (q, controls, model, k) => this.fits.fit(q.controls, controls, model, k);
    let placed: ReturnType<typeof floeSightings>;
    try {
      placed = floeSightings(p, { fit });
    } catch (e) {
      if (e instanceof StripProblem) return { sightings: [], problem: `The floes' tracks: ${e.message}` };
      throw e;
    }
    const { sightings, frame, unplaced } = placed;
    this.frame = frame;
    const strips = stripsOf(p);
    return {
      sightings: sightings.map((s) => {
        const truth = strips[s.stripIndex]?.targets[s.targetIndex]?.truth;
        return truth ? { ...s, truth: frame.toPlanar(truth) } : s;
      }),
      ...(unplaced.length ? { problem: leftOut(strips, unplaced) } : {}),
    };
  }
}

/** The floe targets left out of the tracks, by target id and strip name, the first few in full. */
function leftOut(strips: ReturnType<typeof stripsOf>, unplaced: readonly StripProblem[]): string {
  const named = unplaced.map((u) => {
    const strip = strips[u.stripIndex];
    const floe = strip?.targets.find((t) => t.id === u.target)?.floe;
    return `target ${u.target} (floe ${floe}) on strip ${strip ? stripNameOf(strip) : u.strip}: ${u.what}`;
  });
  const more = named.length - SAID_IN_FULL;
  return (
    `The floes' tracks leave out ${named.length === 1 ? "one sighting" : `${named.length} sightings`}, ` +
    `and the legs that need ${named.length === 1 ? "it" : "them"}: ` +
    named.slice(0, SAID_IN_FULL).join("; ") +
    (more > 0 ? `; and ${more} more` : "") +
    "."
  );
}
