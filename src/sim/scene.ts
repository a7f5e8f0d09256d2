/**
 * A synthetic coastal sea-ice scene in a planar map frame (km, X east, Y north) laid along a
 * simulated flight: land on one side of a wiggling coastline, a band of fast ice along it, open
 * water with drifting floes, and small distinct landmarks (islands, lakes, a spit) to pick as
 * controls. Every landmark and floe is placed by its strip position (S, t) and drawn around the
 * flight's exact ground image of it, so its truth is exact without inverting the flight. The
 * ground and the surface at a point: scene-ground.ts; the features and their placing:
 * scene-features.ts.
 */
import type { Flight, Vec } from "./flight";
import { placeFloes, placeLakes, placeLandmark, type Placing } from "./scene-features";
import { COAST_STEP, chordOf, classify, featureIndex, groundAlong, seaward } from "./scene-ground";

export { inside } from "./scene-ground";

/** What the ground is at a point. Lakes and sea are both water. */
export type Surface = "land" | "fastIce" | "floe" | "water";

/** A closed outline (km), with a bounding circle about (cx, cy). */
export interface Outline {
  readonly cx: number;
  readonly cy: number;
  readonly radius: number;
  readonly xs: Float64Array;
  readonly ys: Float64Array;
}

export type LandmarkKind = "island" | "lake" | "spit";

/** Where a landmark goes: its strip position and size (km: island or lake radius, spit length). */
export interface LandmarkSpec {
  readonly id: string;
  readonly kind: LandmarkKind;
  readonly S: number;
  readonly t: number;
  readonly size: number;
}

/** A placed landmark: its strip position and the flight's exact ground image of it (a lake's or island's centre, a spit's tip). */
export interface Landmark extends LandmarkSpec {
  readonly X: number;
  readonly Y: number;
  readonly outline: Outline;
}

/** A placed floe: strip position of its centre, the exact ground image of it, and its outline. */
export interface Floe {
  readonly id: string;
  readonly S: number;
  readonly t: number;
  readonly X: number;
  readonly Y: number;
  readonly outline: Outline;
}

export interface SceneSpec {
  readonly seed: number;
  /** Mean offset of the coastline from the track (km, + left of the flight). */
  readonly coastOffset: number;
  /** Amplitudes (km) of the coastline's three wiggles, long to short. */
  readonly coastWiggle: readonly [number, number, number];
  /** Mean width of the fast-ice band seaward of the coast (km). */
  readonly fastIceWidth: number;
  readonly landmarks: readonly LandmarkSpec[];
  /** Floes: how many, over which S and t, radius range (km). */
  readonly floes: {
    readonly count: number;
    readonly S: readonly [number, number];
    readonly t: readonly [number, number];
    readonly radius: readonly [number, number];
  };
  /** Unnamed thaw lakes scattered over the land. */
  readonly lakes: number;
  /** How far past the ends of the flight the coast and lakes go (km along the track's chord). */
  readonly extent: number;
  /** Moves a chosen strip position before it is used, e.g. onto a grid of image pixels. Default: none. */
  readonly snap?: (S: number, t: number) => readonly [number, number];
}

/**
 * The fast-ice edge as a table over the track's chord: the map point of node j is
 * `origin + u (ex, ey) + v (-ey, ex)` with u = u0 + j step, v = v[j], linear between nodes
 * (the scene's own edge: seaward of it is open water). The drift field runs along it.
 */
export interface EdgeTable {
  readonly origin: Vec;
  readonly ex: number;
  readonly ey: number;
  readonly u0: number;
  readonly step: number;
  readonly v: Float64Array;
}

/** An immutable scene: its landmarks and floes, and the surface at any map point. */
export interface Scene {
  readonly spec: SceneSpec;
  readonly landmarks: readonly Landmark[];
  /** In S order, ids F1, F2, ... */
  readonly floes: readonly Floe[];
  /** Decorative lakes (not landmarks). */
  readonly lakes: readonly Outline[];
  classify(X: number, Y: number): Surface;
  /** Seaward distance from the coastline across the track's chord (km, < 0 on land, islands and lakes aside). */
  seaward(X: number, Y: number): number;
  /** The fast-ice edge's table (a copy). */
  iceEdge(): EdgeTable;
}

/**
 * Build the scene along `flight`. Deterministic in `spec.seed`. Throws when a landmark does not
 * sit where its kind needs (a lake or spit root on land, an island or spit tip at sea) or when
 * the floes do not fit in the open water.
 *
 * @example
 * const scene = buildScene(flight, spec);
 * scene.classify(scene.floes[0].X, scene.floes[0].Y); // "floe"
 */
export function buildScene(flight: Flight, spec: SceneSpec): Scene {
  const ground = groundAlong(flight, spec, chordOf(flight));
  // Features, checked in this order: islands, lakes, spits (over whatever is below), then floes.
  const pl: Placing = {
    ground,
    flight,
    spec,
    snap: spec.snap ?? ((S: number, t: number) => [S, t] as const),
    placed: [],
  };
  const landmarks = spec.landmarks.map((s) => placeLandmark(pl, s));
  const lakes = placeLakes(pl);
  const floes = placeFloes(pl);
  const cells = featureIndex(pl.placed);
  return {
    spec,
    landmarks,
    floes,
    lakes,
    classify: (X, Y) => classify(ground, cells, X, Y),
    seaward: (X, Y) => seaward(ground, X, Y),
    iceEdge: () => ({
      origin: ground.a,
      ex: ground.ex,
      ey: ground.ey,
      u0: ground.u0,
      step: COAST_STEP,
      v: ground.iceTab.slice(),
    }),
  };
}
