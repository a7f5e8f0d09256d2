import type proj4Module from "proj4";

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
  if (s.startsWith("+proj=")) {
    try {
      projections()(s); // parses, or throws
    } catch (e) {
      return new Error(`the proj string could not be read: ${e instanceof Error ? e.message : String(e)}`);
    }
    if (/\+proj=longlat\b/.test(s)) return new Error("a longlat proj string is not a projected CRS");
    return s;
  }
  return new Error(
    `'${s}' is not a CRS: write EPSG:code (${KNOWN_EPSG}), "UTM 4N", or a proj string starting with +proj=`,
  );
}

/** The local azimuthal equidistant projection about (lon, lat), in metres. */
export const localAeqd = (lon: number, lat: number) =>
  `+proj=aeqd +lat_0=${lat} +lon_0=${lon} +x_0=0 +y_0=0 +datum=WGS84 +units=m +no_defs`;

/** km per unit of a proj string's linear unit (metres unless it says otherwise). */
function kmPerUnitOf(definition: string): number {
  const toMeter = /\+to_meter=([0-9.eE+-]+)/.exec(definition);
  if (toMeter) return Number(toMeter[1]) / 1000;
  const units = /\+units=(\w+)/.exec(definition)?.[1] ?? "m";
  const metres: Record<string, number> = { m: 1, km: 1000, ft: 0.3048, "us-ft": 1200 / 3937 };
  const m = metres[units];
  if (m === undefined) throw new Error(`the CRS's unit '${units}' is not one of m, km, ft, us-ft`);
  return m / 1000;
}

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
