/**
 * A strip scan's pixels from its file's bytes, for the command line and the app's GeoTIFF export
 * alike: TIFF (geotiff), PNG (fast-png) or JPEG (jpeg-js), told apart by their first bytes, as
 * grey or RGB of 8 or 16 bits (an alpha channel is dropped, a palette expanded to RGB, a grey JPEG
 * kept grey). `scanHeader` reads only the size and the sample layout (for geoloc, which hands the
 * scan itself to GDAL). A file that cannot be read throws ScanRefused, saying why.
 */
import { fromArrayBuffer } from "geotiff";
import { convertIndexedToRgb, decode as decodePng } from "fast-png";
import type { RasterImage } from "./image";

/** The largest scan read, in pixels: 40,000 x 10,000, a few GB with its pyramid as 16-bit RGB. */
export const MAX_SCAN_PIXELS = 400e6;
/** TIFF PhotometricInterpretation values. */
const MIN_IS_WHITE = 0,
  MIN_IS_BLACK = 1,
  RGB = 2,
  PALETTE = 3;

export type ScanFormat = "TIFF" | "PNG" | "JPEG";

/** What a scan is, without its pixels. */
export interface ScanHeader {
  readonly format: ScanFormat;
  readonly width: number;
  readonly height: number;
  /** Samples a pixel as stored: 1 grey, 2 grey + alpha, 3 RGB, 4 RGB + alpha; palette images count 1. */
  readonly samples: number;
  readonly depth: number;
  readonly palette: boolean;
}

export function formatOf(bytes: Uint8Array): ScanFormat | undefined {
  const b = (i: number) => bytes[i];
  if (b(0) === 0x89 && b(1) === 0x50 && b(2) === 0x4e && b(3) === 0x47) return "PNG";
  if (b(0) === 0xff && b(1) === 0xd8 && b(2) === 0xff) return "JPEG";
  // Classic TIFF (42) or BigTIFF (43), either byte order.
  const tiff = (n: number) =>
    (b(0) === 0x49 && b(1) === 0x49 && b(2) === n && b(3) === 0) ||
    (b(0) === 0x4d && b(1) === 0x4d && b(2) === 0 && b(3) === n);
  if (tiff(42) || tiff(43)) return "TIFF";
  return undefined;
}

/** A scan that cannot be read: the message says why (without the file's name; `file` carries it). */
export class ScanRefused extends Error {
  override readonly name = "ScanRefused";
  constructor(
    readonly file: string,
    what: string,
  ) {
    super(what);
  }
}

const refuse = (file: string, what: string) => new ScanRefused(file, what);

function checkSize(file: string, width: number, height: number): void {
  if (!(width > 0 && height > 0)) throw refuse(file, `the image has no pixels (${width} x ${height})`);
  if (width * height > MAX_SCAN_PIXELS)
    throw refuse(
      file,
      `the image is ${width} x ${height} pixels: more than the ${MAX_SCAN_PIXELS / 1e6} million read here`,
    );
}

const arrayBufferOf = (bytes: Uint8Array): ArrayBuffer => new Uint8Array(bytes).buffer;

/** The size and sample layout of a scan, from its header. */
export async function scanHeader(file: string, bytes: Uint8Array): Promise<ScanHeader> {
  const format = formatOf(bytes);
  if (format === undefined) throw refuse(file, "not a TIFF, PNG or JPEG image (its first bytes are none of theirs)");
  if (format === "PNG") return pngHeader(file, bytes);
  if (format === "JPEG") return jpegHeader(file, bytes);
  const image = await tiffImage(file, bytes);
  const photometric = image.getFileDirectory().getValue("PhotometricInterpretation") as number | undefined;
  return {
    format,
    width: image.getWidth(),
    height: image.getHeight(),
    samples: image.getSamplesPerPixel(),
    depth: image.getBitsPerSample(0),
    palette: photometric === PALETTE,
  };
}

/** PNG colour types: samples a pixel. */
const PNG_SAMPLES: Readonly<Record<number, number>> = { 0: 1, 2: 3, 3: 1, 4: 2, 6: 4 };

