/** Files in and out: CSV tables of controls and points, with typed errors naming file and line. */
export { InputError } from "./errors";
export { parseCsv, formatCsv, type CsvTable, type CsvRow } from "./csv";
export { readControls, readPairs, parseNumber, columnIndex } from "./table";
export { parseWorldFile, parseWorldNumbers, formatWorldFile, isWorldFileName, WORLD_FILE_EXTENSIONS, type WorldNumbers } from "./world-file";
