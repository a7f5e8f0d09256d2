import type proj4Module from "proj4";
import { LONLAT_NAMES, readProjString } from "./proj-string";

/**
 * proj4 is a third of the app's JavaScript and only geographic maps need it, so it is loaded on
 * demand: `loadProjections()` before the first projected frame (the command line and the tests
 * load it at start; the app when a geographic map is opened or chosen).
 */
let proj4: typeof proj4Module | undefined;

export async function loadProjections(): Promise<void> {
  proj4 ??= (await import("proj4")).default;
}

/** Whether projected frames can be made now. */
export const projectionsLoaded = (): boolean => proj4 !== undefined;

/**
 * What resolveCrs answers for a proj string that reads right but needs proj4 to be checked to the
 * end, while proj4 is still loading: no fault of the CRS, which is checked once proj4 is here.
 * Anything that needs a frame now refuses it as it does any Error. Its message is the one wording of
 * this for a person (the CRS field's note, checkCrs in src/state/map-setup.ts).
 */
export class ProjectionsLoading extends Error {
  constructor() {
    super("the projection library is loading; this CRS is checked once it is here");
    this.name = "ProjectionsLoading";
  }
}

function projections(): typeof proj4Module {
  if (!proj4) throw new Error("the projection library is not loaded yet (loadProjections)");
  return proj4;
}

/**
 * Map frames (DESIGN, "Frames and conventions"). A planar map is used as it is: X east, Y north
 * in the map's own units. A geographic map is shown in lon/lat, and the geometry runs in a
 * projected CRS: one the user names (an EPSG code this module knows, or a proj string), or by
 * default a local azimuthal equidistant projection centred on the controls.
 */

/** A map point in the map's own coordinates: [X, Y] on a planar map, [lon, lat] on a geographic one. */
export type MapCoord = readonly [number, number];

export interface MapFrame {
  /** The projection used, as a proj string (or "planar"). */
  readonly definition: string;
  /** km per unit of the projected frame. */
  readonly kmPerUnit: number;
  /** Map coordinates -> the planar frame the geometry runs in. */
  toPlanar(p: MapCoord): [number, number];
  /** The planar frame -> map coordinates. */
  fromPlanar(X: number, Y: number): [number, number];
}

/** The planar frame of a scanned map: map coordinates are already X, Y. */
export function planarFrame(kmPerUnit: number): MapFrame {
  if (!(kmPerUnit > 0) || !Number.isFinite(kmPerUnit)) throw new Error("km per map unit must be a positive number");
  return { definition: "planar", kmPerUnit, toPlanar: (p) => [p[0], p[1]], fromPlanar: (X, Y) => [X, Y] };
}

/** Projections named by EPSG code that need no download (polar stereographic, Alaska Albers, web Mercator). */
const KNOWN: Readonly<Record<number, string>> = {
  3413: "+proj=stere +lat_0=90 +lat_ts=70 +lon_0=-45 +x_0=0 +y_0=0 +datum=WGS84 +units=m +no_defs",
  3995: "+proj=stere +lat_0=90 +lat_ts=71 +lon_0=0 +x_0=0 +y_0=0 +datum=WGS84 +units=m +no_defs",
  3031: "+proj=stere +lat_0=-90 +lat_ts=-71 +lon_0=0 +x_0=0 +y_0=0 +datum=WGS84 +units=m +no_defs",
  3976: "+proj=stere +lat_0=-90 +lat_ts=-70 +lon_0=0 +x_0=0 +y_0=0 +datum=WGS84 +units=m +no_defs",
  3338: "+proj=aea +lat_0=50 +lon_0=-154 +lat_1=55 +lat_2=65 +x_0=0 +y_0=0 +datum=NAD83 +units=m +no_defs",
  3857: "+proj=merc +a=6378137 +b=6378137 +lat_ts=0 +lon_0=0 +x_0=0 +y_0=0 +k=1 +units=m +nadgrids=@null +no_defs",
};

/** The EPSG codes `resolveCrs` understands, for help text. */
export const KNOWN_EPSG =
  "EPSG:3413, 3995, 3031, 3976, 3338, 3857, and WGS 84 UTM zones (EPSG:32601-32660 north, 32701-32760 south)";

/**
 * A CRS as the user writes it ("EPSG:3413", "epsg:32604", "UTM 4N", or a proj string
 * "+proj=..."), as a proj string; an Error saying what is wrong otherwise.
 */
export function resolveCrs(text: string): string | Error {
  const s = text.trim();
  const epsg = /^epsg:\s*(\d+)$/i.exec(s);
  if (epsg) {
    const code = Number(epsg[1]);
    if (KNOWN[code]) return KNOWN[code];
    if ((code >= 32601 && code <= 32660) || (code >= 32701 && code <= 32760)) {
      return `+proj=utm +zone=${code % 100} ${code > 32700 ? "+south " : ""}+datum=WGS84 +units=m +no_defs`;
    }
    if (code === 4326)
      return new Error(
        "EPSG:4326 is lon/lat, not a projected CRS: name a projected one (e.g. EPSG:3413) or leave it empty for a local one",
      );
    return new Error(`EPSG:${code} is not one this app knows offline (${KNOWN_EPSG}); give its proj string instead`);
  }
  const utm = /^utm\s*(\d{1,2})\s*([ns])$/i.exec(s);
  if (utm) {
    const zone = Number(utm[1]);
    if (zone < 1 || zone > 60) return new Error(`UTM zone ${zone} does not exist (1-60)`);
    return `+proj=utm +zone=${zone} ${utm[2]!.toLowerCase() === "s" ? "+south " : ""}+datum=WGS84 +units=m +no_defs`;
  }
  if (s.startsWith("+proj=")) return checkedProjString(s);
  return new Error(
    `'${s}' is not a CRS: write EPSG:code (${KNOWN_EPSG}), "UTM 4N", or a proj string starting with +proj=`,
  );
}

