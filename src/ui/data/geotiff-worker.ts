/// <reference lib="webworker" />
/**
 * The GeoTIFF export's worker: the strip's full-resolution chunks (ImageBitmaps, cloned from the
 * page) read back into grey or RGB bytes, or for a 16-bit scan its file read again as rectify
 * reads it (the chunks have 8 bits), resampled through the project's fit and deflated; the file
 * goes back as a Blob. The page ends the worker to cancel.
 */
import { loadProjections } from "../../crs";
import { loadInverse, loadsOnDemand, loadModels } from "../../geometry";
import { readScan, type RasterImage } from "../../raster";
import { imageFromChunks, rectifiedGeoTiff, streamDeflate } from "./geotiff-export";
import type { GeoTiffReply, GeoTiffRequest } from "./geotiff-messages";

/** Share of the progress bar for reading the strip's pixels back; the rest is resampling. */
const READ_SHARE = 0.1;

const scope = self as unknown as DedicatedWorkerGlobalScope;
const post = (m: GeoTiffReply) => scope.postMessage(m);

scope.onmessage = async (e: MessageEvent<GeoTiffRequest>) => {
  const { project, pixel, nearest, chunks } = e.data;
  try {
    if (project.map.kind === "geographic") await loadProjections();
    if (loadsOnDemand(project.model)) await loadModels();
    // The resampler inverts every output pixel's map position through the fit.
    await loadInverse();
    const image = await stripImage(e.data);
    for (const c of chunks) c.bitmap.close();
    const out = await rectifiedGeoTiff(project, image, { pixel, nearest }, streamDeflate, (f) =>
      post({ type: "progress", fraction: READ_SHARE + (1 - READ_SHARE) * f, stage: "resampling" }),
    );
    const blob = new Blob(out.parts as Uint8Array<ArrayBuffer>[], { type: "image/tiff" });
    post({
      type: "done",
      blob,
      grid: out.grid,
      level: out.level,
      bands: image.bands,
      depth: image.depth,
      ...(out.world ? { world: out.world } : {}),
    });
  } catch (err) {
    post({ type: "error", message: err instanceof Error ? err.message : String(err) });
  }
};

/** The strip's pixels: its 16-bit file read again when there is one, else the chunks read back. */
async function stripImage({ width, height, chunks, source16 }: GeoTiffRequest): Promise<RasterImage> {
  if (source16) {
    post({ type: "progress", fraction: 0, stage: `reading the 16-bit samples of ${source16.name}` });
    let image: RasterImage;
    try {
      ({ image } = await readScan(source16.name, new Uint8Array(await source16.blob.arrayBuffer())));
    } catch (err) {
      throw new Error(`${source16.name}: ${err instanceof Error ? err.message : String(err)}`);
    }
    if (image.width !== width || image.height !== height)
      throw new Error(
        `${source16.name} is ${image.width} x ${image.height} pixels, the strip shown ${width} x ${height}`,
      );
    post({ type: "progress", fraction: READ_SHARE, stage: `reading the 16-bit samples of ${source16.name}` });
    return image;
  }
  post({ type: "progress", fraction: 0, stage: "reading the strip's pixels" });
  return imageFromChunks(width, height, chunks, (i) => {
    const c = chunks[i]!;
    const canvas = new OffscreenCanvas(c.w, c.h);
    const ctx = canvas.getContext("2d", { willReadFrequently: true })!;
    ctx.drawImage(c.bitmap, 0, 0);
    post({ type: "progress", fraction: (READ_SHARE * (i + 1)) / chunks.length, stage: "reading the strip's pixels" });
    return ctx.getImageData(0, 0, c.w, c.h).data;
  });
}