function pngHeader(file: string, bytes: Uint8Array): ScanHeader {
  // IHDR is the first chunk: width and height at 16 and 20, bit depth at 24, colour type at 25.
  if (bytes.length < 33 || String.fromCharCode(...bytes.subarray(12, 16)) !== "IHDR")
    throw refuse(file, "a PNG without its IHDR header");
  const v = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  const type = bytes[25]!;
  const samples = PNG_SAMPLES[type];
  if (samples === undefined) throw refuse(file, `a PNG of unknown colour type ${type}`);
  return {
    format: "PNG",
    width: v.getUint32(16),
    height: v.getUint32(20),
    samples,
    depth: bytes[24]!,
    palette: type === 3,
  };
}

/** JPEG start-of-frame markers (baseline, extended, progressive, lossless): SOF0-SOF3. */
const SOF = new Set([0xc0, 0xc1, 0xc2, 0xc3]);

function jpegHeader(file: string, bytes: Uint8Array): ScanHeader {
  const v = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  for (let at = 2; at + 9 < bytes.length;) {
    if (bytes[at] !== 0xff) throw refuse(file, "a JPEG whose markers do not follow one another");
    const marker = bytes[at + 1]!;
    const length = v.getUint16(at + 2);
    // A frame header: precision, height, width, components.
    if (SOF.has(marker))
      return {
        format: "JPEG",
        depth: bytes[at + 4]!,
        height: v.getUint16(at + 5),
        width: v.getUint16(at + 7),
        samples: bytes[at + 9]!,
        palette: false,
      };
    at += 2 + length;
  }
  throw refuse(file, "a JPEG without a frame header");
}

async function tiffImage(file: string, bytes: Uint8Array) {
  try {
    const tiff = await fromArrayBuffer(arrayBufferOf(bytes));
    return await tiff.getImage(0);
  } catch (e) {
    throw refuse(file, `not a readable TIFF: ${e instanceof Error ? e.message : String(e)}`);
  }
}

/** The scan's pixels, and notes on what was changed to read them (alpha dropped, palette expanded). */
export async function readScan(file: string, bytes: Uint8Array): Promise<{ image: RasterImage; notes: string[] }> {
  const header = await scanHeader(file, bytes);
  checkSize(file, header.width, header.height);
  try {
    if (header.format === "PNG") return readPng(file, bytes);
    if (header.format === "JPEG") return await readJpeg(file, bytes);
    return await readTiff(file, bytes);
  } catch (e) {
    if (e instanceof ScanRefused) throw e;
    throw refuse(file, `the ${header.format} could not be decoded: ${e instanceof Error ? e.message : String(e)}`);
  }
}

/** Chunky samples of `channels` a pixel kept to their first `keep` (grey of grey + alpha, RGB of RGBA). */
function keepChannels<T extends Uint8Array | Uint16Array>(data: T, channels: number, keep: number): T {
  if (channels === keep) return data;
  const n = data.length / channels;
  const out = (data instanceof Uint8Array ? new Uint8Array(n * keep) : new Uint16Array(n * keep)) as T;
  for (let i = 0; i < n; i++) for (let k = 0; k < keep; k++) out[i * keep + k] = data[i * channels + k]!;
  return out;
}

/** Grey samples of 1, 2 or 4 bits, packed into whole bytes a row, as 8-bit grey (stretched to 0-255). */
function unpackGrey(data: Uint8Array, width: number, height: number, depth: number): Uint8Array {
  const out = new Uint8Array(width * height),
    perRow = Math.ceil((width * depth) / 8),
    max = (1 << depth) - 1;
  for (let y = 0; y < height; y++) {
    for (let x = 0; x < width; x++) {
      const bit = x * depth,
        byte = data[y * perRow + (bit >> 3)]!;
      out[y * width + x] = Math.round((((byte >> (8 - depth - (bit & 7))) & max) * 255) / max);
    }
  }
  return out;
}

