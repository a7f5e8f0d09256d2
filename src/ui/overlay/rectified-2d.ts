/**
 * The rectified strip drawn by Canvas 2D, where WebGL 2 is not to be had (a browser without a GPU
 * that no longer falls back to software WebGL): each triangle clipped (grown by SEAM_PX) and its
 * level's chunks drawn with the canvas transform of its affine map, the whole clipped to the drawn
 * part's outline; the extrapolated parts hatched. Several strips are drawn in turn, each within
 * its own outline (the outlines themselves are the footprints' SVG). About twice as slow as WebGL
 * here (docs/overlay.md).
 */
import type { Level, Pyramid } from "../image/messages";
import { builtLevel, chooseLevel, rectsTouching } from "../image/pyramid";
import { CRISP_ABOVE, grown, onScreen, type Pt, type RectifiedDrawer, type RectifiedFrame } from "./frame";
import type { Triangle } from "./mesh";

export class Canvas2dDrawer implements RectifiedDrawer {
  private hatch: CanvasPattern | null = null;

  constructor(private readonly ctx: CanvasRenderingContext2D) {}

  draw(frames: readonly RectifiedFrame[]): void {
    const ctx = this.ctx;
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.clearRect(0, 0, ctx.canvas.width, ctx.canvas.height);
    for (const f of frames) this.strip(f);
  }

  /** One strip: its triangles within its outline, its extrapolated parts hatched. */
  private strip(f: RectifiedFrame): void {
    const ctx = this.ctx,
      r = f.ratio;
    // Within the drawn part only (the triangles cover its bounds, wider where the flight line is tilted).
    ctx.save();
    ctx.setTransform(r, 0, 0, r, 0, 0);
    polygonPath(ctx, f.outline);
    ctx.clip();
    for (const tr of f.triangles) this.triangle(f, tr);
    ctx.restore();
    ctx.setTransform(r, 0, 0, r, 0, 0);
    this.hatch ??= hatchPattern(ctx);
    for (const part of f.extrapolated) fillPolygon(ctx, part, this.hatch);
  }

  dispose(): void {
    this.hatch = null;
  }

  /** One triangle: clipped (grown by SEAM_PX), the level's chunks drawn through its affine map. */
  private triangle(f: RectifiedFrame, tr: Triangle): void {
    const ctx = this.ctx,
      r = f.ratio;
    const m = onScreen(tr, f.scale, f.origin);
    if (!m) return;
    const { A, B, C, D, E, F } = m;
    const level = this.level(f.pyramid, r * Math.sqrt(Math.abs(A * D - B * C)));
    if (!level) return;
    const g = level.factor;
    ctx.save();
    ctx.setTransform(r, 0, 0, r, 0, 0);
    const clip = grown(m.xs, m.ys);
    ctx.beginPath();
    ctx.moveTo(clip.x[0]!, clip.y[0]!);
    ctx.lineTo(clip.x[1]!, clip.y[1]!);
    ctx.lineTo(clip.x[2]!, clip.y[2]!);
    ctx.closePath();
    ctx.clip();
    // Level pixel (p, q) is strip pixel (g p, g q).
    ctx.setTransform(r * A * g, r * B * g, r * C * g, r * D * g, r * E, r * F);
    const [u0, u1, u2] = tr.u,
      [v0, v1, v2] = tr.v;
    const umin = Math.min(u0, u1, u2) / g,
      umax = Math.max(u0, u1, u2) / g,
      vmin = Math.min(v0, v1, v2) / g,
      vmax = Math.max(v0, v1, v2) / g;
    for (const i of rectsTouching(level.chunks, umin - 1, umax + 1, vmin - 1, vmax + 1)) {
      const ch = level.chunks[i]!;
      ctx.drawImage(ch.bitmap, ch.x, ch.y);
    }
    ctx.restore();
  }

  /** The level for `screenPerPixel` device pixels per strip pixel, with the smoothing it wants (as PyramidLayer). */
  private level(pyramid: Pyramid, screenPerPixel: number): Level | undefined {
    const levels = pyramid.levels;
    const k = builtLevel(
      chooseLevel(screenPerPixel, levels.length),
      levels.map((l) => l.chunks.length > 0),
    );
    if (k === undefined) return undefined;
    const level = levels[k]!;
    this.ctx.imageSmoothingEnabled = screenPerPixel * level.factor < CRISP_ABOVE;
    this.ctx.imageSmoothingQuality = "medium";
    return level;
  }
}

/** Diagonal lines over a light wash: the extrapolated parts of the strip. */
function hatchPattern(ctx: CanvasRenderingContext2D): CanvasPattern | null {
  const tile = document.createElement("canvas");
  tile.width = tile.height = 8;
  const t = tile.getContext("2d");
  if (!t) return null;
  t.fillStyle = "rgb(255 255 255 / 45%)";
  t.fillRect(0, 0, 8, 8);
  t.strokeStyle = "rgb(60 60 60 / 70%)";
  t.lineWidth = 1;
  t.beginPath();
  t.moveTo(0, 8);
  t.lineTo(8, 0);
  t.stroke();
  return ctx.createPattern(tile, "repeat");
}

function polygonPath(ctx: CanvasRenderingContext2D, pts: readonly Pt[]): void {
  ctx.beginPath();
  pts.forEach(([x, y], i) => (i ? ctx.lineTo(x, y) : ctx.moveTo(x, y)));
  ctx.closePath();
}

function fillPolygon(ctx: CanvasRenderingContext2D, pts: readonly Pt[], fill: CanvasPattern | null): void {
  if (pts.length < 3 || !fill) return;
  polygonPath(ctx, pts);
  ctx.fillStyle = fill;
  ctx.fill();
}
