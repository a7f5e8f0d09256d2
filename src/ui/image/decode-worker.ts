/**
 * The decoding worker: a file's bytes in, a pyramid of ImageBitmaps out (transferred, not
 * copied), with progress on the way. PNG, JPEG and WebP are decoded by the browser
 * (createImageBitmap); TIFF by geotiff, loaded only when a TIFF comes. Nothing here blocks the
 * page: the main thread only receives the finished bitmaps.
 */
import { ImageRefused as Refused, type Chunk, type DecodeReply, type DecodeRequest, type Level } from "./messages";
import { MAX_PIXELS, blobBytes, headerSize, sizeProblem } from "./header-size";
import { chunkGrid, levelSizes } from "./pyramid";
import { FORMAT_NAMES, sniffFormat } from "./sniff";

/** The levels from this one up go to the page before the finer ones: a 1/16-size first view. */
const FIRST_VIEW_LEVEL = 2;
/** Share of the progress bar for decoding; the rest is building the levels. */
const DECODE_SHARE = 0.6;
/** A PNG's bytes up to its IHDR's bit depth (byte 24) and colour type (25). */
const PNG_HEAD_BYTES = 26;
/** PNG colour type 3: palette (never 16 bits). */
const PNG_PALETTE = 3;

interface WorkerScope {
  onmessage: ((e: MessageEvent<DecodeRequest>) => void) | null;
  postMessage(message: DecodeReply, transfer?: Transferable[]): void;
}
const scope = self as unknown as WorkerScope;

scope.onmessage = (e) => {
  void open(e.data).catch((err: unknown) => {
    const message =
      err instanceof Refused
        ? err.message
        : `'${e.data.name}' could not be read: ${err instanceof Error ? err.message : String(err)}`;
    scope.postMessage({ id: e.data.id, type: "error", message });
  });
};

async function open({ id, name, blob }: DecodeRequest): Promise<void> {
  const say = (fraction: number, stage: string) => scope.postMessage({ id, type: "progress", fraction, stage });
  say(0, `reading ${name}`);
  const head = new Uint8Array(await blob.slice(0, PNG_HEAD_BYTES).arrayBuffer());
  const format = sniffFormat(head);
  if (!format)
    throw new Refused(
      `'${name}' is not an image this app opens (PNG, JPEG, WebP or TIFF)${blob.size === 0 ? ": the file is empty" : ""}.`,
    );
  // The size its header states, before decoding: a small file can claim billions of pixels.
  const stated = await headerSize(format, blobBytes(blob), blob.size);
  const tooLarge = stated && sizeProblem(name, format, stated);
  if (tooLarge) throw new Refused(tooLarge);
  say(0.02, `decoding ${name} (${FORMAT_NAMES[format]})`);
  let full: ImageBitmap, note: string | undefined;
  // The browser and the levels keep 8 bits a sample: a 16-bit file goes along for the GeoTIFF export.
  let sixteen = format === "png" && head[24] === 16 && head[25] !== PNG_PALETTE;
  if (format === "tiff") {
    const { decodeTiff } = await import("./tiff");
    const tiff = await decodeTiff(await blob.arrayBuffer(), name, MAX_PIXELS, (f) =>
      say(0.02 + f * (DECODE_SHARE - 0.02), `decoding ${name} (TIFF)`),
    );
    note = tiff.note;
    sixteen = tiff.sixteen;
    full = await createImageBitmap(new ImageData(tiff.rgba, tiff.width, tiff.height));
  } else {
    try {
      full = await createImageBitmap(blob);
    } catch {
      throw new Refused(
        `'${name}' looks like ${FORMAT_NAMES[format]} but could not be decoded: the file may be damaged or cut short.`,
      );
    }
    if (full.width * full.height > MAX_PIXELS) {
      full.close();
      throw new Refused(`'${name}' is too large to show (at most ${MAX_PIXELS / 1e6} million pixels).`);
    }
  }
  // Read the size now: closing a bitmap zeroes it.
  const width = full.width,
    height = full.height;
  const sizes = levelSizes(width, height);
  const total = sizes.reduce((s, z) => s + z.width * z.height, 0);
  // The levels' pixels first: each drawn from the one before at half size (bilinear at exactly
  // 1:2 averages 2 x 2 pixels), far quicker than resizing with createImageBitmap.
  const sources: (ImageBitmap | OffscreenCanvas)[] = [full];
  for (const size of sizes.slice(1)) {
    const smaller = new OffscreenCanvas(size.width, size.height);
    const ctx = smaller.getContext("2d")!;
    ctx.imageSmoothingQuality = "low";
    ctx.drawImage(sources.at(-1)!, 0, 0, size.width, size.height);
    sources.push(smaller);
  }
  // Then cut them into chunks, coarsest first: the coarse levels go to the page as a first view
  // while the fine ones (most of the work) are still being cut.
  const empty = (k: number): Level => ({
    factor: 2 ** k,
    width: sizes[k]!.width,
    height: sizes[k]!.height,
    chunks: [],
  });
  let levels = sizes.map((_, k) => empty(k)),
    transfer: Transferable[] = [],
    done = 0;
  const post = (complete: boolean) => {
    scope.postMessage(
      {
        id,
        type: "levels",
        pyramid: { width, height, levels, complete, ...(note ? { note } : {}), ...(sixteen ? { source16: blob } : {}) },
      },
      transfer,
    );
    levels = sizes.map((_, k) => empty(k));
    transfer = [];
  };
  for (let k = sizes.length - 1; k >= 0; k--) {
    const size = sizes[k]!,
      source = sources[k]!;
    say(DECODE_SHARE + (1 - DECODE_SHARE) * (done / total), `cutting level ${sizes.length - k} of ${sizes.length}`);
    const chunks: Chunk[] = [];
    for (const r of chunkGrid(size.width, size.height)) {
      const piece = new OffscreenCanvas(r.w, r.h);
      piece.getContext("2d")!.drawImage(source, -r.x, -r.y);
      const bitmap = piece.transferToImageBitmap();
      chunks.push({ ...r, bitmap });
      transfer.push(bitmap);
    }
    levels[k] = { ...empty(k), chunks };
    done += size.width * size.height;
    if (k === FIRST_VIEW_LEVEL && k > 0) post(false);
  }
  full.close();
  post(true);
}
