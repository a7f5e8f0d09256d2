import { latitudeProblem, longitudeProblem } from "../crs";
import { FitError, givenOver, samplePath, type Transform } from "../geometry";
import {
  InputError,
  PLANAR_GEOJSON,
  columnIndex,
  geoJsonPieces,
  lineOfPath,
  pathAndControlFeatures,
  targetFeature,
  wrapLongitude,
} from "../io";
import { deriveFrames, givenOf, type Project } from "../state";
import { chooseStripForCli, readProjectForCli } from "./strip-choice";
import { fitGiven } from "./given-fit";
import { BATCH_ROWS } from "./batch";
import { checkControlCount, largeFitNotes } from "./fit-limits";
import type { ByteSource } from "./files";
import type { OutBuffer } from "./output";
import { csvWriter, streamPoints, type PointsMode, type PointsWriter } from "./stream";
import { checkAddedColumns } from "./added-columns";
import { AcrossTrack, commentWarning, offImage, warningLines } from "./warnings";

/** `--project P.json`: the strip's pixels, the map's own coordinates, the project's model and k. */

export interface ProjectRun {
  readonly command: "transform" | "inverse";
  readonly projectPath: string;
  readonly projectText: string;
  readonly points: ByteSource;
  readonly model?: string;
  readonly k?: number;
  /** `--crab` (degrees), over the strip's own. */
  readonly crab?: number;
  readonly format: "csv" | "geojson";
  /** `--strip-id`: the strip to work on (implied when the project has one). */
  readonly stripId?: string;
}

/** An Error from a frame (a CRS that does not hold at the controls) as an InputError on the project's map (or CRS) line. */
function frames(file: string, text: string, p: Project) {
  try {
    return deriveFrames(p);
  } catch (e) {
    const path = p.map.kind === "geographic" ? "project.map.crs" : "project.map";
    throw new InputError(file, lineOfPath(text, path) ?? 1, `${path}: ${e instanceof Error ? e.message : String(e)}`);
  }
}

/** A project read and fitted: what transform and inverse work from. */
interface Fitted {
  readonly run: ProjectRun;
  readonly project: Project;
  readonly geographic: boolean;
  readonly frames: ReturnType<typeof deriveFrames>;
  readonly model: string;
  readonly fit: Transform;
  /** The command line's own warnings about the project (a k that contradicts the controls, ...), a sentence each. */
  readonly cautions: readonly (string | undefined)[];
}

/** Read the project, choose its strip, check the format suits its map, derive its frames and fit its controls. */
function fitProject(a: ProjectRun): Fitted {
  const strip = chooseStripForCli(readProjectForCli(a.projectPath, a.projectText), a.stripId);
  const project = strip.project;
  const geographic = project.map.kind === "geographic";
  if (a.format === "geojson" && !geographic)
    throw new InputError(
      a.projectPath,
      lineOfPath(a.projectText, "project.map.kind") ?? 1,
      `--format geojson: ${PLANAR_GEOJSON}`,
    );
  const f = frames(a.projectPath, a.projectText, project);
  const model = a.model ?? project.model;
  const lineOf = (i: number) => strip.error(`controls[${i}]`, "").line;
  checkControlCount(model, f.controls, a.projectPath, lineOf);
  try {
    const { fit, cautions } = fitGiven(model, f.controls, givenOver(givenOf(project), { k: a.k, crabDegrees: a.crab }));
    const image = project.strip.image;
    const off = image && offImage(project.controls, image.width, image.height);
    return {
      run: a,
      project,
      geographic,
      frames: f,
      model,
      fit,
      cautions: [...cautions, off],
    };
  } catch (e) {
    if (e instanceof FitError)
      throw strip.error(e.index === undefined ? "controls" : `controls[${e.index}]`, e.message);
    throw e;
  }
}

const part = (a: Float64Array, n: number) => a.subarray(0, n);

/** transform: pixels (id, col, row) -> S, t, X, Y (and lon, lat on a geographic map). */
function transformMode(p: Fitted): PointsMode {
  const { strip, map } = p.frames;
  return {
    model: p.model,
    across: new AcrossTrack(p.frames.controls),
    columns: (header, line, file) => {
      const table = { file, header, headerLine: line, rows: [], commentLines: [] };
      const [id, a, b] = columnIndex(table, ["id", "col", "row"]);
      const added = ["S", "t", "X", "Y", ...(p.geographic ? ["lon", "lat"] : [])];
      // GeoJSON puts the input's columns in properties, its own winning: only a CSV would have two.
      if (p.run.format === "csv") checkAddedColumns(table, added);
      return { read: { id: id!, a: a!, b: b! }, added };
    },
    compute: (rows, [S, T, X, Y, lon, lat], far) => {
      const n = rows.n;
      for (let i = 0; i < n; i++) [S![i], T![i]] = strip.toST(rows.a[i]!, rows.b[i]!);
      p.fit.toMapInto(part(S!, n), part(T!, n), part(X!, n), part(Y!, n), far.subarray(0, n));
      if (!p.geographic) return;
      for (let i = 0; i < n; i++) {
        const [u, w] = map.fromPlanar(X![i]!, Y![i]!);
        // proj4 may answer 181.07 for -178.93: every writer has the longitude in [-180, 180].
        lon![i] = wrapLongitude(u);
        lat![i] = w;
      }
    },
    t: (_rows, out, i) => out[1]![i]!,
  };
}

