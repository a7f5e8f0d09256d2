import L from "leaflet";
import type { Pyramid } from "./messages";
import { builtLevel, chooseLevel, imageBoxOf, rectsTouching, type Affine } from "./pyramid";

/** Tile side in screen pixels. */
const TILE = 256;
/** Past this many screen pixels per level pixel, pixels are drawn as squares (no smoothing): the scan as it is. */
const CRISP_ABOVE = 2;

/**
 * An image pyramid drawn on an L.CRS.Simple pane through any affine placement (a world file's
 * rotation and shear included): each tile draws, with the canvas transform, the chunks of the
 * level that suits the zoom. The canvas does the inverse mapping per pixel.
 */
export class PyramidLayer extends L.GridLayer {
  constructor(private readonly pyramid: Pyramid, private readonly place: Affine) {
    const [a, b, c, d, e, f] = place;
    const corners = [[0, 0], [pyramid.width, 0], [0, pyramid.height], [pyramid.width, pyramid.height]].map(([u, v]) => L.latLng(d * u! + e * v! + f, a * u! + b * v! + c));
    super({ tileSize: TILE, minZoom: -20, maxZoom: 20, bounds: L.latLngBounds(corners), updateWhenZooming: false, keepBuffer: 1, className: "unbend-image-layer" });
  }

  protected override createTile(coords: L.Coords): HTMLElement {
    const canvas = document.createElement("canvas");
    canvas.width = canvas.height = TILE;
    const ctx = canvas.getContext("2d");
    if (!ctx) return canvas;
    // CRS.Simple: at zoom z a pane unit is 2^z screen pixels; screen y runs against lat.
    const s = 2 ** coords.z, x0 = coords.x * TILE, y0 = coords.y * TILE;
    const [a, b, c, d, e, f] = this.place;
    const screenPerPixel = s * Math.sqrt(Math.abs(a * e - b * d));
    const levels = this.pyramid.levels;
    const k = builtLevel(chooseLevel(screenPerPixel, levels.length), levels.map((l) => l.chunks.length > 0));
    if (k === undefined) return canvas;
    const level = levels[k]!, g = level.factor;
    ctx.imageSmoothingEnabled = screenPerPixel * g < CRISP_ABOVE;
    ctx.imageSmoothingQuality = "medium";
    // The tile's box in image positions, then in level pixels, to skip the chunks it misses.
    const box = imageBoxOf(this.place, x0 / s, (x0 + TILE) / s, -(y0 + TILE) / s, -y0 / s);
    // Level pixel (p, q) is image position (g p, g q); to tile pixels through the placement.
    ctx.setTransform(s * g * a, -s * g * d, s * g * b, -s * g * e, s * c - x0, -s * f - y0);
    for (const i of rectsTouching(level.chunks, box.u0 / g - 1, box.u1 / g + 1, box.v0 / g - 1, box.v1 / g + 1)) {
      const ch = level.chunks[i]!;
      ctx.drawImage(ch.bitmap, ch.x, ch.y);
    }
    return canvas;
  }
}
