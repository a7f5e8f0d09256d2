/** Strips drawn rectified on the map pane: each one's pyramid through the mesh of its fit, one canvas over the view. */
import L from "leaflet";
import type { Pyramid } from "../image/messages";
import { drawnBounds, extrapolatedParts, footprint } from "./footprint";
import type { Pt, RectifiedDrawer, RectifiedFrame } from "./frame";
import { meshRoots, meshTriangles, type Quad, type WorldOf } from "./mesh";

/** The triangles' error on screen, in CSS pixels, at most. */
const TOLERANCE_PX = 0.25;
/**
 * While a control is dragged the strip follows each quick fit at this error, for about a quarter
 * of the triangles (the error goes with the square of a quad's side); the drop draws it exact.
 */
const DRAG_TOLERANCE_PX = 1;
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

/** One strip drawn: its input, its mesh's roots, and its outlines in world pixels at zoom 0 (the same at every view). */
interface Drawn {
  readonly input: RectifiedInput;
  readonly roots: Quad[];
  readonly outline: readonly Pt[];
  readonly extrapolated: Pt[][];
}

/** Statistics of the last drawing, for tests and the drag log. */
export interface RectifiedStats {
  readonly triangles: number;
  /** The error the triangles were drawn to, in CSS pixels. */
  readonly tolerance: number;
  /** The whole drawing, and the mesh's part of it (roots and refinement), in ms. */
  readonly ms: number;
  readonly meshMs: number;
  /** What drew it: WebGL 2, or Canvas 2D where WebGL 2 is not to be had. */
  readonly renderer: "webgl" | "2d" | "none";
  /** How many times the layer has drawn (a drag's frames do not redraw the other strips' layer). */
  readonly draws: number;
}

/**
 * Rectified strips: one canvas the size of the view, in its own pane under the points and lines,
 * redrawn when the view moves and when a fit changes (a drag's quick fit included). Each
 * triangle of a strip's mesh is drawn through its affine map from the pyramid level that suits
 * its scale, by WebGL 2 (rectified-gl.ts) or, without it, Canvas 2D (rectified-2d.ts); the strips
 * in the order given, the last on top. The parts beyond the end controls are hatched; the
 * outlines are the footprints' (footprints.ts).
 */
export class RectifiedLayer extends L.Layer {
  private canvas: HTMLCanvasElement | undefined;
  private drawn: Drawn[] = [];
  private opacity = RECTIFIED_OPACITY;
  private drawer: RectifiedDrawer | undefined;
  private renderer: RectifiedStats["renderer"] = "none";
  stats: RectifiedStats = { triangles: 0, tolerance: 0, ms: 0, meshMs: 0, renderer: "none", draws: 0 };
  /** How long the roots of the strips set last took (counted in the next drawing's time). */
  private rootsMs = 0;
  private draws = 0;

  /** `legend`: this layer says what the hatching means while it draws (one layer of a pane's does). */
  constructor(
    private readonly paneName: string,
    private readonly look: { readonly legend?: boolean; readonly className?: string } = {},
  ) {
    super();
  }

  /** What the hatching means, shown while a strip is drawn. */
  private readonly legend = new L.Control({ position: "bottomleft" });
  private readonly legendText = L.DomUtil.create("div", "unbend-rectified-legend");

  override onAdd(map: L.Map): this {
    if (this.look.legend !== false) {
      this.legendText.textContent = "Strip rectified by the fit; hatched: beyond the end controls (extrapolated)";
      this.legendText.hidden = !this.drawn.length;
      this.legend.onAdd = () => this.legendText;
      this.legend.addTo(map);
    }
    const canvas = L.DomUtil.create("canvas", `leaflet-zoom-hide ${this.look.className ?? "unbend-rectified"}`);
    canvas.style.opacity = String(this.opacity);
    map.getPane(this.paneName)!.appendChild(canvas);
    this.canvas = canvas;
    this.drawerFor(canvas);
    map.on("moveend zoomend resize viewreset", this.reset, this);
    this.reset();
    return this;
  }

  override onRemove(map: L.Map): this {
    map.off("moveend zoomend resize viewreset", this.reset, this);
    this.legend.remove();
    this.drawer?.dispose();
    this.drawer = undefined;
    this.canvas?.remove();
    this.canvas = undefined;
    return this;
  }

