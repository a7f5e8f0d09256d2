import type { Vec } from "./flight";
import { floorIndex } from "./roots";
import type { EdgeTable } from "./scene";

/**
 * The pack ice's drift: a steady field along the fast-ice edge with shear across it (km and
 * seconds, as the flight). The ice runs along a shear line: the fast-ice edge smoothed over
 * SMOOTH_HALF_KM either side (a floe far out does not follow each bump of the edge) and moved
 * seaward until all of the edge lies on or behind it. Ice at distance d seaward of that line
 * moves along it, offset by d, at speed q(d) = speed (1 - exp(-d / shear)); behind it (all the
 * fast ice and land, and the pack ice caught against the edge's bumps) nothing moves. So d is
 * kept along every path, a floe never nears the coast, and the field is exact in closed form: the
 * line is a polyline and a path is that polyline moved d seaward, walked by arc length q(d) dt. A
 * floe also turns at half the shear's vorticity, -q'(d) / 2 (rad/s), as a rigid floe in a shear
 * flow does (its centre's path is the truth; the turn only shapes the image).
 */

/** The field's two numbers. */
export interface DriftSpec {
  /** Speed far from the edge (km/day); + the way the edge table runs (the flight's way), - against it. */
  readonly speedKmPerDay: number;
  /** Distance seaward of the shear line over which the speed rises to 1 - 1/e of it (km). */
  readonly shearKm: number;
}

/** A floe's centre and its turn since the reference time. */
export interface Pose extends Vec {
  readonly angle: number;
}

/** The field over a scene's fast-ice edge. Immutable. */
export interface Drift {
  readonly spec: DriftSpec;
  /** Distance seaward of the fast-ice edge across the chord (km): <= 0 on the fast ice and land. */
  offEdge(X: number, Y: number): number;
  /** Distance seaward of the shear line across the chord (km): <= offEdge, and <= 0 where nothing moves. */
  offLine(X: number, Y: number): number;
  /** How far seaward of the smoothed edge the shear line lies (km): the edge's largest bump beyond it. */
  readonly lineOffset: number;
  /** Signed speed along the shear line at distance d seaward of it (km/s). */
  speedAt(d: number): number;
  /** The ice's velocity at a point (km/s). */
  velocityAt(X: number, Y: number): Vec;
  /** A floe's turn rate at a point (rad/s, + counterclockwise). */
  spinAt(X: number, Y: number): number;
  /** Where the ice at (X, Y) is `dt` seconds later (dt of either sign), and how far a floe there has turned. */
  move(X: number, Y: number, dt: number): Pose;
}

const SECONDS_PER_DAY = 86_400;
/**
 * Half-width (km) of the triangular window that smooths the edge into the shear line: wider than
 * the edge's 1.9 and 7.3 km wiggles, narrower than the coast's 27 km swing and the track's turns.
 */
const SMOOTH_HALF_KM = 6;

/** A polyline over the chord, v at each node, with cumulative arc length at its nodes. */
interface Line extends EdgeTable {
  readonly n: number;
  /** Left normal of the chord: (-ey, ex). */
  readonly nx: number;
  readonly ny: number;
  /** Arc length (km) from node 0 to node j. */
  readonly arc: Float64Array;
}

function lineOf(t: EdgeTable, v: Float64Array): Line {
  const n = v.length,
    arc = new Float64Array(n);
  for (let j = 1; j < n; j++) arc[j] = arc[j - 1]! + Math.hypot(t.step, v[j]! - v[j - 1]!);
  return { ...t, v, n, nx: -t.ey, ny: t.ex, arc };
}

/** The edge smoothed by a triangular window (shrunk to fit at the table's ends), and moved seaward over all of it. */
function shearLine(t: EdgeTable): { v: Float64Array; offset: number } {
  const n = t.v.length,
    h = Math.round(SMOOTH_HALF_KM / t.step),
    v = new Float64Array(n);
  for (let j = 0; j < n; j++) {
    const w = Math.min(h, j, n - 1 - j);
    let sum = 0,
      weight = 0;
    for (let k = -w; k <= w; k++) {
      const a = w + 1 - Math.abs(k);
      sum += a * t.v[j + k]!;
      weight += a;
    }
    v[j] = sum / weight;
  }
  let offset = 0;
  for (let j = 0; j < n; j++) offset = Math.max(offset, t.v[j]! - v[j]!);
  for (let j = 0; j < n; j++) v[j] = v[j]! + offset;
  return { v, offset };
}