/** The targets, the flight path through the controls and the controls, as GeoJSON in lon/lat, a target at a time. */
function geoJsonWriter(p: Fitted, out: OutBuffer): PointsWriter {
  let header: readonly string[] = [],
    count = 0;
  const put = (f: Parameters<typeof geoJsonPieces.feature>[0]) => out.text(geoJsonPieces.feature(f, count++));
  return {
    begin: (h) => {
      header = h;
      out.text(geoJsonPieces.head);
    },
    rows: (rows, [S, T, X, Y, lon, lat], far) => {
      for (let i = 0; i < rows.n; i++) {
        const fields = rows.fields(i);
        const properties = Object.fromEntries(header.map((h, j) => [h, fields[j]!]));
        const record = {
          id: rows.id(i),
          col: rows.a[i]!,
          row: rows.b[i]!,
          S: S![i]!,
          t: T![i]!,
          X: X![i]!,
          Y: Y![i]!,
          extrapolated: far[i] === 1,
          lon: lon![i]!,
          lat: lat![i]!,
        };
        put(targetFeature(record, p.model, properties));
      }
    },
    end: () => {
      const { fit, model, project } = p;
      const { map, controls } = p.frames;
      const enabled = controls.filter((c) => c.enabled !== false);
      const xy = samplePath(fit, [...new Set([...enabled.map((c) => c.S), ...fit.range])], 0);
      const path = new Float64Array(xy.length);
      for (let i = 0; i + 1 < xy.length; i += 2) [path[i], path[i + 1]] = map.fromPlanar(xy[i]!, xy[i + 1]!);
      const records = project.controls.map((c) => ({
        id: c.id,
        enabled: c.enabled,
        col: c.strip[0],
        row: c.strip[1],
        lon: c.map[0],
        lat: c.map[1],
      }));
      for (const f of pathAndControlFeatures({ model, path, controls: records })) put(f);
      out.text(geoJsonPieces.tail(count));
      out.flush();
    },
  };
}

/** inverse: map coordinates (X, Y; or lon, lat on a geographic map) -> pixels and S, t. */
function inverseMode(p: Fitted): PointsMode {
  const { strip, map } = p.frames;
  const X = new Float64Array(BATCH_ROWS),
    Y = new Float64Array(BATCH_ROWS);
  let lonlat = false,
    lonName = "",
    latName = "",
    file = "";
  return {
    model: p.model,
    across: new AcrossTrack(p.frames.controls),
    columns: (header, line, name) => {
      const lower = header.map((h) => h.toLowerCase());
      lonlat = p.geographic && lower.includes("lon") && lower.includes("lat");
      const table = { file: name, header, headerLine: line, rows: [], commentLines: [] };
      const [id, a, b] = columnIndex(table, ["id", ...(lonlat ? ["lon", "lat"] : ["X", "Y"])]);
      checkAddedColumns(table, ["col", "row", "S", "t"]);
      lonName = header[a!]!;
      latName = header[b!]!;
      file = name;
      return { read: { id: id!, a: a!, b: b! }, added: ["col", "row", "S", "t"] };
    },
    compute: (rows, [C, R, S, T], far) => {
      const n = rows.n;
      for (let i = 0; i < n; i++) {
        const u = rows.a[i]!,
          w = rows.b[i]!;
        if (lonlat) {
          const lonWhy = longitudeProblem(u),
            latWhy = latitudeProblem(w);
          if (lonWhy) throw new InputError(file, rows.line[i]!, `column ${lonName}: ${lonWhy}`);
          if (latWhy) throw new InputError(file, rows.line[i]!, `column ${latName}: ${latWhy}`);
        }
        [X[i], Y[i]] = lonlat ? map.toPlanar([u, w]) : [u, w];
      }
      p.fit.toImageInto(part(X, n), part(Y, n), part(S!, n), part(T!, n), far.subarray(0, n));
      for (let i = 0; i < n; i++) [C![i], R![i]] = strip.toPixel(S![i]!, T![i]!);
    },
    t: (_rows, out, i) => out[3]![i]!,
  };
}

/** Run transform or inverse against a project, writing to `out`; returns stderr's warnings, or throws an InputError. */
export function runProject(a: ProjectRun, out: OutBuffer): string {
  const p = fitProject(a);
  const geojson = a.command === "transform" && a.format === "geojson";
  const mode = a.command === "transform" ? transformMode(p) : inverseMode(p);
  const report = streamPoints(a.points, mode, geojson ? geoJsonWriter(p, out) : csvWriter(out));
  const more = [
    commentWarning(a.points.name, report.comments),
    ...p.cautions,
    report.across.warning(p.model, report.total),
  ];
  return warningLines(p.fit, report, more, largeFitNotes(p.model, p.frames.controls));
}
