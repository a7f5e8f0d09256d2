/**
 * Landmarks: a control's map position serves every strip that sees the place (a coast point
 * typed once). A pick on the current strip near where another strip has a control is offered
 * that control's map position.
 */
import type { Transform } from "../geometry";
import type { MapCoord } from "../crs";
import type { Pixel } from "../strip";
import { mapFrameOf, stripFrameOf, type Project } from "./project";
import { currentIndex, stripIdOf, stripsOf } from "./strips";

/**
 * How near (km, in the map plane) a pick's predicted map position must come to another strip's
 * control to be offered its position: a few times what a strip fitted on few controls errs
 * (DESIGN.md: 0.25 km RMS with controls off the line, about 1 km on the line alone), and well
 * inside the 15-30 km between controls, so one coast point is not offered for the next.
 */
export const LANDMARK_RADIUS_KM = 3;

/** A control of another strip, offered as a landmark. */
export interface Landmark {
  /** Its map position, in the map's own coordinates ([X, Y], or [lon, lat]), exactly as typed there. */
  readonly map: MapCoord;
  /** The strips and controls that hold that position, in the project's order of strips. */
  readonly from: readonly { readonly strip: string; readonly control: string }[];
  /** From the position asked about, km in the map plane. */
  readonly distanceKm: number;
}

/**
 * The landmarks within `radiusKm` of map position `at` (the map's own coordinates), nearest
 * first: the enabled controls of the other strips, one landmark per map position (a place
 * several strips share is offered once), leaving out the positions the current strip's own
 * controls have already.
 *
 * @example landmarksNear(project, [23.9, -3.3]) // [{ map: [23.928, -3.348], from: [{ strip: "S1", control: "C2" }], distanceKm: 0.05 }]
 */
export function landmarksNear(p: Project, at: MapCoord, radiusKm = LANDMARK_RADIUS_KM): Landmark[] {
  const frame = mapFrameOf(p);
  const [X, Y] = frame.toPlanar(at);
  const key = (m: MapCoord) => `${m[0]},${m[1]}`;
  const own = new Set(p.controls.map((c) => key(c.map)));
  const found = new Map<string, { map: MapCoord; from: { strip: string; control: string }[]; distanceKm: number }>();
  stripsOf(p).forEach((s, i) => {
    if (i === currentIndex(p)) return;
    for (const c of s.controls) {
      if (c.enabled === false || own.has(key(c.map))) continue;
      const k = key(c.map);
      const known = found.get(k);
      if (known) {
        known.from.push({ strip: stripIdOf(s), control: c.id });
        continue;
      }
      const [x, y] = frame.toPlanar(c.map);
      const distanceKm = Math.hypot(x - X, y - Y) * frame.kmPerUnit;
      if (distanceKm <= radiusKm)
        found.set(k, { map: c.map, from: [{ strip: stripIdOf(s), control: c.id }], distanceKm });
    }
  });
  return [...found.values()].sort((a, b) => a.distanceKm - b.distanceKm);
}

/**
 * The landmarks for a pick on the current strip (image pixel `pixel`), by where the current
 * strip's fit puts it on the map: what the app offers when a person starts a control pair on the
 * strip. None when the fit does not reach there (a position that is not finite).
 */
export function landmarksForPick(
  p: Project,
  pixel: Pixel,
  fit: Pick<Transform, "toMap">,
  radiusKm = LANDMARK_RADIUS_KM,
): Landmark[] {
  const [S, t] = stripFrameOf(p).toST(pixel[0], pixel[1]);
  const q = fit.toMap(S, t);
  if (!Number.isFinite(q.X) || !Number.isFinite(q.Y)) return [];
  return landmarksNear(p, mapFrameOf(p).fromPlanar(q.X, q.Y), radiusKm);
}
