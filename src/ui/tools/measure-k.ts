/** Measuring k: a segment across track on the strip and the same on the map, k the map length over the strip length (paper, eq. 4). */
import type { MapCoord } from "../../crs";
import type { Project } from "../../state";
import type { Pixel } from "../../strip";
import type { Solution } from "../fit/fitting";
import { planarUnitName, withUnit } from "../setup/units";

/** A cross-track segment further than this from square to the flight line is reported (degrees). */
const MEASURE_SKEW_DEG = 30;

/**
 * k from a segment measured on both panes (strip ends a, b; map ends c, d, in the same order)
 * through the frames of the last good fit, with the sentence that says it (a warning when the
 * segment runs far from across track); or why it cannot be measured.
 */
export function measureK(
  frame: Solution["derived"] | undefined,
  map: Project["map"],
  [a, b]: readonly [Pixel, Pixel],
  [c, d]: readonly [MapCoord, MapCoord],
): { k: number; said: string; skewed: boolean } | { problem: string } {
  if (!frame) return { problem: "Measuring k needs a usable flight line and map frame first." };
  const [Sa, ta] = frame.strip.toST(...a),
    [Sb, tb] = frame.strip.toST(...b);
  const [Xc, Yc] = frame.map.toPlanar(c),
    [Xd, Yd] = frame.map.toPlanar(d);
  const onStrip = Math.hypot(Sb - Sa, tb - ta),
    onMap = Math.hypot(Xd - Xc, Yd - Yc);
  if (!(onStrip > 0) || !(onMap > 0))
    return { problem: "The segment has no length on one of the panes: measure again with two different points." };
  const k = onMap / onStrip;
  const skew = (Math.atan2(Math.abs(Sb - Sa), Math.abs(tb - ta)) * 180) / Math.PI;
  const unit = planarUnitName(map, frame.map.kmPerUnit);
  const skewed = skew > MEASURE_SKEW_DEG;
  const said =
    `k = ${k.toPrecision(4)} (${unit} per strip unit: map ${withUnit(onMap.toPrecision(4), unit)} / strip ${onStrip.toPrecision(4)}), now fixed in the fit.` +
    (skewed
      ? ` The strip segment is ${skew.toFixed(0)}° from across-track: along-track distances also carry the film speed, so measure across the track if you can.`
      : "");
  return { k, said, skewed };
}
