/** Controls and targets read from files and joined to the project (ids renamed where taken). */
import { InputError, type Field, type MappedRow, type PointsFile } from "../../io";
import { floeHolder, nextId, type Command, type ControlPair, type Project, type Target } from "../../state";

/**
 * Controls and targets read from files, checked against the project they join: the map's kind
 * decides what the map columns mean. No DOM; the Data menu reads the files and asks for columns.
 */

/** The columns a CSV must map: targets need their pixel; controls their pixel and map position. */
export function requiredFields(kind: "targets" | "controls", project: Project): Field[] {
  if (kind === "targets") return ["id", "col", "row"];
  return project.map.kind === "geographic" ? ["id", "col", "row", "lon", "lat"] : ["id", "col", "row", "X", "Y"];
}

/**
 * Does a `#CRS:` line mean lon/lat on WGS 84 (what QGIS writes for EPSG:4326)? A projected CRS
 * (WKT PROJCS/PROJCRS, a proj string with another +proj) is not, though its datum be WGS 84.
 */
export function isWgs84LonLat(crs: string): boolean {
  const s = crs.trim();
  if (/^(PROJCS|PROJCRS|PROJECTEDCRS)\b/i.test(s) || /\+proj=(?!longlat\b|latlong\b)/i.test(s)) return false;
  return /EPSG["',:\s]*4326\b|WGS[\s_]*84|\+proj=(longlat|latlong)\b/i.test(s);
}

/** A longitude and latitude, or the line's InputError. */
function checkLonLat(file: string, line: number, lon: number, lat: number): void {
  if (!(Math.abs(lat) <= 90))
    throw new InputError(file, line, `${lat} is not a latitude (-90 to 90): a geographic map takes lon, lat`);
  if (!(Math.abs(lon) <= 360))
    throw new InputError(file, line, `${lon} is not a longitude: a geographic map takes lon, lat`);
}

/** Ids for new controls: a wanted id that is taken (or already given) becomes `<id>_1`, `<id>_2`, ...; none: P1, P2, ... */
function freshIds(project: Project, wanted: readonly (string | undefined)[]): string[] {
  const taken = new Set(project.controls.map((c) => c.id));
  return wanted.map((w) => {
    const id = w === undefined ? nextId(taken, "P") : taken.has(w) ? nextId(taken, `${w}_`) : w;
    taken.add(id);
    return id;
  });
}

/** What a file adds: the controls, and which ids were renamed because they were taken. */
export interface ImportedControls {
  readonly controls: readonly ControlPair[];
  readonly renamed: readonly (readonly [string, string])[];
}

/**
 * Controls from a `.points` file. On a geographic map mapX, mapY are lon, lat: a `#CRS:` line
 * for anything but WGS 84 is refused (the file's projected coordinates would be wrong points).
 * On a planar map they are the map's own units, and a `#CRS:` line is left unread.
 */
export function controlsFromPoints(project: Project, points: PointsFile, file: string): ImportedControls {
  const geo = project.map.kind === "geographic";
  if (geo && points.crs !== undefined && points.crs !== "" && !isWgs84LonLat(points.crs)) {
    throw new InputError(
      file,
      1,
      `the file's CRS is not WGS 84 lon/lat (${points.crs.slice(0, 60)}…): a geographic map reads .points in EPSG:4326; set QGIS's target CRS to EPSG:4326 and save the points again`,
    );
  }
  if (geo) for (const p of points.points) checkLonLat(file, p.line, p.mapX, p.mapY);
  const ids = freshIds(
    project,
    points.points.map(() => undefined),
  );
  return {
    controls: points.points.map((p, i) => ({
      id: ids[i]!,
      strip: [p.col, p.row] as const,
      map: [p.mapX, p.mapY] as const,
      enabled: p.enabled,
    })),
    renamed: [],
  };
}

/** Controls from a CSV read through a mapping (see requiredFields). */
export function controlsFromRows(project: Project, rows: readonly MappedRow[], file: string): ImportedControls {
  const geo = project.map.kind === "geographic";
  if (rows.length === 0) throw new InputError(file, 1, "no controls in the file");
  const pairs = rows.map((r) => {
    const v = r.values;
    const map = geo ? ([v.lon!, v.lat!] as const) : ([v.X!, v.Y!] as const);
    if (geo) checkLonLat(file, r.line, map[0], map[1]);
    return { wanted: r.id!, strip: [v.col!, v.row!] as const, map, enabled: r.enabled };
  });
  const ids = freshIds(
    project,
    pairs.map((p) => p.wanted),
  );
  return {
    controls: pairs.map((p, i) => ({ id: ids[i]!, strip: p.strip, map: p.map, enabled: p.enabled })),
    renamed: pairs.flatMap((p, i) => (ids[i] !== p.wanted ? [[p.wanted, ids[i]!] as const] : [])),
  };
}

/**
 * Targets from a CSV read through a mapping: id, pixel, and label, time and true position
 * (true_X, true_Y on a planar map; true_lon, true_lat on a geographic one) where mapped. A
 * row may leave its true position empty, but not half of it.
 */
export function targetsFromRows(project: Project, rows: readonly MappedRow[], file: string): Target[] {
  if (rows.length === 0) throw new InputError(file, 1, "no targets in the file");
  const geo = project.map.kind === "geographic";
  const [fx, fy] = geo ? (["trueLon", "trueLat"] as const) : (["trueX", "trueY"] as const);
  return rows.map((r) => {
    const x = r.values[fx],
      y = r.values[fy];
    if ((x === undefined) !== (y === undefined)) {
      throw new InputError(
        file,
        r.line,
        `a true position needs both ${geo ? "true_lon and true_lat" : "true_X and true_Y"}; this row has only ${x === undefined ? fy : fx}`,
      );
    }
    if (geo && x !== undefined) checkLonLat(file, r.line, x, y!);
    return {
      id: r.id!,
      ...(r.label !== undefined ? { label: r.label } : {}),
      ...(r.floe !== undefined ? { floe: r.floe } : {}),
      ...(r.time !== undefined ? { time: r.time } : {}),
      strip: [r.values.col!, r.values.row!] as const,
      ...(x !== undefined ? { truth: [x, y!] as const } : {}),
    };
  });
}

/**
 * Targets joining those the project has: an id that is taken (by a target or a control) becomes
 * `<id>_1`, `<id>_2`, ...; with the renames made.
 */
export function joinTargets(
  project: Project,
  targets: readonly Target[],
): { targets: Target[]; renamed: (readonly [string, string])[] } {
  const taken = new Set([...project.targets.map((t) => t.id), ...project.controls.map((c) => c.id)]);
  const renamed: (readonly [string, string])[] = [];
  const out = targets.map((t) => {
    if (!taken.has(t.id)) {
      taken.add(t.id);
      return t;
    }
    const id = nextId(taken, `${t.id}_`);
    taken.add(id);
    renamed.push([t.id, id]);
    return { ...t, id };
  });
  return { targets: out, renamed };
}

/**
 * Targets read from rows may not bring a floe id a target of the strip they join has already (a
 * floe is one point on a strip; the same floe on another strip is a track, on purpose): the
 * first such row is refused on its line. `project`: the strip as the targets will join it.
 */
export function checkFloesJoin(
  project: Project,
  targets: readonly Target[],
  rows: readonly MappedRow[],
  file: string,
): void {
  targets.forEach((t, i) => {
    const other = t.floe === undefined ? undefined : floeHolder(project, t.floe);
    if (other)
      throw new InputError(
        file,
        rows[i]!.line,
        `floe '${t.floe}' is target ${other.id} on this strip already: a floe is one point on a strip`,
      );
  });
}

/** Add several targets in one step (ids already made unique by joinTargets). */
export const addTargets =
  (targets: readonly Target[]): Command =>
  (p) =>
    targets.length === 0 ? p : { ...p, targets: [...p.targets, ...targets] };

/** Add several controls in one step (ids already made unique by the readers above). */
export const addControls =
  (controls: readonly ControlPair[]): Command =>
  (p) =>
    controls.length === 0 ? p : { ...p, controls: [...p.controls, ...controls] };

/** Replace the whole project (an opened project file): one undoable step. */
export const replaceProject =
  (next: Project): Command =>
  (p) =>
    p === next ? p : next;
