/**
 * The project's floe sightings for the tracks (state's `floeSightings`: every strip through its
 * own fit, as `unbend tracks` fits them), each with its target's truth in the sightings' frame.
 * A strip's fit is kept while its controls, model, k and map are the same objects (the project
 * is immutable), so a draw refits only the strip that changed.
 */
import type { MapFrame } from "../../crs";
import { fitModel, type Transform } from "../../geometry";
import { floeSightings, StripProblem, stripsOf, type Project, type StripFitter } from "../../state";
import type { FloeSighting, TracksUi } from "./tracks-ui";

interface Kept {
  readonly model: string;
  readonly k: number | undefined;
  readonly map: Project["map"];
  readonly fit: Transform;
}

export class ProjectTracks {
  private readonly kept = new WeakMap<object, Kept>();
  /** The frame of the last sightings placed. */
  frame: MapFrame | undefined;
  /** The last problem said, so a redraw does not say it again. */
  private said = "";
  /** The project's last sightings shown were some (a project without floes leaves alone what others showed). */
  private showing = false;

  constructor(
    private readonly tracks: Pick<TracksUi, "show">,
    private readonly say: (text: string, problem: boolean) => void,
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
    const fit: StripFitter = (q, controls, model, k) => {
      const was = this.kept.get(q.controls);
      if (was && was.model === model && was.k === k && was.map === p.map) return was.fit;
      const made = fitModel(model, controls, k === undefined ? {} : { k });
      this.kept.set(q.controls, { model, k, map: p.map, fit: made });
      return made;
    };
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
