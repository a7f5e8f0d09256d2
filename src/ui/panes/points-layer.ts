/** Many points on a pane as one canvas layer (targets by the thousand), with labels up to a limit. */
import L from "leaflet";
import { FAST_POINTS } from "../limits";

/** Leaflet's SphericalMercator.MAX_LATITUDE: beyond it the projection is clamped. */
const MERCATOR_MAX_LAT = 85.0511287798;
const DEG = Math.PI / 180;

/** How a PointsLayer draws its points and the segments leading to them. */
export interface PointsStyle {
  readonly color: string;
  /** Dot radius in screen pixels. */
  readonly radius: number;
  /** Stroke only (a ring) instead of a filled dot. */
  readonly ring?: boolean;
  readonly segmentColor?: string;
}

/**
 * Many points on one canvas. The data are flat interleaved (lng, lat) arrays: x, y on an
 * L.CRS.Simple map (y up: pixel = (x, -y) * scale), lon, lat on a web Mercator (EPSG:3857) map,
 * projected in one loop without an object per point, so
 * that thousands of targets redraw within a frame while a control is dragged. Optional segments
 * (from[i] -> point i) draw the normal from each target to the flight path.
 */
export class PointsLayer extends L.Layer {
  private canvas: HTMLCanvasElement | undefined;
  private xy: Float64Array = new Float64Array(0);
  private from: Float64Array | undefined;

  constructor(private readonly style: PointsStyle) {
    super();
  }

  /** Replace the points (interleaved x, y) and the optional segment starts (same layout). */
  setData(xy: Float64Array, from?: Float64Array): this {
    this.xy = xy;
    this.from = from;
    this.redraw();
    return this;
  }

  override onAdd(map: L.Map): this {
    // Hidden during zoom animations, redrawn at the end of them.
    this.canvas = L.DomUtil.create("canvas", "unbend-points leaflet-zoom-hide");
    map.getPanes().overlayPane.appendChild(this.canvas);
    map.on("moveend zoomend resize viewreset", this.redraw, this);
    this.redraw();
    return this;
  }

  override onRemove(map: L.Map): this {
    map.off("moveend zoomend resize viewreset", this.redraw, this);
    this.canvas?.remove();
    this.canvas = undefined;
    return this;
  }

  /** The canvas's pixels, kept from one redraw to the next (many points are written into them directly). */
  private pixels: ImageData | undefined;
  /** The style's colour as one RGBA pixel in the platform's byte order. */
  private colour: number | undefined;

  /**
   * Many points as squares of `radius` CSS pixels written into the canvas's pixels and put back in
   * one call: a fillRect each was most of a drag frame's canvas work with 10,000 targets
   * (docs/overlay.md, "Drag frames"). The squares sit on whole device pixels (at most half one off).
   */
  private squares(
    ctx: CanvasRenderingContext2D,
    n: number,
    x: (i: number) => number,
    y: (i: number) => number,
    dpr: number,
  ): void {
    const w = ctx.canvas.width,
      h = ctx.canvas.height;
    if (this.pixels?.width !== w || this.pixels.height !== h) this.pixels = ctx.createImageData(w, h);
    const colour = (this.colour ??= pixelOf(this.style.color));
    const out = new Uint32Array(this.pixels.data.buffer),
      side = Math.max(1, Math.round(this.style.radius * dpr)),
      half = (this.style.radius * dpr) / 2;
    out.fill(0);
    for (let i = 0; i < n; i++) {
      const c0 = Math.round(x(i) * dpr - half),
        r0 = Math.round(y(i) * dpr - half);
      // NaN fails both: no square.
      if (!(c0 > -side && c0 < w && r0 > -side && r0 < h)) continue;
      const from = c0 < 0 ? 0 : c0,
        width = (c0 + side > w ? w : c0 + side) - from,
        last = r0 + side > h ? h : r0 + side;
      // A loop, not fill(): a call a row of four pixels cost more than the writes.
      for (let row = r0 < 0 ? 0 : r0; row < last; row++) {
        const k0 = row * w + from;
        for (let k = 0; k < width; k++) out[k0 + k] = colour;
      }
    }
    ctx.putImageData(this.pixels, 0, 0);
  }

