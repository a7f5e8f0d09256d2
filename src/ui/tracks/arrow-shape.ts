/** A drift arrow in screen pixels: the shaft stops under a head of fixed size, whatever the zoom. No DOM. */

/** The head's length and width, screen pixels: legible at any zoom (the shaft is what scales). */
export const HEAD_LENGTH_PX = 12;
export const HEAD_WIDTH_PX = 9;
/** The shaft runs this far into the head (a share of its length), so the two join without a gap and its end stays hidden under it. */
const SHAFT_INTO_HEAD = 0.4;

/** Where the shaft ends and which way the head points, for one arrow on screen (y down). */
export interface ArrowShape {
  /** The shaft's end in screen pixels; undefined when the arrow is shorter than its head (the head alone is drawn). */
  readonly shaftEnd: readonly [number, number] | undefined;
  /** The head's rotation, degrees clockwise from screen right (y down); undefined for an arrow of no length. */
  readonly angleDeg: number | undefined;
}

/**
 * The shape of an arrow from `from` to `to` (screen pixels, y down): its head's tip at `to`, the
 * shaft from `from` to where it meets the head.
 *
 * @example arrowShape([0, 0], [100, 0]) // { shaftEnd: [92.8, 0], angleDeg: 0 }
 */
export function arrowShape(from: readonly [number, number], to: readonly [number, number]): ArrowShape {
  const dx = to[0] - from[0],
    dy = to[1] - from[1];
  const length = Math.hypot(dx, dy);
  if (!(length > 0)) return { shaftEnd: undefined, angleDeg: undefined };
  const back = HEAD_LENGTH_PX * (1 - SHAFT_INTO_HEAD);
  const angleDeg = (Math.atan2(dy, dx) * 180) / Math.PI;
  if (length <= back) return { shaftEnd: undefined, angleDeg };
  const u = (length - back) / length;
  return { shaftEnd: [from[0] + u * dx, from[1] + u * dy], angleDeg };
}

/** The head as an SVG path pointing along +x with its tip at the origin (rotate it by angleDeg). */
export const HEAD_PATH = `M0,0 L${-HEAD_LENGTH_PX},${HEAD_WIDTH_PX / 2} L${-HEAD_LENGTH_PX},${-HEAD_WIDTH_PX / 2} Z`;
