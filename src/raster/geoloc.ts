/**
 * GDAL geolocation arrays for a strip (GDAL RFC 4, the GEOLOCATION metadata domain): the map X
 * and Y of strip positions every `step` pixels, for gdalwarp -geoloc to rectify the whole scan.
 * GDAL's default convention (GEOREFERENCING_CONVENTION=TOP_LEFT_CORNER) reads sample (i, j) as
 * the image position (PIXEL_OFFSET + i PIXEL_STEP, LINE_OFFSET + j LINE_STEP), corner origin, the
 * strip frame's own convention, so the samples are taken exactly there (alg/gdalgeoloc.cpp:
 * GDALGeoLoc::Transform; docs/raster.md). Between samples GDAL interpolates bilinearly; the
 * default step is the largest whose interpolation stays within GEOLOC_TOLERANCE strip pixels of
 * the model, measured away from the ends of the controls' S range: there a model that changes
 * its form (a curvature that stops short at the end controls would kink the map off the line,
 * which no regular array follows) is measured apart, and the miss across them reported on its own.
 */
import type { StripGeometry } from "./grid";
import type { RasterCrs } from "./geokeys";
import { epsgOf } from "./geokeys";

/** Largest miss of GDAL's bilinear interpolation between samples, in strip pixels. */
export const GEOLOC_TOLERANCE = 0.1;
/** The default step is a whole number of pixels up to this (a strip with no curve at all still gets arrays of some density). */
export const MAX_STEP = 256;
/** Array cells probed along the strip and rows of cells across it when measuring a step's error. */
const PROBE_COLUMNS = 4096;
const PROBE_ROWS = 9;

export interface GeolocArrays {
  readonly step: number;
  /** Samples across and down: sample (i, j) is strip position (i step, j step). */
  readonly nx: number;
  readonly ny: number;
  readonly X: Float64Array;
  readonly Y: Float64Array;
}

/** Samples a side to cover `size` pixels with a sample at or past the far edge. */
const samplesOver = (size: number, step: number) => Math.ceil(size / step) + 1;

/** The map positions of strip positions (col, row) (interleaved), through the frame and the fit. */
function mapOf(g: StripGeometry, cr: Float64Array): { X: Float64Array; Y: Float64Array } {
  const n = cr.length >> 1,
    S = new Float64Array(n),
    t = new Float64Array(n);
  for (let k = 0; k < n; k++) [S[k], t[k]] = g.frame.toST(cr[2 * k]!, cr[2 * k + 1]!);
  const X = new Float64Array(n),
    Y = new Float64Array(n);
  g.fit.toMapInto(S, t, X, Y);
  return { X, Y };
}

/** The X and Y arrays at this step. */
export function geolocArrays(g: StripGeometry, step: number): GeolocArrays {
  const nx = samplesOver(g.width, step),
    ny = samplesOver(g.height, step);
  const cr = new Float64Array(2 * nx * ny);
  for (let j = 0; j < ny; j++)
    for (let i = 0; i < nx; i++) {
      cr[2 * (j * nx + i)] = i * step;
      cr[2 * (j * nx + i) + 1] = j * step;
    }
  const { X, Y } = mapOf(g, cr);
  return { step, nx, ny, X, Y };
}

/** The largest misses of the interpolation, in strip pixels: in cells clear of the ends of the controls' S range, and across those ends. */
export interface GeolocError {
  readonly clear: number;
  readonly acrossEnds: number;
}

/**
 * The largest miss, in strip pixels, of the bilinear interpolation between samples `step` apart:
 * at the centre and edge middles of array cells (where it errs most for a smooth map) along the
 * whole strip and on PROBE_ROWS rows of cells across it, each interpolated map point taken back
 * through the model's inverse; cells whose corners straddle an end of the fit's S range are
 * counted apart. Infinity where a point has no answer.
 */