  private redraw(): void {
    const map = this._map as L.Map | undefined;
    const canvas = this.canvas;
    if (!map || !canvas) return;
    // How many points the layer holds, for the browser tests (the canvas has no elements to count).
    canvas.dataset.points = String(this.xy.length >> 1);
    const size = map.getSize(),
      dpr = window.devicePixelRatio || 1;
    L.DomUtil.setPosition(canvas, map.containerPointToLayerPoint([0, 0]));
    const w = Math.round(size.x * dpr),
      h = Math.round(size.y * dpr);
    // Resizing reallocates the canvas: only when the map's size changed.
    if (canvas.width !== w || canvas.height !== h) {
      canvas.style.width = `${size.x}px`;
      canvas.style.height = `${size.y}px`;
      canvas.width = w;
      canvas.height = h;
    }
    const ctx = canvas.getContext("2d");
    if (!ctx) return;
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.clearRect(0, 0, w, h);
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    const s = map.options.crs!.scale(map.getZoom());
    const o = map.getPixelBounds().min!;
    let px = (x: number) => x * s - o.x,
      py = (y: number) => -y * s - o.y;
    if (map.options.crs === L.CRS.EPSG3857) {
      // Leaflet's spherical Mercator and its transformation (0.5 / pi R), in closed form.
      px = (lon: number) => (lon / 360 + 0.5) * s - o.x;
      py = (lat: number) => {
        const phi = Math.max(-MERCATOR_MAX_LAT, Math.min(MERCATOR_MAX_LAT, lat)) * DEG;
        return (0.5 - Math.log(Math.tan(Math.PI / 4 + phi / 2)) / (2 * Math.PI)) * s - o.y;
      };
    } else if (map.options.crs !== L.CRS.Simple) {
      throw new Error("PointsLayer draws on L.CRS.Simple or L.CRS.EPSG3857 maps only");
    }
    const n = this.xy.length >> 1,
      from = this.from,
      xy = this.xy;
    const many = n > FAST_POINTS;
    if (from && !many) {
      ctx.beginPath();
      for (let i = 0; i < n; i++) {
        ctx.moveTo(px(from[2 * i]!), py(from[2 * i + 1]!));
        ctx.lineTo(px(xy[2 * i]!), py(xy[2 * i + 1]!));
      }
      ctx.strokeStyle = this.style.segmentColor ?? this.style.color;
      ctx.lineWidth = 1;
      ctx.stroke();
    }
    const r = this.style.radius;
    if (many) {
      this.squares(
        ctx,
        n,
        (i) => px(xy[2 * i]!),
        (i) => py(xy[2 * i + 1]!),
        dpr,
      );
      return;
    }
    ctx.beginPath();
    for (let i = 0; i < n; i++) {
      const x = px(xy[2 * i]!),
        y = py(xy[2 * i + 1]!);
      if (x < -r || y < -r || x > size.x + r || y > size.y + r) continue;
      ctx.moveTo(x + r, y);
      ctx.arc(x, y, r, 0, 2 * Math.PI);
    }
    ctx.lineWidth = 1.5;
    ctx.strokeStyle = this.style.color;
    if (!this.style.ring) {
      ctx.fillStyle = this.style.color;
      ctx.globalAlpha = 0.6;
      ctx.fill();
      ctx.globalAlpha = 1;
    }
    ctx.stroke();
  }
}

/** A CSS colour as one opaque RGBA pixel, as a Uint32 in the platform's byte order (ImageData's). */
function pixelOf(colour: string): number {
  const ctx = document.createElement("canvas").getContext("2d", { willReadFrequently: true });
  if (!ctx) return 0;
  ctx.fillStyle = colour;
  ctx.fillRect(0, 0, 1, 1);
  const [r, g, b] = ctx.getImageData(0, 0, 1, 1).data;
  return new Uint32Array(Uint8Array.of(r!, g!, b!, 255).buffer)[0]!;
}
