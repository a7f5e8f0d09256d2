/**
 * TIFF to 8-bit RGBA with geotiff (strips and tiles; none, LZW, Deflate, PackBits, JPEG
 * compression; 8/16/32-bit and float samples). Grey levels deeper than 8 bits are stretched
 * between percentiles (scale.ts). Runs in the decoding worker.
 */
import { fromArrayBuffer } from "geotiff";
import { ImageRefused as TiffRefused } from "./messages";
import { displayRange, toGrey8 } from "./scale";

/** Rows decoded per step, so that progress can be told on a large scan. */
const ROWS_PER_STEP = 512;
/** TIFF PhotometricInterpretation values. */
const MIN_IS_WHITE = 0,
  MIN_IS_BLACK = 1,
  RGB = 2;

export interface DecodedTiff {
  readonly width: number;
  readonly height: number;
  readonly rgba: Uint8ClampedArray<ArrayBuffer>;
  readonly note?: string;
  /** Its samples are unsigned 16-bit grey or RGB, as the GeoTIFF export keeps them (src/raster/scan.ts reads them). */
  readonly sixteen: boolean;
}

export async function decodeTiff(
  buffer: ArrayBuffer,
  name: string,
  maxPixels: number,
  progress: (fraction: number) => void,
): Promise<DecodedTiff> {
  let tiff;
  try {
    tiff = await fromArrayBuffer(buffer);
  } catch (e) {
    throw new TiffRefused(`'${name}' is not a readable TIFF: ${e instanceof Error ? e.message : String(e)}`);
  }
  const image = await tiff.getImage(0);
  const width = image.getWidth(),
    height = image.getHeight();
  if (!(width > 0 && height > 0)) throw new TiffRefused(`'${name}' has no pixels (${width} x ${height}).`);
  if (width * height > maxPixels)
    throw new TiffRefused(
      `'${name}' is ${width} x ${height} pixels: too large to show (at most ${maxPixels / 1e6} million).`,
    );
  const spp = image.getSamplesPerPixel(),
    bits = image.getBitsPerSample(0);
  const photometric = image.getFileDirectory().getValue("PhotometricInterpretation") as number | undefined;
  const grey = photometric === MIN_IS_WHITE || photometric === MIN_IS_BLACK || (photometric === undefined && spp <= 2);
  const rgba = new Uint8ClampedArray(width * height * 4);
  let note: string | undefined;
  if (grey) {
    const values = bits <= 8 ? new Uint8Array(width * height) : new Float64Array(width * height);
    for (let y0 = 0; y0 < height; y0 += ROWS_PER_STEP) {
      const y1 = Math.min(height, y0 + ROWS_PER_STEP);
      const [band] = (await image.readRasters({ window: [0, y0, width, y1], samples: [0] })) as unknown as [
        ArrayLike<number>,
      ];
      values.set(band, y0 * width);
      progress(y1 / height);
    }
    let g8: ArrayLike<number>;
    if (bits <= 8 && image.getSampleFormat(0) === 1) {
      g8 = photometric === MIN_IS_WHITE ? toGrey8(values, 0, 255, true) : values;
    } else {
      const range = displayRange(values);
      if (!range) throw new TiffRefused(`'${name}' has no finite pixel values.`);
      g8 = toGrey8(values, range[0], range[1], photometric === MIN_IS_WHITE);
      note = `${bits}-bit grey shown stretched from ${range[0]} to ${range[1]} (0.5th to 99.5th percentile)`;
    }
    for (let i = 0, j = 0; i < g8.length; i++, j += 4) {
      rgba[j] = rgba[j + 1] = rgba[j + 2] = g8[i]!;
      rgba[j + 3] = 255;
    }
  } else {
    // Colour (RGB, palette, YCbCr, CMYK, CIELab): geotiff turns it into RGB.
    const rgb = (await image.readRGB({ interleave: true, enableAlpha: false })) as unknown as ArrayLike<number>;
    progress(1);
    let scaled: ArrayLike<number> = rgb;
    if (photometric === RGB && bits > 8) {
      const range = displayRange(rgb);
      if (!range) throw new TiffRefused(`'${name}' has no finite pixel values.`);
      scaled = toGrey8(rgb, range[0], range[1]);
      note = `${bits}-bit colour shown stretched from ${range[0]} to ${range[1]}`;
    }
    for (let i = 0, j = 0; j < rgba.length; i += 3, j += 4) {
      rgba[j] = scaled[i]!;
      rgba[j + 1] = scaled[i + 1]!;
      rgba[j + 2] = scaled[i + 2]!;
      rgba[j + 3] = 255;
    }
  }
  const sixteen = bits === 16 && image.getSampleFormat(0) === 1 && (grey || photometric === RGB);
  return { width, height, rgba, sixteen, ...(note ? { note } : {}) };
}
