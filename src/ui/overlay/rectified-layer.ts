/** The strip drawn rectified on the map pane: its pyramid through the mesh of the current fit, one canvas over the view. */
import L from "leaflet";
import type { Level, Pyramid } from "../image/messages";
import { builtLevel, chooseLevel, rectsTouching } from "../image/pyramid";
import { meshRoots, meshTriangles, type Quad, type Triangle, type WorldOf } from "./mesh";
import { drawnBounds, drawnRanges, extrapolatedParts, footprint } from "./footprint";
import { GlDrawer } from "./rectified-gl";

/** The triangles' error on screen, in CSS pixels, at most. */
const TOLERANCE_PX = 0.25;
/**
 * While a control is dragged the strip follows each quick fit at this error, for about a quarter
 * of the triangles (the error goes with the square of a quad's side); the drop draws it exact.
 */
const DRAG_TOLERANCE_PX = 1;
/** Each triangle's clip is grown by this many CSS pixels, so neighbours overlap and no seam shows between them. */
const SEAM_PX = 0.5;
/** Past this many screen pixels per level pixel, pixels are drawn as squares (as the strip pane does). */
const CRISP_ABOVE = 2;
/** Device pixels per CSS pixel drawn at most (as the image layers). */
const MAX_PIXEL_RATIO = 4;

/** The rectified strip's opacity until a person sets another: the map shows through. */
export const RECTIFIED_OPACITY = 0.8;

/** What the layer draws: the strip's pyramid through a fit, and the strip's S to mark the extrapolated parts. */
export interface RectifiedInput {
  readonly pyramid: Pyramid;
  /** Strip pixels to the pane's world pixels at zoom 0, through the current fit. */
  readonly world: WorldOf;
  /** S and t at a strip pixel, affine: S = a col + b row + c. */
  readonly S: readonly [a: number, b: number, c: number];
  readonly t: readonly [a: number, b: number, c: number];
  /** The S of the first and last enabled controls: beyond them the fit extrapolates. */
  readonly covered: readonly [number, number];
  /** The least and largest t of the enabled controls and the targets (and 0, the flight line). */
  readonly across: readonly [number, number];
}

/** Statistics of the last drawing, for tests and the drag log. */
export interface RectifiedStats {
  readonly triangles: number;
  /** The error the triangles were drawn to, in CSS pixels. */
  readonly tolerance: number;
  /** The whole drawing, and the mesh's part of it (roots and refinement), in ms. */
  readonly ms: number;
  readonly meshMs: number;
  /** With `flush` set: the drawing until its pixels are done (one read back), in ms. */
  readonly flushedMs?: number;
}

/**
 * The rectified strip: one canvas the size of the view, in its own pane under the points and
 * lines, redrawn when the view moves and when the fit changes (a drag's quick fit included). Each
 * triangle of the mesh is clipped and drawn with the canvas transform its affine map gives, from
 * the pyramid level that suits its scale. The parts beyond the end controls are hatched, and the
 * swath's outline is drawn.
 */
export class RectifiedLayer extends L.Layer {
  private canvas: HTMLCanvasElement | undefined;
  private input: RectifiedInput | undefined;
  private roots: Quad[] = [];
  private opacity = RECTIFIED_OPACITY;
  private hatch: CanvasPattern | null = null;
  stats: RectifiedStats = { triangles: 0, tolerance: 0, ms: 0, meshMs: 0 };
  /** When the roots were last measured, and how long they took. */
  private rootsMs = 0;

  constructor(private readonly paneName: string) {
    super();
  }

  /** Scratch: "webgl" draws through GlDrawer (?overlay=webgl); `flush` waits for the pixels in the stats. */
  renderer: "2d" | "webgl" = new URLSearchParams(window.location.search).get("overlay") === "webgl" ? "webgl" : "2d";
  flush = false;
  private gl: GlDrawer | undefined;

  /** What the hatching means, shown while a strip is drawn. */
  private readonly legend = new L.Control({ position: "bottomleft" });
  private readonly legendText = L.DomUtil.create("div", "unbend-rectified-legend");

  override onAdd(map: L.Map): this {
    this.legendText.textContent = "Strip rectified by the fit; hatched: beyond the end controls (extrapolated)";
    this.legendText.hidden = !this.input;
    this.legend.onAdd = () => this.legendText;
    this.legend.addTo(map);
    const canvas = L.DomUtil.create("canvas", "leaflet-zoom-hide unbend-rectified");
    canvas.style.opacity = String(this.opacity);
    if (this.renderer === "webgl") {
      const gl = canvas.getContext("webgl2", { preserveDrawingBuffer: true, antialias: false });
      if (gl) this.gl = new GlDrawer(gl);
    }
    map.getPane(this.paneName)!.appendChild(canvas);
    this.canvas = canvas;
    map.on("moveend zoomend resize viewreset", this.reset, this);
    this.reset();
    return this;
  }

  override onRemove(map: L.Map): this {
    map.off("moveend zoomend resize viewreset", this.reset, this);
    this.legend.remove();
    this.canvas?.remove();
    this.canvas = undefined;
    return this;
  }

