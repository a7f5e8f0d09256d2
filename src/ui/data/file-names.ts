/** The names of the files the Data menu writes, from the project's name. */
import type { Project } from "../../state";

/** The longest file-name stem written (file systems allow 255 bytes; leave room for the suffix). */
const MAX_STEM = 64;

/**
 * A file-name stem from a project's name: letters, digits, `.`, `_` and `-` kept, every other
 * run of characters one `-`, no leading or trailing dots or dashes; "unbend" when nothing is left.
 *
 * @example fileStem("Ling 1978, Alaska") // "Ling-1978-Alaska"
 */
export function fileStem(name: string): string {
  const s = name
    .normalize("NFKD")
    .replace(/[^A-Za-z0-9._-]+/g, "-")
    .replace(/^[.-]+|[.-]+$/g, "")
    .slice(0, MAX_STEM)
    .replace(/[.-]+$/, "");
  return s === "" ? "unbend" : s;
}

/** The file names the Data menu gives, from the project's name. */
export function exportNames(project: Project): {
  csv: string;
  geojson: string;
  controlsCsv: string;
  points: string;
  project: string;
  geotiff: string;
  world: string;
} {
  const stem = fileStem(project.name);
  return {
    csv: `${stem}-targets.csv`,
    geojson: `${stem}-targets.geojson`,
    controlsCsv: `${stem}-controls.csv`,
    points: `${stem}-controls.points`,
    project: `${stem}.unbend.json`,
    geotiff: `${stem}-rectified.tif`,
    world: `${stem}-rectified.tfw`,
  };
}