function readPng(file: string, bytes: Uint8Array): { image: RasterImage; notes: string[] } {
  const png = decodePng(bytes);
  const notes: string[] = [];
  const { width, height } = png;
  if (png.palette) {
    const rgb = convertIndexedToRgb(png);
    const channels = png.palette[0]!.length;
    if (channels === 4) notes.push(`${file}: the palette's transparency is dropped`);
    return { image: { width, height, bands: 3, depth: 8, data: keepChannels(rgb, channels, 3) }, notes };
  }
  const bands = png.channels >= 3 ? 3 : 1;
  if (png.channels === 2 || png.channels === 4) notes.push(`${file}: its alpha channel is dropped`);
  if (png.depth < 8)
    return {
      image: { width, height, bands: 1, depth: 8, data: unpackGrey(png.data as Uint8Array, width, height, png.depth) },
      notes,
    };
  const data = png.data as Uint8Array | Uint16Array;
  return {
    image: { width, height, bands, depth: png.depth === 16 ? 16 : 8, data: keepChannels(data, png.channels, bands) },
    notes,
  };
}

async function readJpeg(file: string, bytes: Uint8Array): Promise<{ image: RasterImage; notes: string[] }> {
  // Loaded when a JPEG comes: jpeg-js is CommonJS, and imported statically it went into the page's first bundle.
  const { default: jpeg } = await import("jpeg-js");
  const j = jpeg.decode(bytes, {
    useTArray: true,
    formatAsRGBA: false,
    maxResolutionInMP: MAX_SCAN_PIXELS / 1e6,
    maxMemoryUsageInMB: 8192,
  });
  const rgb = j.data;
  // jpeg-js gives RGB for every JPEG: a grey one has three equal samples.
  let grey = true;
  for (let i = 0; i < rgb.length && grey; i += 3) grey = rgb[i] === rgb[i + 1] && rgb[i] === rgb[i + 2];
  const data = grey ? keepChannels(rgb, 3, 1) : rgb;
  return { image: { width: j.width, height: j.height, bands: grey ? 1 : 3, depth: 8, data }, notes: [] };
}

async function readTiff(file: string, bytes: Uint8Array): Promise<{ image: RasterImage; notes: string[] }> {
  const image = await tiffImage(file, bytes);
  const width = image.getWidth(),
    height = image.getHeight(),
    spp = image.getSamplesPerPixel(),
    bits = image.getBitsPerSample(0);
  const photometric = image.getFileDirectory().getValue("PhotometricInterpretation") as number | undefined;
  const notes: string[] = [];
  if (photometric === PALETTE) {
    const rgb = (await image.readRGB({ interleave: true, enableAlpha: false })) as unknown as Uint8Array;
    return { image: { width, height, bands: 3, depth: 8, data: Uint8Array.from(rgb) }, notes };
  }
  if (image.getSampleFormat(0) !== 1 || (bits !== 8 && bits !== 16))
    throw refuse(
      file,
      `a TIFF of ${bits}-bit ${image.getSampleFormat(0) === 3 ? "float" : "signed or other"} samples: only 8- and 16-bit unsigned are read`,
    );
  const grey = photometric === MIN_IS_WHITE || photometric === MIN_IS_BLACK || (photometric === undefined && spp <= 2);
  if (!grey && photometric !== RGB)
    throw refuse(file, `a TIFF of photometric interpretation ${photometric}: grey, RGB or palette are read`);
  const bands = grey ? 1 : 3;
  if (spp > bands) notes.push(`${file}: its ${spp - bands} extra sample${spp - bands > 1 ? "s are" : " is"} dropped`);
  const raw = (await image.readRasters({ interleave: true })) as unknown as Uint8Array | Uint16Array;
  let data = keepChannels(bits === 8 ? Uint8Array.from(raw) : Uint16Array.from(raw), spp, bands);
  if (photometric === MIN_IS_WHITE) {
    const max = bits === 8 ? 255 : 65535;
    data = data.map((v) => max - v) as typeof data;
  }
  return { image: { width, height, bands, depth: bits === 8 ? 8 : 16, data }, notes };
}