  /** Drawn at DRAG_TOLERANCE_PX rather than TOLERANCE_PX (a drag's frames). */
  private rough = false;

  /** Draw this strip through this fit (undefined: nothing); `rough` for a drag's frames. */
  set(input: RectifiedInput | undefined, rough = false): void {
    this.rough = rough;
    this.legendText.hidden = !input;
    if (input !== this.input) {
      this.input = input;
      const started = performance.now();
      const box = input && drawnBounds(input);
      this.roots = input && box ? meshRoots(input.world, ...box) : [];
      this.rootsMs = performance.now() - started;
    }
    this.draw();
  }

  setOpacity(opacity: number): void {
    this.opacity = opacity;
    if (this.canvas) this.canvas.style.opacity = String(opacity);
  }

  /** The canvas over the view again (after a pan, zoom or resize), and drawn. */
  private reset(): void {
    const map = this._map,
      canvas = this.canvas;
    if (!map || !canvas) return;
    const size = map.getSize(),
      r = Math.max(1, Math.min(MAX_PIXEL_RATIO, window.devicePixelRatio || 1));
    L.DomUtil.setPosition(canvas, map.containerPointToLayerPoint([0, 0]));
    canvas.width = Math.round(size.x * r);
    canvas.height = Math.round(size.y * r);
    canvas.style.width = `${size.x}px`;
    canvas.style.height = `${size.y}px`;
    this.hatch = null;
    this.draw();
  }

  private draw(): void {
    if (this.gl) {
      this.drawGl(this.gl);
      return;
    }
    const map = this._map,
      canvas = this.canvas,
      input = this.input;
    const ctx = canvas?.getContext("2d");
    if (!map || !canvas || !ctx) return;
    const started = performance.now();
    const r = canvas.width / Math.max(1, map.getSize().x);
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.clearRect(0, 0, canvas.width, canvas.height);
    if (!input) {
      this.stats = { triangles: 0, tolerance: 0, ms: 0, meshMs: 0 };
      return;
    }
    // World pixels at this zoom, less the canvas's top-left corner in them.
    const scale = map.options.crs!.scale(map.getZoom()) / (map.options.crs === L.CRS.EPSG3857 ? 256 : 1);
    const origin = map.getPixelOrigin().add(map.containerPointToLayerPoint([0, 0]));
    const size = map.getSize();
    const view = { scale, x0: origin.x, y0: origin.y, x1: origin.x + size.x, y1: origin.y + size.y };
    const screen = (x: number, y: number): [number, number] => [x * scale - origin.x, y * scale - origin.y];
    const outline = footprint(input).map(([x, y]) => screen(x, y));
    const meshStarted = performance.now();
    const tolerance = this.rough ? DRAG_TOLERANCE_PX : TOLERANCE_PX;
    const triangles = meshTriangles(input.world, this.roots, view, tolerance);
    const rootsMs = this.rootsMs,
      meshMs = rootsMs + performance.now() - meshStarted;
    this.rootsMs = 0;
    // Within the drawn part only (the roots cover its bounds, wider where the flight line is tilted).
    ctx.save();
    ctx.setTransform(r, 0, 0, r, 0, 0);
    polygonPath(ctx, outline);
    ctx.clip();
    for (const tr of triangles) this.triangle(ctx, input.pyramid, tr, scale, origin, r);
    ctx.restore();
    ctx.setTransform(r, 0, 0, r, 0, 0);
    this.hatch ??= hatchPattern(ctx);
    for (const part of extrapolatedParts(input))
      fillPolygon(
        ctx,
        part.map(([x, y]) => screen(x, y)),
        this.hatch,
      );
    strokePolygon(ctx, outline);
    const ms = rootsMs + performance.now() - started;
    if (this.flush) ctx.getImageData(0, 0, 1, 1);
    const flushedMs = this.flush ? rootsMs + performance.now() - started : undefined;
    this.stats = {
      triangles: triangles.length,
      tolerance,
      ms,
      meshMs,
      ...(flushedMs === undefined ? {} : { flushedMs }),
    };
  }

