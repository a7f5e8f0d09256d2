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

/** What takes the place of the left-out sightings' problem on the status line once every sighting is placed again. */
export const NONE_LEFT_OUT = "The floes' tracks leave no sighting out now.";

/** The status line as the tracks say their problems on it. */
export interface TracksStatus {
  say(text: string, problem: boolean): void;
  /** Put `instead` in place of `text`, if the status line still says `text` (nothing said since). */
  takeBack(text: string, instead: string): void;
}

export class ProjectTracks {
  /** The frame of the last sightings placed. */
  frame: MapFrame | undefined;
  /** The last problem said, so a redraw does not say it again. */
  private said = "";
  /** The project's last sightings shown were some (a project without floes leaves alone what others showed). */
  private showing = false;

  constructor(
    private readonly tracks: Pick<TracksUi, "show">,
    private readonly status: TracksStatus,
    private readonly fits = new StripFits(),
  ) {}

  /**
   * Show the project's tracks (without the strips that cannot be placed and the floe targets
   * whose time cannot be read), the problem said once, and taken back from the status line once
   * it is gone (unless something else was said since).
   */
  draw(p: Project): Promise<unknown> {
    const got = this.sightingsOf(p);
    const problem = got.problem ?? "";
    if (problem && problem !== this.said) this.status.say(problem, true);
    else if (!problem && this.said) this.status.takeBack(this.said, NONE_LEFT_OUT);
    this.said = problem;
    const sightings = got.sightings;
    if (!sightings.length && !this.showing) return Promise.resolve(undefined);
    this.showing = sightings.length > 0;
    return this.tracks.show(sightings);
  }

  /**
   * The sightings of `p` with their truth, and what keeps any from being placed: a strip's
   * problem (a refused fit) keeps that strip's out; a floe target without a readable time, its own.
   */
  sightingsOf(p: Project): { sightings: FloeSighting[]; problem?: string } {
    const fit: StripFitter = (q, controls, model, given) => this.fits.fit(q.controls, controls, model, given);
    const { sightings, frame, unplaced, refused } = floeSightings(p, { fit, refused: "leave out" });
    this.frame = frame;
    const strips = stripsOf(p);
    return {
      sightings: sightings.map((s) => {
        const truth = strips[s.stripIndex]?.targets[s.targetIndex]?.truth;
        return truth ? { ...s, truth: frame.toPlanar(truth) } : s;
      }),
      ...(refused.length || unplaced.length ? { problem: leftOut(strips, refused, unplaced) } : {}),
    };
  }
}

/**
 * The strips and floe targets left out of the tracks, strips first, by strip name and target id,
 * the first few in full: a strip with every floe sighting on it and why it cannot be placed.
 */
function leftOut(
  strips: ReturnType<typeof stripsOf>,
  refused: readonly StripProblem[],
  unplaced: readonly StripProblem[],
): string {
  const nameOf = (u: StripProblem) => {
    const strip = strips[u.stripIndex];
    return strip ? stripNameOf(strip) : u.strip;
  };
  const floesOn = (u: StripProblem) => strips[u.stripIndex]?.targets.filter((t) => t.floe !== undefined).length ?? 0;
  const ofStrips = refused.map((u) => {
    const n = floesOn(u);
    return `strip ${nameOf(u)} (${n === 1 ? "its one sighting" : `its ${n} sightings`}): ${u.what}`;
  });
  const ofTargets = unplaced.map((u) => {
    const floe = strips[u.stripIndex]?.targets.find((t) => t.id === u.target)?.floe;
    return `target ${u.target} (floe ${floe}) on strip ${nameOf(u)}: ${u.what}`;
  });
  const named = [...ofStrips, ...ofTargets];
  const count = refused.reduce((n, u) => n + floesOn(u), 0) + unplaced.length;
  const more = named.length - SAID_IN_FULL;
  return (
    `The floes' tracks leave out ${count === 1 ? "one sighting" : `${count} sightings`}, ` +
    `and the legs that need ${count === 1 ? "it" : "them"}: ` +
    named.slice(0, SAID_IN_FULL).join("; ") +
    (more > 0 ? `; and ${more} more` : "") +
    "."
  );
}
