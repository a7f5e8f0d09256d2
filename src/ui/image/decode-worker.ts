/**
 * The decoding worker: a file's bytes in, a pyramid of ImageBitmaps out (transferred, not
 * copied), with progress on the way. PNG, JPEG and WebP are decoded by the browser
 * (createImageBitmap); TIFF by geotiff, loaded only when a TIFF comes. Nothing here blocks the
 * page: the main thread only receives the finished bitmaps.
 */
import { ImageRefused as Refused, type Chunk, type DecodeReply, type DecodeRequest, type Level } from "./messages";
import { chunkGrid, levelSizes } from "./pyramid";
import { FORMAT_NAMES, sniffFormat } from "./sniff";

/** The largest image opened, in pixels: Chromium's canvas area limit (16384^2). */
const MAX_PIXELS = 16384 * 16384;
/** Share of the progress bar for decoding; the rest is building the levels. */
const DECODE_SHARE = 0.6;

interface WorkerScope {
  onmessage: ((e: MessageEvent<DecodeRequest>) => void) | null;
  postMessage(message: DecodeReply, transfer?: Transferable[]): void;
}
const scope = self as unknown as WorkerScope;

scope.onmessage = (e) => {
  void open(e.data).catch((err: unknown) => {
    const message = err instanceof Refused ? err.message : `'${e.data.name}' could not be read: ${err instanceof Error ? err.message : String(err)}`;
    scope.postMessage({ id: e.data.id, type: "error", message });
  });
};

async function open({ id, name, blob }: DecodeRequest): Promise<void> {
  const say = (fraction: number, stage: string) => scope.postMessage({ id, type: "progress", fraction, stage });
  say(0, `reading ${name}`);
  const head = new Uint8Array(await blob.slice(0, 16).arrayBuffer());
  const format = sniffFormat(head);
  if (!format) throw new Refused(`'${name}' is not an image this app opens (PNG, JPEG, WebP or TIFF)${blob.size === 0 ? ": the file is empty" : ""}.`);
  say(0.02, `decoding ${name} (${FORMAT_NAMES[format]})`);
  let full: ImageBitmap, note: string | undefined;
  if (format === "tiff") {
    const { decodeTiff } = await import("./tiff");
    const tiff = await decodeTiff(await blob.arrayBuffer(), name, MAX_PIXELS, (f) => say(0.02 + f * (DECODE_SHARE - 0.02), `decoding ${name} (TIFF)`));
    note = tiff.note;
    full = await createImageBitmap(new ImageData(tiff.rgba, tiff.width, tiff.height));
  } else {
    try {
      full = await createImageBitmap(blob);
    } catch {
      throw new Refused(`'${name}' looks like ${FORMAT_NAMES[format]} but could not be decoded: the file may be damaged or cut short.`);
    }
    if (full.width * full.height > MAX_PIXELS) {
      full.close();
      throw new Refused(`'${name}' is too large to show (at most ${MAX_PIXELS / 1e6} million pixels).`);
    }
  }
  // Read the size now: closing a bitmap zeroes it.
  const width = full.width, height = full.height;
  const sizes = levelSizes(width, height);
  const total = sizes.reduce((s, z) => s + z.width * z.height, 0);
  const levels: Level[] = [], transfer: Transferable[] = [];
  let done = 0, source = full;
  for (const [k, size] of sizes.entries()) {
    say(DECODE_SHARE + (1 - DECODE_SHARE) * (done / total), `building level ${k + 1} of ${sizes.length}`);
    if (k > 0) {
      const smaller = await createImageBitmap(source, { resizeWidth: size.width, resizeHeight: size.height, resizeQuality: "medium" });
      source.close();
      source = smaller;
    }
    const chunks: Chunk[] = [];
    for (const r of chunkGrid(size.width, size.height)) {
      const bitmap = await createImageBitmap(source, r.x, r.y, r.w, r.h);
      chunks.push({ ...r, bitmap });
      transfer.push(bitmap);
    }
    levels.push({ factor: 2 ** k, width: size.width, height: size.height, chunks });
    done += size.width * size.height;
  }
  source.close();
  say(1, "done");
  scope.postMessage({ id, type: "done", pyramid: { width, height, levels, ...(note ? { note } : {}) } }, transfer);
}
