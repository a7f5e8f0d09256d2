/**
 * `unbend rectify --project P.json --strip SCAN --out OUT.tif [--pixel SIZE] [--model M] [--k K] [--nearest]`:
 * the scan resampled through the project's fit onto a north-up grid, written as a Deflate GeoTIFF
 * in strips as they are made (with a world file OUT.tfw beside it on a planar map), through
 * temporary files renamed into place at the end.
 */
import { closeSync, openSync, writeSync } from "node:fs";
import { deflateSync } from "node:zlib";
import { InputError } from "../io";
import {
  CLASSIC_TIFF_LIMIT,
  CrsNotWritable,
  Pyramid,
  geoKeys,
  outputSamples,
  outputSizeProblem,
  rectifiedGrid,
  rectifiedSpec,
  rectifiedStrips,
  resampler,
  stripBytes,
  tiffLayout,
  worldOf,
  type OutputGrid,
  type Resampler,
  type TiffSpec,
} from "../raster";
import { formatWorldFile } from "../io";
import { writeAtomically } from "./atomic";
import { atPath, type FittedProject } from "./project-fit";
import type { RasterArgs } from "./raster-args";
import { checkFolder, checkScanSize, extrapolationNote, loadProject, rasterCrs, readBytes } from "./raster-inputs";
import { readScan } from "./scan";

/** Outputs above this many pixels tell their progress on stderr, every PROGRESS_STEP. */
const PROGRESS_PIXELS = 4e6;
const PROGRESS_STEP = 0.1;
/** zlib's level: 6 is its default, most of 9's size at a third of its time. */
const DEFLATE_LEVEL = 6;

const worldFileOf = (out: string) => out.replace(/\.tiff?$/i, ".tfw");

/** The output grid: the footprint at the pixel asked for, or at the strip's own ground pixel. */
function outputGrid(p: FittedProject, args: RasterArgs, width: number, height: number): OutputGrid {
  const grid = rectifiedGrid({ fit: p.fit, frame: p.frames.strip, width, height }, args.pixel);
  if (!grid)
    throw atPath(p.path, p.text, p.strip.at("controls"), `${p.model} maps the strip nowhere finite: no output grid`);
  return grid;
}

function checkOutputSize(args: RasterArgs, grid: OutputGrid, spec: Pick<TiffSpec, "samples" | "kind">): void {
  const problem = outputSizeProblem(grid, spec);
  if (problem) throw new InputError(args.out, 1, `${problem} (give a larger --pixel)`);
}

function tiffSpec(p: FittedProject, r: Resampler): TiffSpec {
  try {
    return rectifiedSpec(r, geoKeys(rasterCrs(p)));
  } catch (e) {
    if (e instanceof CrsNotWritable) throw atPath(p.path, p.text, "project.map.crs", `project.map.crs: ${e.message}`);
    throw e;
  }
}

/** The strips, resampled and deflated one by one into the open file after its 8-byte header, then the directory and the header. */
function writeTiff(fd: number, spec: TiffSpec, r: Resampler, progress: (fraction: number) => void): void {
  const deflate = (raw: Uint8Array) => new Uint8Array(deflateSync(raw, { level: DEFLATE_LEVEL }));
  const lengths: number[] = [];
  let at = 8;
  writeSync(fd, new Uint8Array(8), 0, 8, 0);
  for (const { samples, done } of rectifiedStrips(spec, r)) {
    const bytes = stripBytes(spec, samples, deflate);
    if (at + bytes.length > CLASSIC_TIFF_LIMIT)
      throw new InputError("", 1, "the GeoTIFF would pass classic TIFF's 4 GiB");
    writeSync(fd, bytes, 0, bytes.length, at);
    at += bytes.length;
    lengths.push(bytes.length);
    progress(done);
  }
  const { header, tail } = tiffLayout(spec, lengths);
  for (const t of tail) {
    writeSync(fd, t, 0, t.length, at);
    at += t.length;
  }
  writeSync(fd, header, 0, header.length, 0);
}

/** Runs rectify; stderr takes notes and progress as they come. */
export async function rectify(args: RasterArgs, stderr: (line: string) => void): Promise<void> {
  const started = performance.now();
  if (!/\.tiff?$/i.test(args.out)) throw new InputError(args.out, 1, "--out must name a .tif or .tiff file");
  checkFolder(args.out, "--out");
  const p = loadProject(args.project, args.model, { k: args.k, crabDegrees: args.crab }, args.stripId);
  const { image, notes } = await readScan(args.strip, readBytes(args.strip));
  checkScanSize(p, args.strip, image.width, image.height);
  const grid = outputGrid(p, args, image.width, image.height);
  checkOutputSize(args, grid, outputSamples(image.bands, image.depth));
  const geom = { fit: p.fit, frame: p.frames.strip, width: image.width, height: image.height };
  const r = resampler(geom, new Pyramid(image), grid, { nearest: args.nearest });
  const spec = tiffSpec(p, r);
  for (const n of notes) stderr(`unbend: note: ${n}\n`);
  for (const w of [...p.fit.diagnostics.warnings, ...p.cautions]) stderr(`unbend: warning: ${w}\n`);
  const far = extrapolationNote(p, image.width, image.height);
  if (far) stderr(`unbend: note: ${far}\n`);
  const planar = p.project.map.kind === "planar";
  const long = grid.width * grid.height > PROGRESS_PIXELS;
  let told = 0;
  const progress = (f: number) => {
    if (long && f - told >= PROGRESS_STEP - 1e-9 && f < 1) {
      told = f;
      stderr(`unbend: rectify: ${Math.round(100 * f)}%\n`);
    }
  };
  await writeAtomically([args.out, ...(planar ? [worldFileOf(args.out)] : [])], async (temp) => {
    const fd = openSync(temp(args.out), "w");
    try {
      writeTiff(fd, spec, r, progress);
    } finally {
      closeSync(fd);
    }
    if (planar) {
      const world = worldOf(grid);
      const fdw = openSync(temp(worldFileOf(args.out)), "w");
      try {
        writeSync(fdw, formatWorldFile(world));
      } finally {
        closeSync(fdw);
      }
    }
  });
  const cells = r.cells();
  stderr(
    `unbend: rectify: ${args.out}: ${grid.width} x ${grid.height} pixels of ${grid.pixel} map units, pyramid level ${r.level}, ` +
      `${cells.inverted} of ${cells.interpolated + cells.inverted + cells.offImage} cells inverted pixel by pixel, ` +
      `${((performance.now() - started) / 1000).toFixed(1)} s\n`,
  );
}
