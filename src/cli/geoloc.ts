/**
 * `unbend geoloc --project P.json --strip SCAN --out DIR [--step N] [--model M] [--k K]`: DIR/<name>.vrt
 * over the scan with GDAL's GEOLOCATION metadata, and its X and Y arrays as Float64 GeoTIFFs
 * beside it (DIR/<name>.x.tif, DIR/<name>.y.tif), for `gdalwarp -geoloc DIR/<name>.vrt out.tif`.
 */
import { closeSync, existsSync, openSync, statSync, writeSync } from "node:fs";
import { basename, extname, isAbsolute, join, relative, resolve } from "node:path";
import { deflateSync } from "node:zlib";
import { InputError } from "../io";
import {
  concat,
  defaultStep,
  gdalSrs,
  geolocArrays,
  geolocVrt,
  interpolationError,
  stripBytes,
  tiffParts,
  type StripGeometry,
  type TiffSpec,
  type VrtBand,
  type GeolocError,
} from "../raster";
import { writeAtomically } from "./atomic";
import { atPath, type FittedProject } from "./project-fit";
import type { RasterArgs } from "./raster-args";
import { checkScanSize, extrapolationNote, loadProject, rasterCrs, readBytes } from "./raster-inputs";
import { scanHeader, type ScanHeader } from "./scan";

/** Rows of an array a TIFF strip holds. */
const ARRAY_ROWS_PER_STRIP = 64;

/** The scan's bands as the VRT passes them through; palette images are refused (GDAL would need their colour table). */
function bands(file: string, h: ScanHeader): VrtBand[] {
  if (h.palette)
    throw new InputError(
      file,
      1,
      "a palette image: geoloc passes bands through as they are; expand it first (gdal_translate -expand rgb)",
    );
  if (h.depth !== 8 && h.depth !== 16)
    throw new InputError(file, 1, `${h.depth}-bit samples: geoloc passes 8- and 16-bit bands`);
  const dataType = h.depth === 8 ? "Byte" : "UInt16";
  const interp: Record<number, VrtBand["colorInterp"][]> = {
    1: ["Gray"],
    2: ["Gray", "Alpha"],
    3: ["Red", "Green", "Blue"],
    4: ["Red", "Green", "Blue", "Alpha"],
  };
  const list = interp[h.samples];
  if (!list)
    throw new InputError(file, 1, `${h.samples} samples a pixel: geoloc passes grey or RGB, with or without alpha`);
  return list.map((colorInterp) => ({ dataType, colorInterp }));
}

/** An array as a Float64 GeoTIFF (no placement: its pixels are the samples). */
function arrayTiff(values: Float64Array, nx: number, ny: number): Uint8Array {
  const spec: TiffSpec = {
    width: nx,
    height: ny,
    samples: 1,
    kind: "float64",
    alpha: false,
    rowsPerStrip: ARRAY_ROWS_PER_STRIP,
    deflate: true,
  };
  const strips: Uint8Array[] = [];
  for (let j = 0; j < ny; j += ARRAY_ROWS_PER_STRIP)
    strips.push(
      stripBytes(
        spec,
        values.subarray(j * nx, Math.min(ny, j + ARRAY_ROWS_PER_STRIP) * nx),
        (b) => new Uint8Array(deflateSync(b)),
      ),
    );
  return concat(tiffParts(spec, strips));
}

function writeFile(path: string, bytes: Uint8Array | string): void {
  const fd = openSync(path, "w");
  try {
    if (typeof bytes === "string") writeSync(fd, bytes);
    else writeSync(fd, bytes, 0, bytes.length);
  } finally {
    closeSync(fd);
  }
}

function chooseStep(
  p: FittedProject,
  geom: StripGeometry,
  asked: number | undefined,
): { step: number; error: GeolocError } {
  if (asked !== undefined) return { step: asked, error: interpolationError(geom, asked) };
  const d = defaultStep(geom);
  if (!Number.isFinite(d.error.clear))
    throw atPath(
      p.path,
      p.text,
      p.strip.at("controls"),
      `${p.model} has no inverse over part of the strip: no step can be measured (give --step)`,
    );
  return d;
}

export async function geoloc(
  args: RasterArgs,
  _stdout: (s: string) => void,
  stderr: (s: string) => void,
): Promise<void> {
  if (!existsSync(args.out) || !statSync(args.out).isDirectory())
    throw new InputError(args.out, 1, "--out must name an existing folder");
  const p = loadProject(args.project, args.model, { k: args.k, crabDegrees: args.crab }, args.stripId);
  const header = await scanHeader(args.strip, readBytes(args.strip));
  checkScanSize(p, args.strip, header.width, header.height);
  const vrtBands = bands(args.strip, header);
  const geom = { fit: p.fit, frame: p.frames.strip, width: header.width, height: header.height };
  const { step, error } = chooseStep(p, geom, args.step);
  const arrays = geolocArrays(geom, step);
  if (!arrays.X.every(Number.isFinite) || !arrays.Y.every(Number.isFinite))
    throw atPath(
      p.path,
      p.text,
      p.strip.at("controls"),
      `${p.model} maps part of the strip nowhere finite: no geolocation arrays`,
    );
  const name = basename(args.strip, extname(args.strip));
  const vrtPath = join(args.out, `${name}.vrt`),
    xFile = `${name}.x.tif`,
    yFile = `${name}.y.tif`;
  const source = relative(resolve(args.out), resolve(args.strip));
  const relativeOk = source !== "" && !isAbsolute(source);
  const vrt = geolocVrt({
    width: header.width,
    height: header.height,
    source: relativeOk ? source : resolve(args.strip),
    relative: relativeOk,
    bands: vrtBands,
    srs: gdalSrs(rasterCrs(p)),
    xFile,
    yFile,
    step,
  });
  for (const w of [...p.fit.diagnostics.warnings, ...p.cautions]) stderr(`unbend: warning: ${w}\n`);
  const far = extrapolationNote(p, header.width, header.height);
  if (far) stderr(`unbend: note: ${far}\n`);
  const xPath = join(args.out, xFile),
    yPath = join(args.out, yFile);
  await writeAtomically([xPath, yPath, vrtPath], async (temp) => {
    writeFile(temp(xPath), arrayTiff(arrays.X, arrays.nx, arrays.ny));
    writeFile(temp(yPath), arrayTiff(arrays.Y, arrays.nx, arrays.ny));
    writeFile(temp(vrtPath), vrt);
  });
  stderr(
    `unbend: geoloc: ${vrtPath}: step ${step} pixels (${arrays.nx} x ${arrays.ny} samples); ` +
      `GDAL's bilinear interpolation between samples misses the model by at most ${error.clear.toPrecision(2)} strip pixel` +
      (error.acrossEnds > error.clear
        ? `, and by ${error.acrossEnds.toPrecision(2)} across the ends of the controls' range`
        : "") +
      "\n",
  );
}
