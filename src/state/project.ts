import type { Control } from "../geometry";
import {
  centreOf,
  localAeqd,
  planarFrame,
  projectedFrame,
  resolveCrs,
  roundTripProblem,
  type MapCoord,
  type MapFrame,
} from "../crs";
import { stripFrame, type FlightLine, type Pixel, type StripFrame, type StripTime } from "../strip";

/**
 * What a person edits, immutable (see History): one map and its frame, and one strip or several.
 * The current strip (the one the strip pane shows, and every command of commands.ts edits) is
 * at the top level: its apparent flight line, control pairs, targets, model, k and crab; the others
 * wait in `others`, in the project's order around it (strips.ts moves between them). Strip
 * positions are image pixels [col, row]; map positions are the map's own coordinates ([X, Y] on
 * a planar map, [lon, lat] on a geographic one). S, t and the planar X, Y the geometry needs are
 * derived.
 */
export interface Project {
  readonly name: string;
  readonly model: string;
  /** A measured cross-track scale (map units per strip unit), fixed in the fit; none: the model's own. */
  readonly k?: number;
  /**
   * The crab angle in degrees (track minus heading, + when the track runs left of the heading, as
   * the fit reports it), given from the flight's log and fixed in the fit; none: the model's own.
   */
  readonly crabDegrees?: number;
  readonly strip: StripSetup;
  readonly map: MapSetup;
  readonly controls: readonly ControlPair[];
  readonly targets: readonly Target[];
  /** The strips besides the current one: those before it and after it in the project's order. Absent: one strip. */
  readonly others?: { readonly before: readonly Strip[]; readonly after: readonly Strip[] };
}

/** One strip whole, as the current one stands at the top level of a Project. */
export type Strip = Pick<Project, "model" | "k" | "crabDegrees" | "strip" | "controls" | "targets">;

/** An image shown in a pane: where to fetch it (a bundled sample) or a stored blob's key. */
export interface ImageRef {
  readonly name: string;
  readonly width: number;
  readonly height: number;
  /** A URL relative to the page, for bundled samples. */
  readonly src?: string;
  /** The key of a user's image kept in the browser's storage. */
  readonly key?: string;
}

export interface StripSetup {
  /**
   * The strip's id in the project: one strip's may be left out (it is then DEFAULT_STRIP_ID);
   * with several strips each has its own. Point ids are unique within a strip, not across.
   */
  readonly id?: string;
  /** What a person calls it (the strips list shows the id where there is none). */
  readonly name?: string;
  /** No image: the pane shows the strip frame only (the Ling sample). */
  readonly image?: ImageRef;
  readonly line: FlightLine;
  /** When the strip was flown, along S (strip/clock.ts): a target without a time of its own takes its time from this. */
  readonly time?: StripTime;
}

/** A scanned map placed in map units: pixel (col, row) -> (X, Y) by a world file's six numbers. */
export interface PlacedImage extends ImageRef {
  /** World file order: A (X per col), D (Y per col), B (X per row), E (Y per row), C, F (X, Y of pixel 0,0's centre). */
  readonly world: readonly [number, number, number, number, number, number];
}

export type MapSetup =
  | {
      readonly kind: "planar";
      /** km per map unit (the paper's map: 20 km = 12.6 quarter inches). */
      readonly kmPerUnit: number;
      /** What one unit is called ("1/4 inch", "m"). */
      readonly units: string;
      readonly image?: PlacedImage;
    }
  | {
      readonly kind: "geographic";
      /** The projected CRS as the user wrote it; empty: local azimuthal equidistant about the controls. */
      readonly crs: string;
      /** An XYZ tile layer ({z}/{x}/{y}); empty url: no tiles. */
      readonly tiles: { readonly url: string; readonly attribution: string };
      /** A raster with known lon/lat bounds [west, south, east, north], shown instead of or over the tiles. */
      readonly raster?: ImageRef & { readonly bounds: readonly [number, number, number, number] };
    };

export interface ControlPair {
  readonly id: string;
  readonly strip: Pixel;
  readonly map: MapCoord;
  readonly enabled: boolean;
}

