/** What one drawing of a rectified strip hands its drawer (WebGL or Canvas 2D): the triangles, the view, the outlines. */
import type { Pyramid } from "../image/messages";
import type { Triangle } from "./mesh";

/** Past this many screen pixels per level pixel, pixels are drawn as squares (as the strip pane does). */
export const CRISP_ABOVE = 2;
/** Each triangle is grown by this many CSS pixels about its centroid, so neighbours overlap and no seam shows between them. */
export const SEAM_PX = 0.5;

export type Pt = readonly [number, number];

export interface RectifiedFrame {
  readonly pyramid: Pyramid;
  /** World pixels at zoom 0 (the triangles' x, y) times `scale`, less `origin`, are the canvas's CSS pixels. */
  readonly triangles: readonly Triangle[];
  readonly scale: number;
  readonly origin: { readonly x: number; readonly y: number };
  /** Device pixels per CSS pixel. */
  readonly ratio: number;
  /** The drawn part's outline (the image is clipped to it), and the parts beyond the end controls, in CSS pixels. */
  readonly outline: readonly Pt[];
  readonly extrapolated: readonly (readonly Pt[])[];
  /** S at a strip pixel, affine: S = a col + b row + c. */
  readonly S: readonly [number, number, number];
  /** The S of the first and last enabled controls: beyond them the fit extrapolates. */
  readonly covered: readonly [number, number];
}

/** Draws frames on one canvas. */
export interface RectifiedDrawer {
  /** Clear the canvas (its size set already), then draw the frames (strips), the last on top. */
  draw(frames: readonly RectifiedFrame[]): void;
  /** Let go of what it holds (textures). */
  dispose(): void;
}

/** A triangle's vertices in CSS pixels, and the affine map (u, v) -> (x, y) of its strip pixels: x = A u + C v + E, y = B u + D v + F. */
export function onScreen(
  tr: Triangle,
  scale: number,
  origin: { readonly x: number; readonly y: number },
):
  | {
      xs: [number, number, number];
      ys: [number, number, number];
      A: number;
      B: number;
      C: number;
      D: number;
      E: number;
      F: number;
    }
  | undefined {
  const xs = tr.x.map((x) => x * scale - origin.x) as [number, number, number],
    ys = tr.y.map((y) => y * scale - origin.y) as [number, number, number];
  const [u0, u1, u2] = tr.u,
    [v0, v1, v2] = tr.v;
  const det = (u1 - u0) * (v2 - v0) - (u2 - u0) * (v1 - v0);
  if (!(Math.abs(det) > 0)) return undefined;
  const A = ((xs[1] - xs[0]) * (v2 - v0) - (xs[2] - xs[0]) * (v1 - v0)) / det,
    C = ((xs[2] - xs[0]) * (u1 - u0) - (xs[1] - xs[0]) * (u2 - u0)) / det,
    B = ((ys[1] - ys[0]) * (v2 - v0) - (ys[2] - ys[0]) * (v1 - v0)) / det,
    D = ((ys[2] - ys[0]) * (u1 - u0) - (ys[1] - ys[0]) * (u2 - u0)) / det;
  return { xs, ys, A, B, C, D, E: xs[0] - A * u0 - C * v0, F: ys[0] - B * u0 - D * v0 };
}

/** The triangle's corners pushed SEAM_PX out from its centroid, in the same units. */
export function grown(xs: readonly number[], ys: readonly number[]): { x: number[]; y: number[] } {
  const cx = (xs[0]! + xs[1]! + xs[2]!) / 3,
    cy = (ys[0]! + ys[1]! + ys[2]!) / 3;
  const x: number[] = [],
    y: number[] = [];
  for (let k = 0; k < 3; k++) {
    const dx = xs[k]! - cx,
      dy = ys[k]! - cy,
      d = Math.hypot(dx, dy) || 1;
    x.push(xs[k]! + (SEAM_PX * dx) / d);
    y.push(ys[k]! + (SEAM_PX * dy) / d);
  }
  return { x, y };
}
