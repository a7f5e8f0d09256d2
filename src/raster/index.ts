/** Resampling a strip image through a fitted model, and writing GeoTIFFs and GDAL geolocation arrays. */
export { type RasterImage, imageProblem, maxSample } from "./image";
export { MAX_SCAN_PIXELS, ScanRefused, formatOf, readScan, scanHeader, type ScanFormat, type ScanHeader } from "./scan";
export { Pyramid, halve, levelFor } from "./pyramid";
export { footprint, groundPixel, gridOver, type OutputGrid, type StripGeometry } from "./grid";
export { CELL, DEFAULT_TOLERANCE } from "./coords";
export { GREY_NODATA, resampleAll, resampler, type ResampleOptions, type Resampler } from "./resample";
export { CrsNotWritable, USER_DEFINED_PROJECTIONS, epsgOf, geoKeys, type RasterCrs } from "./geokeys";
export {
  CLASSIC_TIFF_LIMIT,
  concat,
  pixelBytes,
  stripBytes,
  stripCount,
  tiffLayout,
  tiffParts,
  type GeoKey,
  type GeoPlacement,
  type SampleKind,
  type TiffSpec,
} from "./tiff-write";
export {
  GEOLOC_TOLERANCE,
  MAX_STEP,
  defaultStep,
  gdalSrs,
  geolocArrays,
  geolocVrt,
  interpolationError,
  type GeolocArrays,
  type GeolocError,
  type VrtBand,
  type VrtSpec,
} from "./geoloc";
export {
  MAX_OUTPUT_BYTES,
  MAX_OUTPUT_SIDE,
  outputBytes,
  outputSamples,
  outputSizeProblem,
  rasterCrs,
  rectifiedGrid,
  rectifiedSpec,
  rectifiedStrips,
  worldOf,
  type RasterMap,
} from "./rectified";
