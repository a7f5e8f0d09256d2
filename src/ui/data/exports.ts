/** The files the Data menu writes: targets as CSV and GeoJSON, controls as CSV and QGIS .points, the project. */
import { samplePath } from "../../geometry";
import {
  PLANAR_GEOJSON,
  WGS84_WKT,
  projectTargets,
  writeControlsCsv,
  writeGeoJson,
  writePoints,
  writeTargetsCsv,
  wrapLongitude,
  type TargetRecord,
} from "../../io";
import { deriveFrames, writeProject, type Derived, type Project } from "../../state";
import { controlQuality, type Solution } from "../fit/fitting";
import { errorEstimates } from "../panels/targets-table";

export { exportNames, fileStem } from "./file-names";

/**
 * The files the Data menu writes, as text: the targets (CSV, GeoJSON), the controls (CSV, QGIS
 * `.points`), the project file. No DOM here; `download` turns a text into a file.
 */

/** The error column's name in the targets CSV: the table's "error estimate (km)". */
export const ERROR_COLUMN = "error_km";
/** The controls CSV's residual and leave-one-out columns: the controls table's, in km. */
export const RESIDUAL_COLUMN = "residual_km";
export const LEAVE_ONE_OUT_COLUMN = "leave_one_out_km";

const isGeographic = (p: Project) => p.map.kind === "geographic";

/** The targets through a solution's fit, as the writers take them. */
export function targetRecords(solution: Solution): TargetRecord[] {
  const { project, derived, fit } = solution;
  return projectTargets(project.targets, derived.strip, fit, derived.map, isGeographic(project));
}

/** Each target's error estimate in km, the targets table's. */
const errorsKm = (solution: Solution): number[] =>
  Array.from(errorEstimates(solution), (e) => e * solution.derived.map.kmPerUnit);

/** The targets CSV, with the table's error estimate (km) as the last column. */
export function targetsCsv(solution: Solution): string {
  const errors = errorsKm(solution);
  const { project } = solution,
    geographic = isGeographic(project);
  // True positions, where the project has any, as the import reads them back.
  const truth = project.targets.some((t) => t.truth)
    ? {
        names: geographic ? (["true_lon", "true_lat"] as const) : (["true_X", "true_Y"] as const),
        values: project.targets.map((t) => t.truth),
      }
    : undefined;
  const strip = project.strip.image?.name ?? project.name;
  return writeTargetsCsv(targetRecords(solution), {
    model: project.model,
    strip,
    geographic,
    errors,
    errorName: ERROR_COLUMN,
    ...(truth ? { truth } : {}),
  });
}

/**
 * The targets (each with the table's error estimate in km, as the CSV's ERROR_COLUMN, where it is
 * finite), the fitted flight path and the controls as GeoJSON (a geographic map only: throws
 * PLANAR_GEOJSON otherwise).
 */
export function targetsGeoJson(solution: Solution): string {
  const { project, derived, fit } = solution;
  if (!isGeographic(project)) throw new Error(PLANAR_GEOJSON);
  const enabled = derived.controls.filter((c) => c.enabled !== false);
  const xy = samplePath(fit, [...new Set([...enabled.map((c) => c.S), ...fit.range])], 0);
  const path = new Float64Array(xy.length);
  for (let i = 0; i + 1 < xy.length; i += 2) [path[i], path[i + 1]] = derived.map.fromPlanar(xy[i]!, xy[i + 1]!);
  const quality = controlQuality(solution);
  return writeGeoJson(
    {
      model: project.model,
      targets: targetRecords(solution),
      targetProperties: errorsKm(solution).map((e) => (Number.isFinite(e) ? { [ERROR_COLUMN]: e } : {})),
      path,
      controls: project.controls.map((c) => {
        const r = quality.get(c.id)?.residual;
        return {
          id: c.id,
          enabled: c.enabled,
          col: c.strip[0],
          row: c.strip[1],
          lon: c.map[0],
          lat: c.map[1],
          ...(r !== undefined && Number.isFinite(r) ? { residual: r } : {}),
        };
      }),
    },
    true,
  );
}

/**
 * The controls as a QGIS `.points` file: map coordinates as the project holds them (lon, lat on a
 * geographic map, with WGS 84's `#CRS:` line; X, Y on a planar map), and, where the solution has
 * fitted the same controls, the residual (fitted minus given) in those coordinates.
 */
export function controlsPoints(project: Project, solution: Solution | undefined): string {
  const geo = isGeographic(project);
  const fitted = solution && solution.project.controls === project.controls ? solution : undefined;
  const planar = new Map(fitted?.derived.controls.map((c) => [c.id, c]));
  return writePoints(
    project.controls.map((c) => {
      // Longitudes in [-180, 180], as every writer gives them; a residual across 180 the short way.
      const mapX = geo ? wrapLongitude(c.map[0]) : c.map[0];
      const base = { mapX, mapY: c.map[1], col: c.strip[0], row: c.strip[1], enabled: c.enabled };
      const d = planar.get(c.id);
      if (!fitted || !d) return base;
      const q = fitted.fit.toMap(d.S, d.t);
      const [x, y] = geo ? fitted.derived.map.fromPlanar(q.X, q.Y) : [q.X, q.Y];
      const dX = geo ? wrapLongitude(x - mapX) : x - c.map[0],
        dY = y - c.map[1];
      return Number.isFinite(dX) && Number.isFinite(dY) ? { ...base, dX, dY, residual: Math.hypot(dX, dY) } : base;
    }),
    geo ? WGS84_WKT : undefined,
  );
}

/**
 * The controls as CSV, in columns the CSV import reads without asking: id, enabled, col, row, the
 * strip frame's S, t and the planar X, Y (a geographic map's projected ones, then its lon, lat),
 * and, where the solution has fitted the same controls, each one's residual and leave-one-out
 * error in km (empty where the fit has none). Without such a fit the frames are the project's
 * own, where they can be made (S, t and a geographic map's X, Y are left out where not).
 */
export function controlsCsv(project: Project, solution: Solution | undefined): string {
  const geo = isGeographic(project);
  const fitted = solution && solution.project.controls === project.controls ? solution : undefined;
  let frames: Pick<Derived, "controls" | "map"> | undefined = fitted?.derived;
  if (!frames) {
    try {
      frames = deriveFrames(project);
    } catch {
      frames = undefined; // a CRS that is not there (yet): the positions as the project holds them
    }
  }
  const planar = new Map(frames?.controls.map((c) => [c.id, c]));
  const quality = fitted ? controlQuality(fitted) : undefined;
  const km = frames?.map.kmPerUnit ?? NaN;
  return writeControlsCsv(
    project.controls.map((c) => {
      const d = planar.get(c.id),
        q = quality?.get(c.id);
      return {
        id: c.id,
        enabled: c.enabled,
        col: c.strip[0],
        row: c.strip[1],
        ...(d ? { S: d.S, t: d.t } : {}),
        ...(geo ? (d ? { X: d.X, Y: d.Y } : {}) : { X: c.map[0], Y: c.map[1] }),
        ...(geo ? { lon: c.map[0], lat: c.map[1] } : {}),
        ...(q ? { residual: q.residual * km, leaveOneOut: q.leaveOneOut * km } : {}),
      };
    }),
    { geographic: geo, residualName: RESIDUAL_COLUMN, leaveOneOutName: LEAVE_ONE_OUT_COLUMN },
  );
}

/** The project file (`*.unbend.json`). */
export const projectFile = (project: Project): string => writeProject(project) + "\n";
