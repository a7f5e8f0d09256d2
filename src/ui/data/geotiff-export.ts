/**
 * The rectified strip as a GeoTIFF, as the export worker makes it: the same steps as the command
 * line's rectify (src/raster/rectified.ts), with the strip's pixels read back from the page's
 * decoded chunks and Deflate from the caller (CompressionStream in a browser). No DOM here.
 */
import { fitModel, givenOptions } from "../../geometry";
import { formatWorldFile } from "../../io";
import {
  Pyramid,
  geoKeys,
  outputBytes,
  outputSamples,
  outputSizeProblem,
  rasterCrs,
  rectifiedGrid,
  rectifiedSpec,
  rectifiedStrips,
  resampler,
  stripBytes,
  tiffLayout,
  worldOf,
  type OutputGrid,
  type RasterImage,
  type StripGeometry,
} from "../../raster";
import { deriveFrames, type Project } from "../../state";

/** Where a chunk of the strip's full-resolution level sits. */
export interface ChunkRect {
  readonly x: number;
  readonly y: number;
  readonly w: number;
  readonly h: number;
}

/**
 * The strip as one image from its chunks' RGBA pixels (`read(i)`: chunk i's w x h x 4 bytes, row
 * by row): grey (one sample a pixel) while every pixel has R = G = B, as a grey scan decoded by
 * the browser has; RGB as soon as one does not (the chunks read so far are read again).
 */
export function imageFromChunks(
  width: number,
  height: number,
  chunks: readonly ChunkRect[],
  read: (i: number) => ArrayLike<number>,
): RasterImage {
  let bands: 1 | 3 = 1;
  let data = new Uint8Array(width * height);
  const put = (c: ChunkRect, rgba: ArrayLike<number>): boolean => {
    for (let y = 0; y < c.h; y++) {
      let o = ((c.y + y) * width + c.x) * bands,
        i = y * c.w * 4;
      for (let x = 0; x < c.w; x++, i += 4) {
        const r = rgba[i]!,
          g = rgba[i + 1]!,
          b = rgba[i + 2]!;
        if (bands === 1) {
          if (r !== g || g !== b) return false;
          data[o++] = r;
        } else {
          data[o++] = r;
          data[o++] = g;
          data[o++] = b;
        }
      }
    }
    return true;
  };
  for (let i = 0; i < chunks.length; i++) {
    if (put(chunks[i]!, read(i))) continue;
    bands = 3;
    data = new Uint8Array(width * height * 3);
    for (let j = 0; j <= i; j++) put(chunks[j]!, read(j));
  }
  return { width, height, bands, depth: 8, data };
}

/** The output an export at `pixel` (default: the ground pixel) would make from samples of `depth` bits: its grid, bytes uncompressed, and why it is refused, if it is. */
export function exportSize(
  geom: StripGeometry,
  pixel: number | undefined,
  bands: 1 | 3,
  depth: 8 | 16,
): { grid: OutputGrid; bytes: number; problem?: string } | undefined {
  const grid = rectifiedGrid(geom, pixel);
  if (!grid) return undefined;
  const spec = outputSamples(bands, depth);
  const problem = outputSizeProblem(grid, spec);
  return { grid, bytes: outputBytes(grid, spec), ...(problem ? { problem } : {}) };
}

export interface ExportOptions {
  /** The output pixel in map units; the strip's ground pixel when not given. */
  readonly pixel?: number;
  readonly nearest?: boolean;
}

export interface GeoTiffExport {
  /** The file's parts in order (header, strips, directory). */
  readonly parts: Uint8Array[];
  readonly grid: OutputGrid;
  readonly level: number;
  /** The world file's text on a planar map. */
  readonly world?: string;
}

/**
 * The project fitted as rectify fits it (its model and k), the image resampled onto the grid, the
 * strips deflated one by one; `progress` hears the fraction of rows done. Throws with the reason
 * when the fit maps the strip nowhere, the output is too large, or the map's CRS has no GeoKeys.
 */
export async function rectifiedGeoTiff(
  project: Project,
  image: RasterImage,
  opts: ExportOptions,
  deflate: (raw: Uint8Array) => Promise<Uint8Array>,
  progress: (fraction: number) => void,
): Promise<GeoTiffExport> {
  const frames = deriveFrames(project);
  const fit = fitModel(project.model, frames.controls, givenOptions(project));
  const geom = { fit, frame: frames.strip, width: image.width, height: image.height };
  const grid = rectifiedGrid(geom, opts.pixel);
  if (!grid) throw new Error(`${project.model} maps the strip nowhere finite: no output grid`);
  const problem = outputSizeProblem(grid, outputSamples(image.bands, image.depth));
  if (problem) throw new Error(`${problem}: choose a larger pixel`);
  const keys = geoKeys(rasterCrs(project.name, project.map, frames.map.definition));
  const r = resampler(geom, new Pyramid(image), grid, { nearest: opts.nearest === true });
  const spec = rectifiedSpec(r, keys);
  const strips: Uint8Array[] = [];
  for (const { samples, done } of rectifiedStrips(spec, r)) {
    strips.push(await deflate(stripBytes({ ...spec, deflate: false }, samples)));
    progress(done);
  }
  const { header, tail } = tiffLayout(
    spec,
    strips.map((s) => s.length),
  );
  const world = project.map.kind === "planar" ? formatWorldFile(worldOf(grid)) : undefined;
  return { parts: [header, ...strips, ...tail], grid, level: r.level, ...(world ? { world } : {}) };
}

/** zlib-wrapped Deflate (TIFF compression 8) through the platform's CompressionStream. */
export async function streamDeflate(raw: Uint8Array): Promise<Uint8Array> {
  const stream = new Blob([raw as Uint8Array<ArrayBuffer>]).stream().pipeThrough(new CompressionStream("deflate"));
  return new Uint8Array(await new Response(stream).arrayBuffer());
}
