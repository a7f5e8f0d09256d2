/** The arc path's own frame: the refinement runs where the map's heading, position and scale are gone. */
import type { ArcFit } from "./arc-refine";
import type { ArcData } from "./arc-setup";

/**
 * A similarity of the map and an affine change of S that carry a strip to a standard one: map
 * origin at the controls' centroid, x axis along the path's chord, the path's length as unit;
 * S from 0 to 1 over the knots, t in the same unit as S. Rotating, moving or scaling a case (map
 * and S, t together) changes only the frame, so the refinement sees the same numbers to the
 * rounding of this change, and every choice it makes (the roughness weight, steps taken or refused,
 * when to stop) comes out the same. In map coordinates it did not: θᵀKθ rounded with |θ| (the
 * heading) and the residuals with the offset (docs/equivariance.md).
 */
export interface ArcFrame {
  /** S at the first knot, and the knots' S span (strip units per frame unit). */
  readonly s0: number;
  readonly sUnit: number;
  /** The map origin, the direction of the frame's x axis (cos, sin), map units per frame unit. */
  readonly ox: number;
  readonly oy: number;
  readonly cos: number;
  readonly sin: number;
  readonly mUnit: number;
  /** The chord's direction (radians), to add back to headings. */
  readonly angle: number;
}

/**
 * The chord counts as a direction only above this fraction of the path's length; below it (a
 * closed loop) the first knot interval gives the axis.
 */
const MIN_CHORD = 1e-3;

/** The frame of a path through knot values px, py at knots, with controls X, Y. */
export function arcFrame(
  knots: Float64Array,
  px: Float64Array,
  py: Float64Array,
  X: Float64Array,
  Y: Float64Array,
): ArcFrame {
  const m = knots.length,
    n = X.length;
  let ox = 0,
    oy = 0;
  for (let i = 0; i < n; i++) {
    ox += X[i]!;
    oy += Y[i]!;
  }
  ox /= n;
  oy /= n;
  let length = 0;
  for (let j = 1; j < m; j++) length += Math.hypot(px[j]! - px[j - 1]!, py[j]! - py[j - 1]!);
  let dx = px[m - 1]! - px[0]!,
    dy = py[m - 1]! - py[0]!;
  if (!(Math.hypot(dx, dy) > MIN_CHORD * length)) {
    dx = px[1]! - px[0]!;
    dy = py[1]! - py[0]!;
  }
  const angle = Math.atan2(dy, dx);
  // A path that stands still on the map keeps the map's unit (there is nothing to scale by).
  const mUnit = length > 0 ? length : 1;
  return {
    s0: knots[0]!,
    sUnit: knots[m - 1]! - knots[0]!,
    ox,
    oy,
    cos: Math.cos(angle),
    sin: Math.sin(angle),
    mUnit,
    angle,
  };
}

/** Strip S in the frame. */
export const frameS = (f: ArcFrame, S: number) => (S - f.s0) / f.sUnit;

/** A map point in the frame. */
export function frameXY(f: ArcFrame, X: number, Y: number): [number, number] {
  const x = X - f.ox,
    y = Y - f.oy;
  return [(f.cos * x + f.sin * y) / f.mUnit, (-f.sin * x + f.cos * y) / f.mUnit];
}

/** The controls in the frame. */
export function frameData(f: ArcFrame, d: ArcData): ArcData {
  const n = d.S.length;
  const X = new Float64Array(n),
    Y = new Float64Array(n);
  for (let i = 0; i < n; i++) [X[i], Y[i]] = frameXY(f, d.X[i]!, d.Y[i]!);
  return {
    S: d.S.map((S) => frameS(f, S)),
    t: d.t.map((t) => t / f.sUnit),
    X,
    Y,
  };
}

/** A beam length per unit t (κ, or a linear crab's slope per unit σ) in the frame, and back. */
export const frameBeam = (f: ArcFrame, v: number) => (v * f.sUnit) / f.mUnit;
export const mapBeam = (f: ArcFrame, v: number) => (v * f.mUnit) / f.sUnit;

/**
 * A fit made in the frame, in map terms: knots in S, the cubics' coefficients rotated, scaled
 * (coefficient j by mUnit / sUnit^j) and moved, κ, slope, λ and the rss in map units, headings
 * turned back. logDet stays the frame's (it serves the roughness choice, made in the frame).
 */
export function mapFit<F extends ArcFit>(f: ArcFrame, fit: F): F {
  const cx = new Float64Array(fit.cx.length),
    cy = new Float64Array(fit.cy.length);
  for (let k = 0; k < fit.cx.length; k++) {
    const power = k % 4,
      unit = f.mUnit / f.sUnit ** power;
    const x = fit.cx[k]!,
      y = fit.cy[k]!;
    cx[k] = unit * (f.cos * x - f.sin * y) + (power === 0 ? f.ox : 0);
    cy[k] = unit * (f.sin * x + f.cos * y) + (power === 0 ? f.oy : 0);
  }
  const [p0x, p0y] = fit.P0;
  return {
    ...fit,
    knots: fit.knots.map((s) => f.s0 + s * f.sUnit),
    cx,
    cy,
    kappa: mapBeam(f, fit.kappa),
    slope: mapBeam(f, fit.slope),
    rss: fit.rss * f.mUnit ** 2,
    alongRss: fit.alongRss * f.mUnit ** 2,
    theta: fit.theta.map((th) => th + f.angle),
    wind: fit.wind && {
      crabAt: fit.wind.crabAt,
      wx: f.cos * fit.wind.wx - f.sin * fit.wind.wy,
      wy: f.sin * fit.wind.wx + f.cos * fit.wind.wy,
    },
    P0: [f.ox + f.mUnit * (f.cos * p0x - f.sin * p0y), f.oy + f.mUnit * (f.sin * p0x + f.cos * p0y)],
    lambda: mapBeam(f, fit.lambda),
  };
}