  /**
   * WebGL 2 where the browser gives it (kept through a lost and restored context), else Canvas 2D;
   * each drawer is fetched when first wanted (a chunk of its own, not in the page's first load),
   * and the strip drawn once it is here.
   */
  private drawerFor(canvas: HTMLCanvasElement): void {
    // Kept between frames, for the tests that read the canvas back.
    const gl = canvas.getContext("webgl2", { antialias: false, stencil: true, preserveDrawingBuffer: true });
    const ctx = gl ? null : canvas.getContext("2d");
    this.renderer = gl ? "webgl" : ctx ? "2d" : "none";
    const use = (make: () => RectifiedDrawer) => {
      if (this.canvas !== canvas) return; // removed meanwhile
      this.drawer = make();
      this.draw();
    };
    if (gl) {
      void import("./rectified-gl").then(({ GlDrawer }) => {
        use(() => new GlDrawer(gl));
        canvas.addEventListener("webglcontextlost", (e) => {
          e.preventDefault(); // so that it may come back
          this.drawer = undefined;
        });
        canvas.addEventListener("webglcontextrestored", () => use(() => new GlDrawer(gl)));
      });
    } else if (ctx) void import("./rectified-2d").then(({ Canvas2dDrawer }) => use(() => new Canvas2dDrawer(ctx)));
  }

  /** Drawn at DRAG_TOLERANCE_PX rather than TOLERANCE_PX (a drag's frames). */
  private rough = false;

  /** Draw this strip through this fit (undefined: nothing); `rough` for a drag's frames. */
  set(input: RectifiedInput | undefined, rough = false): void {
    this.setAll(input ? [input] : [], rough);
  }

  /** Draw these strips, the last on top; a strip given again as the same object keeps its mesh. */
  setAll(inputs: readonly RectifiedInput[], rough = false): void {
    this.rough = rough;
    this.legendText.hidden = !inputs.length;
    const started = performance.now();
    const kept = new Map(this.drawn.map((d) => [d.input, d]));
    this.drawn = inputs.map((input) => kept.get(input) ?? drawnOf(input));
    this.rootsMs = performance.now() - started;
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
    this.draw();
  }

  private draw(): void {
    const map = this._map,
      canvas = this.canvas,
      drawer = this.drawer;
    if (!map || !canvas || !drawer) return;
    this.draws++;
    const started = performance.now();
    if (!this.drawn.length) {
      drawer.draw([]);
      this.stats = { triangles: 0, tolerance: 0, ms: 0, meshMs: 0, renderer: this.renderer, draws: this.draws };
      return;
    }
    const size = map.getSize();
    // World pixels at this zoom, less the canvas's top-left corner in them.
    const scale = map.options.crs!.scale(map.getZoom()) / (map.options.crs === L.CRS.EPSG3857 ? 256 : 1);
    const origin = map.getPixelOrigin().add(map.containerPointToLayerPoint([0, 0]));
    const view = { scale, x0: origin.x, y0: origin.y, x1: origin.x + size.x, y1: origin.y + size.y };
    const screen = (pts: readonly Pt[]) => pts.map(([x, y]) => [x * scale - origin.x, y * scale - origin.y] as const);
    const tolerance = this.rough ? DRAG_TOLERANCE_PX : TOLERANCE_PX;
    const ratio = canvas.width / Math.max(1, size.x);
    let meshMs = this.rootsMs,
      triangles = 0;
    const frames = this.drawn.map((d): RectifiedFrame => {
      const meshStarted = performance.now();
      const mesh = meshTriangles(d.input.world, d.roots, view, tolerance);
      meshMs += performance.now() - meshStarted;
      triangles += mesh.length;
      return {
        ...{ pyramid: d.input.pyramid, triangles: mesh, scale, origin, ratio },
        ...{ outline: screen(d.outline), extrapolated: d.extrapolated.map(screen) },
        ...{ S: d.input.S, covered: d.input.covered },
      };
    });
    drawer.draw(frames);
    const ms = this.rootsMs + performance.now() - started;
    this.rootsMs = 0;
    this.stats = { triangles, tolerance, ms, meshMs, renderer: this.renderer, draws: this.draws };
  }
}

/** A strip to draw: its mesh's roots over its drawn part, and its outlines. */
function drawnOf(input: RectifiedInput): Drawn {
  const box = drawnBounds(input);
  return {
    input,
    roots: box ? meshRoots(input.world, ...box) : [],
    outline: footprint(input),
    extrapolated: extrapolatedParts(input),
  };
}
