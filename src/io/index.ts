/** Files in and out: CSV, GeoJSON, QGIS `.points`, the project file's schema; typed errors naming file and line (or JSON path). */
export { InputError, ProjectError } from "./errors";
export { parseCsv, formatCsv, type CsvTable, type CsvRow } from "./csv";
export { readControls, readPairs, parseNumber, columnIndex } from "./table";
export { parseJsonSafely, childPath, lineAt, tooDeepAt, forbiddenKeyPath, MAX_JSON_DEPTH, MAX_JSON_CHARS } from "./json-guard";
export { lineOfPath } from "./json-locate";
export { ProjectSchema, ProjectV0Schema, type ProjectData, type ProjectV0 } from "./project-schema";
export { validateTileUrl } from "./tiles";
export { dataUrlProblem, imageSrcProblem, MAX_DATA_URL_CHARS } from "./data-url";