export function interpolationError(g: StripGeometry, step: number): GeolocError {
  const cellsX = Math.ceil(g.width / step),
    cellsY = Math.ceil(g.height / step);
  const cols = Math.min(cellsX, PROBE_COLUMNS),
    rows = Math.min(cellsY, PROBE_ROWS);
  // Per probed cell: its four corners, then three probes (centre, top middle, left middle).
  const PROBES: readonly [number, number][] = [
    [0.5, 0.5],
    [0.5, 0],
    [0, 0.5],
  ];
  const n = cols * rows;
  const corners = new Float64Array(8 * n),
    probes = new Float64Array(6 * n);
  for (let b = 0; b < rows; b++) {
    const j = rows === 1 ? 0 : Math.round((b * (cellsY - 1)) / (rows - 1));
    for (let a = 0; a < cols; a++) {
      const i = cols === 1 ? 0 : Math.round((a * (cellsX - 1)) / (cols - 1));
      const k = b * cols + a;
      [
        [0, 0],
        [1, 0],
        [0, 1],
        [1, 1],
      ].forEach(([di, dj], c) => {
        corners[8 * k + 2 * c] = (i + di!) * step;
        corners[8 * k + 2 * c + 1] = (j + dj!) * step;
      });
      PROBES.forEach(([fu, fv], p) => {
        probes[6 * k + 2 * p] = (i + fu) * step;
        probes[6 * k + 2 * p + 1] = (j + fv) * step;
      });
    }
  }
  const at = mapOf(g, corners);
  // The bilinear interpolation of the corners at each probe, as GDAL does it.
  const X = new Float64Array(3 * n),
    Y = new Float64Array(3 * n);
  for (let k = 0; k < n; k++) {
    PROBES.forEach(([fu, fv], p) => {
      const w = [(1 - fu) * (1 - fv), fu * (1 - fv), (1 - fu) * fv, fu * fv];
      let x = 0,
        y = 0;
      for (let c = 0; c < 4; c++) {
        x += w[c]! * at.X[4 * k + c]!;
        y += w[c]! * at.Y[4 * k + c]!;
      }
      X[3 * k + p] = x;
      Y[3 * k + p] = y;
    });
  }
  const S = new Float64Array(3 * n),
    t = new Float64Array(3 * n);
  g.fit.toImageInto(X, Y, S, t);
  let clear = 0,
    acrossEnds = 0;
  for (let q = 0; q < 3 * n; q++) {
    const [c, r] = g.frame.toPixel(S[q]!, t[q]!);
    const e = Math.hypot(c - probes[2 * q]!, r - probes[2 * q + 1]!);
    const miss = Number.isFinite(e) ? e : Infinity;
    if (straddlesEnd(g, corners, Math.floor(q / 3))) acrossEnds = Math.max(acrossEnds, miss);
    else clear = Math.max(clear, miss);
  }
  return { clear, acrossEnds };
}

/** Whether probed cell k's corners lie on both sides of an end of the fit's S range. */
function straddlesEnd(g: StripGeometry, corners: Float64Array, k: number): boolean {
  const [s0, s1] = g.fit.range;
  let below0 = 0,
    below1 = 0;
  for (let c = 0; c < 4; c++) {
    const [S] = g.frame.toST(corners[8 * k + 2 * c]!, corners[8 * k + 2 * c + 1]!);
    if (S < s0) below0++;
    if (S < s1) below1++;
  }
  return (below0 > 0 && below0 < 4) || (below1 > 0 && below1 < 4);
}

/**
 * The largest whole step (1 to MAX_STEP) whose interpolation error clear of the range's ends is
 * within `tolerance`, and its errors. The error grows as the step squared for a smooth map: the
 * powers of two bracket the answer, and halving the bracket finds it.
 */
