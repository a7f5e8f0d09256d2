/** Files in and out: CSV, GeoJSON, QGIS `.points`, the project file's schema; typed errors naming file and line (or JSON path). */
export { InputError, ProjectError } from "./errors";
export {
  parseCsv,
  formatCsv,
  csvLine,
  neutraliseFormula,
  restoreFormula,
  MAX_CSV_LINE,
  type CsvTable,
  type CsvRow,
} from "./csv";
export { CsvRows, checkFieldCount, csvHeader } from "./csv-rows";
export { decodeUtf8, encodingProblem, invalidUtf8At, notUtf8Error, utf8BomLength } from "./encoding";
export { readControls, readPairs, parseNumber, columnIndex, isDecimal } from "./table";
export {
  parseWorldFile,
  parseWorldNumbers,
  formatWorldFile,
  isWorldFileName,
  WORLD_FILE_EXTENSIONS,
  type WorldNumbers,
} from "./world-file";
export {
  parseJsonSafely,
  childPath,
  lineAt,
  tooDeepAt,
  forbiddenKeyPath,
  MAX_JSON_DEPTH,
  MAX_JSON_CHARS,
} from "./json-guard";
export { lineOfPath } from "./json-locate";
export {
  MAX_ID,
  MAX_NAME,
  MAX_MARKS,
  MAX_STRIPS,
  ProjectSchema,
  ProjectV0Schema,
  ProjectV2Schema,
  type ProjectData,
  type ProjectV0,
  type ProjectV2,
  type StripData,
} from "./project-schema";
export { insecureTileProblem, LOCAL_HTTP_HOSTS, validateTileUrl } from "./tiles";
export { dataUrlBytes, dataUrlProblem, imageSrcProblem, MAX_DATA_URL_CHARS, toDataUrl } from "./data-url";
export { openDatabase, type KeyValueStore } from "./idb";
export { projectTargets, type TargetInput, type TargetRecord } from "./records";
export { writeTargetsCsv, type TargetsCsvOptions } from "./targets-csv";
export { writeControlsCsv, type ControlCsvRecord, type ControlsCsvOptions } from "./controls-csv";
export {
  writeGeoJson,
  geoJsonPieces,
  targetFeature,
  pathAndControlFeatures,
  PLANAR_GEOJSON,
  splitAtAntimeridian,
  wrapLongitude,
  type ControlRecord,
  type GeoJsonInput,
  type Feature,
} from "./geojson";
export {
  readPoints,
  writePoints,
  WGS84_WKT,
  POINTS_HEADER,
  type PointsFile,
  type PointsRow,
  type PointsControl,
} from "./points";
export {
  guessMapping,
  holdsControls,
  readMapped,
  NUMERIC_FIELDS,
  type ColumnMapping,
  type Field,
  type MappedRow,
  type NumericField,
} from "./mapping";