/** The point's place along a line: its node interval j, the fraction, and d seaward of the line. */
function locate(e: Line, X: number, Y: number) {
  const dx = X - e.origin.X,
    dy = Y - e.origin.Y;
  const u = dx * e.ex + dy * e.ey,
    v = dx * e.nx + dy * e.ny;
  const x = (u - e.u0) / e.step;
  if (!(x >= 0 && x <= e.n - 1))
    throw new RangeError(`(${X}, ${Y}) lies beyond the fast-ice edge's table (u = ${u} km, from ${e.u0})`);
  const j = Math.min(Math.floor(x), e.n - 2),
    f = x - j;
  return { j, f, d: v - (e.v[j]! + f * (e.v[j + 1]! - e.v[j]!)) };
}

const speed = (s: DriftSpec, d: number) =>
  d > 0 ? (s.speedKmPerDay / SECONDS_PER_DAY) * -Math.expm1(-d / s.shearKm) : 0;
/** -q'(d) / 2: for d > 0 the shear's half vorticity; nothing turns where nothing moves. */
const spin = (s: DriftSpec, d: number) =>
  d > 0 ? -0.5 * (s.speedKmPerDay / SECONDS_PER_DAY / s.shearKm) * Math.exp(-d / s.shearKm) : 0;

/** The point at arc length s along the line moved d seaward. */
function pointAt(e: Line, s: number, d: number): Vec {
  if (!(s >= 0 && s <= e.arc[e.n - 1]!))
    throw new RangeError(`the drift runs beyond the fast-ice edge's table (arc ${s} km of ${e.arc[e.n - 1]})`);
  const j = Math.min(floorIndex(e.arc, s, e.n), e.n - 2),
    f = (s - e.arc[j]!) / (e.arc[j + 1]! - e.arc[j]!);
  const u = e.u0 + (j + f) * e.step,
    v = e.v[j]! + f * (e.v[j + 1]! - e.v[j]!) + d;
  return { X: e.origin.X + u * e.ex + v * e.nx, Y: e.origin.Y + u * e.ey + v * e.ny };
}

function move(e: Line, s: DriftSpec, X: number, Y: number, dt: number): Pose {
  const { j, f, d } = locate(e, X, Y);
  if (!(d > 0)) return { X, Y, angle: 0 };
  const at = e.arc[j]! + f * (e.arc[j + 1]! - e.arc[j]!);
  return { ...pointAt(e, at + speed(s, d) * dt, d), angle: spin(s, d) * dt };
}

function velocityAt(e: Line, s: DriftSpec, X: number, Y: number): Vec {
  const { j, d } = locate(e, X, Y),
    q = speed(s, d);
  if (q === 0) return { X: 0, Y: 0 };
  const dv = e.v[j + 1]! - e.v[j]!,
    len = e.arc[j + 1]! - e.arc[j]!;
  // The segment's direction: step along the chord, dv across it.
  return {
    X: (q * (e.step * e.ex + dv * e.nx)) / len,
    Y: (q * (e.step * e.ey + dv * e.ny)) / len,
  };
}

/**
 * The drift over a scene's fast-ice edge (`scene.iceEdge()`).
 *
 * @example
 * const drift = driftField(scene.iceEdge(), { speedKmPerDay: 9, shearKm: 4 });
 * drift.move(floe.X, floe.Y, 86_400); // where the floe is a day later, and its turn
 */
export function driftField(table: EdgeTable, spec: DriftSpec): Drift {
  if (!Number.isFinite(spec.speedKmPerDay) || !(spec.shearKm > 0))
    throw new RangeError(`a drift needs a finite speed and shear > 0, got ${spec.speedKmPerDay} and ${spec.shearKm}`);
  if (!(table.v.length >= 2 && table.step > 0))
    throw new RangeError(`an edge table needs 2 nodes and step > 0, got ${table.v.length} and ${table.step}`);
  const edge = lineOf(table, table.v.slice()),
    shear = shearLine(table),
    line = lineOf(table, shear.v);
  return {
    spec,
    offEdge: (X, Y) => locate(edge, X, Y).d,
    offLine: (X, Y) => locate(line, X, Y).d,
    lineOffset: shear.offset,
    speedAt: (d) => speed(spec, d),
    velocityAt: (X, Y) => velocityAt(line, spec, X, Y),
    spinAt: (X, Y) => spin(spec, locate(line, X, Y).d),
    move: (X, Y, dt) => move(line, spec, X, Y, dt),
  };
}
