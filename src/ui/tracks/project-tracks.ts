/**
 * The project's floe sightings for the tracks (state's `floeSightings`: every strip through its
 * own fit, as `unbend tracks` fits them), each with its target's truth in the sightings' frame.
 * The fits are `fits`' (shared with the strips drawn on the map): a draw refits only the strip
 * that changed.
 */
import type { MapFrame } from "../../crs";
import { floeSightings, StripProblem, stripsOf, type Project, type StripFitter } from "../../state";
import { StripFits } from "../fit/strip-fits";
import type { FloeSighting, TracksUi } from "./tracks-ui";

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

  /** Show the project's tracks (none, and the problem said once, when a strip's sightings cannot be placed). */
  draw(p: Project): Promise<unknown> {
    const got = this.sightingsOf(p);
    if ("problem" in got && got.problem !== this.said) this.say(got.problem, true);
    this.said = "problem" in got ? got.problem : "";
    const sightings = "problem" in got ? [] : got.sightings;
    if (!sightings.length && !this.showing) return Promise.resolve(undefined);
    this.showing = sightings.length > 0;
    return this.tracks.show(sightings);
  }

  /**
   * The sightings of `p` with their truth, or the problem of the strip that keeps them from being
   * placed (a refused fit, a floe without a time).
   */
  sightingsOf(p: Project): { sightings: FloeSighting[] } | { problem: string } {
    const fit: StripFitter = (q, controls, model, k) => this.fits.fit(q.controls, controls, model, k);
    let placed: ReturnType<typeof floeSightings>;
    try {
      placed = floeSightings(p, { fit });
    } catch (e) {
      if (e instanceof StripProblem) return { problem: `The floes' tracks: ${e.message}` };
      throw e;
    }
    const { sightings, frame } = placed;
    this.frame = frame;
    const strips = stripsOf(p);
    return {
      sightings: sightings.map((s) => {
        const truth = strips[s.stripIndex]?.targets[s.targetIndex]?.truth;
        return truth ? { ...s, truth: frame.toPlanar(truth) } : s;
      }),
    };
  }
}
