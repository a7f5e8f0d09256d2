/** A half-placed control pair's other end where the fit predicts it, or another strip's control there (a landmark). */
import type { MapCoord } from "../../crs";
import { landmarksNear, stripById, stripNameOf, type Landmark, type Project } from "../../state";
import type { Pixel } from "../../strip";
import type { Solution } from "../fit/fitting";
import type { MapPane } from "../panes/map-pane";
import { px, type StripPane } from "../panes/strip-pane";

/** A pair's placed end: on the strip (its counterpart is on the map) or on the map. */
export type PlacedEnd = { readonly strip: Pixel } | { readonly map: MapCoord };

/** A prediction, or why there is none (said on the status line: a missing ring is not a fault). */
export type Prediction =
  { at: [number, number]; landmark?: Landmark; why?: undefined } | { at?: undefined; why: string };

const NO_FIT = "there is no fit of these controls yet";
const BEYOND = "the point lies beyond the controls along the strip, where the fit extrapolates";
const NOWHERE = "the fit cannot place it";

/**
 * The predicted other end of a half-placed pair: map coordinates for a strip point, or a pixel
 * for a map point. Only from a fit of the project as it is (not an older one, nor one of other
 * controls), only where that fit covers the point (within its controls' S range), and only
 * onto the other pane's content (its image, or its points' box). For a strip point, the landmark
 * it is (another strip's control within LANDMARK_RADIUS_KM of where the fit puts the point): its
 * map position exactly as typed there, so a coast point is typed once. A landmark is offered
 * where the fit extrapolates too (a second strip's first controls cover little of it), not where
 * the fit places the point nowhere.
 */
export function predictCounterpart(
  s: Solution | undefined,
  project: Project,
  end: PlacedEnd,
  strip: StripPane,
  map: MapPane,
): Prediction {
  if (!s || s.project !== project) return { why: NO_FIT };
  try {
    if ("strip" in end) {
      const [S, t] = s.derived.strip.toST(...end.strip);
      const q = s.fit.toMap(S, t);
      const at = s.derived.map.fromPlanar(q.X, q.Y);
      if (!at.every(Number.isFinite)) return { why: NOWHERE };
      const landmark = landmarksNear(s.project, at)[0];
      if (landmark && map.framing.onContent(map.latLngOf(landmark.map)))
        return { at: [landmark.map[0], landmark.map[1]], landmark };
      if (q.extrapolated) return { why: BEYOND };
      return map.framing.onContent(map.latLngOf(at)) ? { at } : { why: "the fit puts it off the map's content" };
    }
    const [X, Y] = s.derived.map.toPlanar(end.map);
    const q = s.fit.toImage(X, Y);
    const at = s.derived.strip.toPixel(q.S, q.t);
    if (!at.every(Number.isFinite)) return { why: NOWHERE };
    if (q.extrapolated) return { why: BEYOND };
    return strip.framing.onContent(px(at[0], at[1])) ? { at } : { why: "the fit puts it off the strip image" };
  } catch {
    return { why: NOWHERE }; // a model that cannot predict here: the person places it by eye
  }
}

/** What a landmark offered says: whose control it is, how far from the fit's prediction, and that Enter takes its position. */
export function landmarkNote(p: Project, landmark: Landmark, go: string): string {
  const whose = landmark.from
    .map((f) => {
      const strip = stripById(p, f.strip);
      return `control ${f.control} of strip ${strip ? stripNameOf(strip) : f.strip}`;
    })
    .join(", ");
  return (
    `Now the same point on the map${go}: the dashed ring is ${whose}, ${landmark.distanceKm.toFixed(2)} km from where ` +
    `the fit predicts it; Enter gives the new control that map position as typed there, or click elsewhere.`
  );
}