export function defaultStep(g: StripGeometry, tolerance = GEOLOC_TOLERANCE): { step: number; error: GeolocError } {
  const err = (s: number) => interpolationError(g, s);
  let lo = 1,
    loErr = err(1);
  if (!(loErr.clear <= tolerance)) return { step: 1, error: loErr };
  let hi = 2;
  while (hi <= MAX_STEP) {
    const e = err(hi);
    if (!(e.clear <= tolerance)) break;
    [lo, loErr] = [hi, e];
    hi *= 2;
  }
  hi = Math.min(hi, MAX_STEP + 1);
  while (hi - lo > 1) {
    const mid = (lo + hi) >> 1,
      e = err(mid);
    if (e.clear <= tolerance) [lo, loErr] = [mid, e];
    else hi = mid;
  }
  return { step: lo, error: loErr };
}

const escapeXml = (s: string) =>
  s.replace(/&/g, "&amp;").replace(/</g, "&lt;").replace(/>/g, "&gt;").replace(/"/g, "&quot;");

/** The CRS as GDAL's SRS: an engineering CRS in the map's unit, an EPSG code, or the proj string. */
export function gdalSrs(crs: RasterCrs): string {
  if (crs.kind === "engineering") {
    const name = crs.name.replace(/"/g, "'");
    return `LOCAL_CS["${name} (${crs.unit.replace(/"/g, "'")})",LOCAL_DATUM["unknown",32767],UNIT["${crs.unit.replace(/"/g, "'")}",${crs.metresPerUnit}],AXIS["Easting",EAST],AXIS["Northing",NORTH]]`;
  }
  const code = epsgOf(crs.proj);
  return code !== undefined ? `EPSG:${code}` : crs.proj;
}

/** A band of the scan as the VRT passes it through. */
export interface VrtBand {
  readonly dataType: "Byte" | "UInt16";
  readonly colorInterp: "Gray" | "Red" | "Green" | "Blue" | "Alpha";
}

export interface VrtSpec {
  readonly width: number;
  readonly height: number;
  /** The scan's path as the VRT names it, and whether it is relative to the VRT's folder. */
  readonly source: string;
  readonly relative: boolean;
  readonly bands: readonly VrtBand[];
  readonly srs: string;
  /** The arrays' file names, beside the VRT. */
  readonly xFile: string;
  readonly yFile: string;
  readonly step: number;
}

/** The VRT over the scan with its GEOLOCATION metadata. */
export function geolocVrt(v: VrtSpec): string {
  const mdi = (key: string, value: string | number) => `    <MDI key="${key}">${escapeXml(String(value))}</MDI>`;
  const lines = [
    `<VRTDataset rasterXSize="${v.width}" rasterYSize="${v.height}">`,
    `  <Metadata domain="GEOLOCATION">`,
    mdi("SRS", v.srs),
    mdi("X_DATASET", v.xFile),
    mdi("X_DATASET_RELATIVE_TO_SOURCE", "YES"),
    mdi("X_BAND", 1),
    mdi("Y_DATASET", v.yFile),
    mdi("Y_DATASET_RELATIVE_TO_SOURCE", "YES"),
    mdi("Y_BAND", 1),
    mdi("PIXEL_OFFSET", 0),
    mdi("LINE_OFFSET", 0),
    mdi("PIXEL_STEP", v.step),
    mdi("LINE_STEP", v.step),
    // Sample (i, j) is the image position (i step, j step) itself, corner origin.
    mdi("GEOREFERENCING_CONVENTION", "TOP_LEFT_CORNER"),
    `  </Metadata>`,
    ...v.bands.flatMap((b, i) => [
      `  <VRTRasterBand dataType="${b.dataType}" band="${i + 1}">`,
      `    <ColorInterp>${b.colorInterp}</ColorInterp>`,
      `    <SimpleSource>`,
      `      <SourceFilename relativeToVRT="${v.relative ? 1 : 0}">${escapeXml(v.source)}</SourceFilename>`,
      `      <SourceBand>${i + 1}</SourceBand>`,
      `    </SimpleSource>`,
      `  </VRTRasterBand>`,
    ]),
    `</VRTDataset>`,
  ];
  return lines.join("\n") + "\n";
}
