/**
 * A strip as the map pane draws it, pure (no DOM): strip pixels -> S, t -> planar X, Y through
 * its fit -> the pane's world pixels at zoom 0, and the spans its enabled controls and targets
 * cover (what its outlines and its rectified image are drawn within).
 */
import { wrapNear, type MapFrame } from "../../crs";
import type { Control, Transform } from "../../geometry";
import type { StripFrame } from "../../strip";
import { mercatorX, mercatorY } from "../image/mercator";
import type { Outlined } from "./footprint";

/** A strip placed by a fit: its frames, its controls in S, t and planar X, Y, its targets' t. */
export interface StripPlaced {
  readonly fit: Pick<Transform, "toMapInto">;
  readonly strip: StripFrame;
  readonly map: MapFrame;
  readonly controls: readonly Control[];
  readonly targetT: ArrayLike<number>;
}

/** The pane's world: planar (world y = -Y), or web Mercator with longitudes wrapped near `lonRef`. */
export interface PaneWorld {
  readonly geographic: boolean;
  readonly lonRef: number;
}

/**
 * The strip's outlines' input: its image's size (`size`, none without an image), the mapping to
 * world pixels, S and t as affine functions of the pixels, its enabled controls' S span and the t
 * span of those controls, its targets and the flight line. Undefined without an enabled control.
 */
export function stripOutlined<P extends { readonly width: number; readonly height: number }>(
  placed: StripPlaced,
  pane: PaneWorld,
  size?: P,
): (Outlined & { readonly pyramid?: P }) | undefined {
  const { fit, strip, map: frame } = placed;
  const enabled = placed.controls.filter((q) => q.enabled !== false);
  if (!enabled.length) return undefined;
  // S and t are affine in the pixels: their steps along a column and a row.
  const [S00, t00] = strip.toST(0, 0),
    [S10, t10] = strip.toST(1, 0),
    [S01, t01] = strip.toST(0, 1);
  const [a, b, c] = [S10 - S00, S01 - S00, S00],
    [a2, b2, c2] = [t10 - t00, t01 - t00, t00];
  const { geographic, lonRef } = pane;
  const world = (col: Float64Array, row: Float64Array, x: Float64Array, y: Float64Array) => {
    const n = col.length,
      S = new Float64Array(n),
      t = new Float64Array(n);
    for (let i = 0; i < n; i++) {
      S[i] = a * col[i]! + b * row[i]! + c;
      t[i] = a2 * col[i]! + b2 * row[i]! + c2;
    }
    fit.toMapInto(S, t, x, y);
    for (let i = 0; i < n; i++) {
      if (!geographic) {
        y[i] = -y[i]!;
        continue;
      }
      const [lon, lat] = frame.fromPlanar(x[i]!, y[i]!);
      x[i] = mercatorX(wrapNear(lon, lonRef), 256);
      y[i] = mercatorY(lat, 256);
    }
  };
  // Across: the flight line, the enabled controls and the targets (a loop: there may be very many).
  let low = 0,
    high = 0;
  const across = (t: number) => {
    if (t < low) low = t;
    if (t > high) high = t;
  };
  enabled.forEach((q) => across(q.t));
  for (let i = 0; i < placed.targetT.length; i++) across(placed.targetT[i]!);
  const along = enabled.map((q) => q.S);
  return {
    ...(size ? { pyramid: size } : {}),
    ...{ world, S: [a, b, c], t: [a2, b2, c2] },
    ...{ covered: [Math.min(...along), Math.max(...along)], across: [low, high] },
  } as const;
}