/** What proj4 builds from a proj string, as far as the checks below read it. */
interface BuiltProjection {
  readonly projName?: string;
  /** Metres per unit, where the string names a unit other than the metre. */
  readonly to_meter?: number;
  /** Set when `+datum` named a datum proj4 knows. */
  readonly datumName?: string;
  readonly a: number;
  readonly b: number;
}

const built = (definition: string) => new (projections().Proj)(definition) as unknown as BuiltProjection;

/**
 * A proj string read strictly (readProjString), then as proj4 builds it: a map projection
 * (not lon/lat, not geocentric X, Y, Z), a datum and an ellipsoid proj4 knows, a linear unit.
 * The string as it is, or an Error naming what is wrong (ProjectionsLoading: proj4 is not here yet).
 */
function checkedProjString(s: string): string | Error {
  const params = readProjString(s);
  if (typeof params === "string") return new Error(`the proj string is not right: ${params}`);
  const name = String(params.get("proj")).toLowerCase();
  // ob_tran rotates the pole of another projection: lon/lat again when that one is.
  const rotated = String(params.get("o_proj")).toLowerCase();
  if (LONLAT_NAMES.has(name) || (name === "ob_tran" && LONLAT_NAMES.has(rotated)))
    return new Error(
      `+proj=${params.get("proj")}${name === "ob_tran" ? ` +o_proj=${params.get("o_proj")}` : ""} is lon/lat, not a projected CRS: name a projected one (e.g. EPSG:3413) or leave it empty for a local one`,
    );
  if (name === "geocent")
    return new Error("+proj=geocent is Earth-centred X, Y, Z, not a map projection: name a projected CRS");
  if (!proj4) return new ProjectionsLoading();
  let p: BuiltProjection;
  try {
    p = built(s);
  } catch (e) {
    return new Error(`the proj string could not be read: ${e instanceof Error ? e.message : String(e)}`);
  }
  if (params.has("datum") && p.datumName === undefined)
    return new Error(`the proj string is not right: +datum=${params.get("datum")} is not a datum proj4 knows`);
  const ellps = params.get("ellps");
  if (typeof ellps === "string" && !/^wgs84$/i.test(ellps)) {
    const wgs84 = built("+proj=longlat +ellps=WGS84"),
      named = built(`+proj=longlat +ellps=${ellps}`);
    // proj4 takes an ellipsoid it does not know for WGS 84's without a word.
    if (named.a === wgs84.a && named.b === wgs84.b)
      return new Error(`the proj string is not right: +ellps=${ellps} is not an ellipsoid proj4 knows`);
  }
  const units = params.get("units");
  if (typeof units === "string" && units !== "m" && !params.has("to_meter") && p.to_meter === undefined)
    return new Error(
      `the proj string is not right: +units=${units} is not a linear unit proj4 knows (m, km, ft, us-ft, mi, ...)`,
    );
  return s;
}

/** The local azimuthal equidistant projection about (lon, lat), in metres. */
export const localAeqd = (lon: number, lat: number) =>
  `+proj=aeqd +lat_0=${lat} +lon_0=${lon} +x_0=0 +y_0=0 +datum=WGS84 +units=m +no_defs`;

/** km per unit of a proj string's linear unit, as proj4 built it (metres unless it says otherwise). */
const kmPerUnitOf = (definition: string): number => (built(definition).to_meter ?? 1) / 1000;

/** The projected frame of a geographic map: lon/lat <-> X, Y through proj4. */
export function projectedFrame(definition: string): MapFrame {
  const converter = projections()("+proj=longlat +datum=WGS84 +no_defs", definition);
  return {
    definition,
    kmPerUnit: kmPerUnitOf(definition),
    toPlanar: (p) => {
      const [X, Y] = converter.forward([p[0], p[1]]);
      return [X!, Y!];
    },
    fromPlanar: (X, Y) => {
      const [lon, lat] = converter.inverse([X, Y]);
      return [lon!, lat!];
    },
  };
}

/** The mean of lon/lat points (longitudes unwrapped about the first), for a local projection's centre. */
export function centreOf(points: readonly MapCoord[]): [number, number] | undefined {
  if (points.length === 0) return undefined;
  const lon0 = points[0]![0];
  let lon = 0,
    lat = 0;
  for (const [x, y] of points) {
    lon += ((((x - lon0) % 360) + 540) % 360) - 180 + lon0;
    lat += y;
  }
  const c = lon / points.length;
  return [((((c + 180) % 360) + 360) % 360) - 180, lat / points.length];
}