export interface Target {
  readonly id: string;
  readonly label?: string;
  /**
   * The floe (or any moving thing) it is: the same floe id on several strips links the sightings
   * into a track. Within a strip a floe id names one target at most.
   */
  readonly floe?: string;
  /** When it was seen, as written (ISO 8601 or whatever the film says); none: the strip's time at its S. */
  readonly time?: string;
  readonly strip: Pixel;
  /** Its true (or independently measured) map position, in map coordinates, where known. */
  readonly truth?: MapCoord;
}

/** OpenStreetMap's standard tiles and the attribution its tile policy asks for. */
export const OSM_TILES = {
  url: "https://tile.openstreetmap.org/{z}/{x}/{y}.png",
  attribution: "© OpenStreetMap contributors",
} as const;

/** Which pane a point is placed in. */
export type Frame = "strip" | "map";

/** The strip frame of a project. Throws with the reason when the flight line is unusable. */
export const stripFrameOf = (p: Project): StripFrame => stripFrame(p.strip.line);

/** Every strip's controls, in the project's order of strips (whichever is current: one frame, bit for bit). */
export const allControls = (p: Project): ControlPair[] => [
  ...(p.others?.before ?? []).flatMap((s) => s.controls),
  ...p.controls,
  ...(p.others?.after ?? []).flatMap((s) => s.controls),
];

/**
 * The map frame of a project, one for all its strips. A geographic map with no CRS named
 * projects about the mean of every strip's controls (about the origin of lon/lat with none yet).
 */
export function mapFrameOf(p: Project): MapFrame {
  const m = p.map;
  if (m.kind === "planar") return planarFrame(m.kmPerUnit);
  if (m.crs.trim() !== "") {
    const def = resolveCrs(m.crs);
    if (def instanceof Error) throw def;
    return projectedFrame(def);
  }
  const [lon, lat] = centreOf(allControls(p).map((c) => c.map)) ?? [0, 0];
  return projectedFrame(localAeqd(lon, lat));
}

/**
 * Do two map setups make the same map frame? mapFrameOf reads the kind and the km per unit or the
 * CRS as written, not the tiles, the images or the unit's name. (A geographic map without a CRS
 * is centred on the controls: the same setup then, its frame moving with them.)
 */
export const sameMapFrame = (a: MapSetup, b: MapSetup): boolean =>
  a === b ||
  (a.kind === "planar"
    ? b.kind === "planar" && a.kmPerUnit === b.kmPerUnit
    : b.kind === "geographic" && a.crs === b.crs);

/** The frames of a project and its controls as the geometry takes them (S, t; planar X, Y). */
export interface Derived {
  readonly strip: StripFrame;
  readonly map: MapFrame;
  readonly controls: readonly Control[];
  /** Targets' S and t, in project order. */
  readonly targetS: Float64Array;
  readonly targetT: Float64Array;
}

/**
 * The frames and the controls, without the targets (cheap: what a drag recomputes). Throws with
 * the reason when the flight line is unusable, or a geographic map's CRS does not hold at a
 * control (roundTripProblem).
 */
export function deriveFrames(p: Project): Omit<Derived, "targetS" | "targetT"> {
  const strip = stripFrameOf(p),
    map = mapFrameOf(p);
  if (p.map.kind === "geographic") {
    const why = roundTripProblem(
      map,
      p.controls.map((c) => ({ name: `control ${c.id}`, at: c.map })),
    );
    if (why) throw new Error(why);
  }
  const controls = p.controls.map((c): Control => {
    const [S, t] = strip.toST(c.strip[0], c.strip[1]);
    const [X, Y] = map.toPlanar(c.map);
    return { id: c.id, S, t, X, Y, enabled: c.enabled };
  });
  return { strip, map, controls };
}

/** The targets' S and t through a strip frame. */
export function targetsST(targets: readonly Target[], strip: StripFrame): { S: Float64Array; t: Float64Array } {
  const n = targets.length,
    S = new Float64Array(n),
    t = new Float64Array(n);
  targets.forEach((q, i) => {
    [S[i], t[i]] = strip.toST(q.strip[0], q.strip[1]);
  });
  return { S, t };
}

export function derive(p: Project): Derived {
  const frames = deriveFrames(p);
  const { S, t } = targetsST(p.targets, frames.strip);
  return { ...frames, targetS: S, targetT: t };
}
