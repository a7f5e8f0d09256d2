/** What rectify and geoloc start from: the project fitted, the scan read and checked against the project's strip. */
import { existsSync, readFileSync, statSync } from "node:fs";
import { dirname } from "node:path";
import type { Given } from "../geometry";
import { InputError } from "../io";
import { rasterCrs as rasterCrsOf, type RasterCrs } from "../raster";
import { atPath, fitProjectFile, type FittedProject } from "./project-fit";

/** A file's bytes, or the contract's error naming it. */
export function readBytes(path: string): Uint8Array {
  try {
    return readFileSync(path);
  } catch (e) {
    const code = (e as { code?: string }).code;
    throw new InputError(path, 1, code === "ENOENT" ? "no such file" : `cannot read: ${code ?? String(e)}`);
  }
}

export function loadProject(path: string, model?: string, given: Given = {}, stripId?: string): FittedProject {
  const text = new TextDecoder("utf-8").decode(readBytes(path));
  return fitProjectFile(path, text, model, given, stripId);
}

/** The scan must be the project's strip image: same size (the flight line and controls are its pixels). */
export function checkScanSize(p: FittedProject, scan: string, width: number, height: number): void {
  const image = p.project.strip.image;
  if (!image)
    throw atPath(
      p.path,
      p.text,
      stripObject(p),
      `${stripObject(p)}: the project names no strip image, so the scan's size cannot be checked against it`,
    );
  if (image.width !== width || image.height !== height)
    throw new InputError(
      scan,
      1,
      `the image is ${width} x ${height} pixels, but the project's strip ('${image.name}') is ${image.width} x ${image.height}`,
    );
}

/** The JSON path of the chosen strip's image and line: `project.strip` before version 2, `project.strips[i]` since. */
const stripObject = (p: FittedProject) => (p.strip.file.version >= 2 ? p.strip.at("") : "project.strip");

/** The CRS the project's map frame is in, for GeoKeys and GDAL. */
export const rasterCrs = (p: FittedProject): RasterCrs =>
  rasterCrsOf(p.project.name, p.project.map, p.frames.map.definition);

/** The folder an output goes in must exist already (nothing is created but the outputs). */
export function checkFolder(path: string, what: string): void {
  const dir = dirname(path);
  if (!existsSync(dir) || !statSync(dir).isDirectory())
    throw new InputError(path, 1, `${what}: no such folder '${dir}'`);
}

/** A note when the strip reaches beyond the controls' S range, where the model extrapolates. */
export function extrapolationNote(p: FittedProject, width: number, height: number): string | undefined {
  const f = p.frames.strip;
  const S = [f.toST(0, 0), f.toST(width, 0), f.toST(0, height), f.toST(width, height)].map((q) => q[0]);
  const [s0, s1] = p.fit.range;
  const lo = Math.min(...S),
    hi = Math.max(...S);
  if (lo >= s0 && hi <= s1) return undefined;
  return `the strip runs over S ${lo.toPrecision(4)} to ${hi.toPrecision(4)}, the enabled controls over ${s0.toPrecision(4)} to ${s1.toPrecision(4)}: ${p.model} extrapolates beyond them`;
}
