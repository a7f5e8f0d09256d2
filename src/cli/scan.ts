/** The strip scan reader (src/raster/scan.ts) for the command line: its refusals as the contract's one-line errors. */
import { InputError } from "../io";
import { ScanRefused, readScan as readAny, scanHeader as headerOf, type RasterImage, type ScanHeader } from "../raster";

export { MAX_SCAN_PIXELS, formatOf, type ScanFormat, type ScanHeader } from "../raster";

/** A ScanRefused as `unbend: <file>:1: <why>`. */
async function asInputError<T>(read: () => Promise<T>): Promise<T> {
  try {
    return await read();
  } catch (e) {
    if (e instanceof ScanRefused) throw new InputError(e.file, 1, e.message);
    throw e;
  }
}

/** The size and sample layout of a scan, from its header. */
export const scanHeader = (file: string, bytes: Uint8Array): Promise<ScanHeader> =>
  asInputError(() => headerOf(file, bytes));

/** The scan's pixels, and notes on what was changed to read them (alpha dropped, palette expanded). */
export const readScan = (file: string, bytes: Uint8Array): Promise<{ image: RasterImage; notes: string[] }> =>
  asInputError(() => readAny(file, bytes));