  /** The same drawing through WebGL (scratch, for the measurement). */
  private drawGl(gl: GlDrawer): void {
    const map = this._map,
      canvas = this.canvas,
      input = this.input;
    if (!map || !canvas) return;
    const started = performance.now();
    const r = canvas.width / Math.max(1, map.getSize().x);
    if (!input) {
      gl.draw(undefined, [], 1, { x: 0, y: 0 }, r, undefined, []);
      this.stats = { triangles: 0, tolerance: 0, ms: 0, meshMs: 0 };
      return;
    }
    const scale = map.options.crs!.scale(map.getZoom()) / (map.options.crs === L.CRS.EPSG3857 ? 256 : 1);
    const origin = map.getPixelOrigin().add(map.containerPointToLayerPoint([0, 0]));
    const size = map.getSize();
    const view = { scale, x0: origin.x, y0: origin.y, x1: origin.x + size.x, y1: origin.y + size.y };
    const outline = footprint(input).map(([x, y]): [number, number] => [x * scale - origin.x, y * scale - origin.y]);
    const meshStarted = performance.now();
    const tolerance = this.rough ? DRAG_TOLERANCE_PX : TOLERANCE_PX;
    const triangles = meshTriangles(input.world, this.roots, view, tolerance);
    const rootsMs = this.rootsMs,
      meshMs = rootsMs + performance.now() - meshStarted;
    this.rootsMs = 0;
    const cut = { S: input.S, t: input.t, keep: drawnRanges(input), covered: input.covered };
    gl.draw(input.pyramid, triangles, scale, origin, r, cut, outline);
    const ms = rootsMs + performance.now() - started;
    if (this.flush) gl.finish();
    const flushedMs = this.flush ? rootsMs + performance.now() - started : undefined;
    this.stats = {
      triangles: triangles.length,
      tolerance,
      ms,
      meshMs,
      ...(flushedMs === undefined ? {} : { flushedMs }),
    };
  }

  /** One triangle: clipped (grown by SEAM_PX), the level's chunks drawn through its affine map. */
  private triangle(
    ctx: CanvasRenderingContext2D,
    pyramid: Pyramid,
    tr: Triangle,
    scale: number,
    origin: L.Point,
    r: number,
  ): void {
    const xs = tr.x.map((x) => x * scale - origin.x),
      ys = tr.y.map((y) => y * scale - origin.y);
    // The affine map (u, v) -> (x, y) of the three vertices: x = A u + C v + E, y = B u + D v + F.
    const [u0, u1, u2] = tr.u,
      [v0, v1, v2] = tr.v;
    const det = (u1 - u0) * (v2 - v0) - (u2 - u0) * (v1 - v0);
    if (!(Math.abs(det) > 0)) return;
    const A = ((xs[1]! - xs[0]!) * (v2 - v0) - (xs[2]! - xs[0]!) * (v1 - v0)) / det,
      C = ((xs[2]! - xs[0]!) * (u1 - u0) - (xs[1]! - xs[0]!) * (u2 - u0)) / det,
      B = ((ys[1]! - ys[0]!) * (v2 - v0) - (ys[2]! - ys[0]!) * (v1 - v0)) / det,
      D = ((ys[2]! - ys[0]!) * (u1 - u0) - (ys[1]! - ys[0]!) * (u2 - u0)) / det;
    const E = xs[0]! - A * u0 - C * v0,
      F = ys[0]! - B * u0 - D * v0;
    const level = this.level(ctx, pyramid, r * Math.sqrt(Math.abs(A * D - B * C)));
    if (!level) return;
    const g = level.factor;
    ctx.save();
    ctx.setTransform(r, 0, 0, r, 0, 0);
    ctx.beginPath();
    const cx = (xs[0]! + xs[1]! + xs[2]!) / 3,
      cy = (ys[0]! + ys[1]! + ys[2]!) / 3;
    for (let k = 0; k < 3; k++) {
      const dx = xs[k]! - cx,
        dy = ys[k]! - cy,
        d = Math.hypot(dx, dy) || 1;
      const px = xs[k]! + (SEAM_PX * dx) / d,
        py = ys[k]! + (SEAM_PX * dy) / d;
      if (k === 0) ctx.moveTo(px, py);
      else ctx.lineTo(px, py);
    }
    ctx.closePath();
    ctx.clip();
    // Level pixel (p, q) is strip pixel (g p, g q).
    ctx.setTransform(r * A * g, r * B * g, r * C * g, r * D * g, r * E, r * F);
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
  private level(ctx: CanvasRenderingContext2D, pyramid: Pyramid, screenPerPixel: number): Level | undefined {
    const levels = pyramid.levels;
    const k = builtLevel(
      chooseLevel(screenPerPixel, levels.length),
      levels.map((l) => l.chunks.length > 0),
    );
    if (k === undefined) return undefined;
    const level = levels[k]!;
    ctx.imageSmoothingEnabled = screenPerPixel * level.factor < CRISP_ABOVE;
    ctx.imageSmoothingQuality = "medium";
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

function polygonPath(ctx: CanvasRenderingContext2D, pts: readonly (readonly [number, number])[]): void {
  ctx.beginPath();
  pts.forEach(([x, y], i) => (i ? ctx.lineTo(x, y) : ctx.moveTo(x, y)));
  ctx.closePath();
}

function fillPolygon(
  ctx: CanvasRenderingContext2D,
  pts: readonly (readonly [number, number])[],
  fill: CanvasPattern | null,
): void {
  if (pts.length < 3 || !fill) return;
  polygonPath(ctx, pts);
  ctx.fillStyle = fill;
  ctx.fill();
}

function strokePolygon(ctx: CanvasRenderingContext2D, pts: readonly (readonly [number, number])[]): void {
  if (pts.length < 3) return;
  polygonPath(ctx, pts);
  ctx.strokeStyle = "#1f2328";
  ctx.lineWidth = 1.5;
  ctx.stroke();
}
