/**
 * system.ts's linear step in the spline's cardinal basis (the path's knot values as unknowns),
 * with dense normal equations: O(m³). The reference the banded solver is tested against.
 */
import { segmentIndex } from "../controls";
import { cholesky } from "../spd";
import { roughnessMatrix, splineAt, splineSecondDerivatives } from "../spline";
import type { HatBlocks, Solution, SystemRows } from "./system";

/** The path at control i is Σ_j W[i m + j] p_j; the roughness pᵀ K p. */
export interface DenseSystem extends SystemRows {
  readonly kind: "dense";
  /** solveDense, carried by the system so that the default fit's code does not hold it (the first load). */
  readonly solve: (sys: DenseSystem, mu: number) => Solution | undefined;
  /** Cardinal basis weights, n x m row-major. */
  readonly W: Float64Array;
  readonly K: Float64Array;
}

/** The normal equations without the penalty (G = AᵀA) and their right side. */
function assemble(sys: DenseSystem) {
  const { m, q, W, t, X, Y, dx, dy, fx, fy } = sys;
  const n = t.length,
    d = 2 * m + q;
  const N = new Float64Array(d * d),
    rhs = new Float64Array(d);
  for (let i = 0; i < n; i++) {
    const ti = t[i]!,
      row = i * m;
    const yx = X[i]! - ti * fx[i]!,
      yy = Y[i]! - ti * fy[i]!;
    for (let r = 0; r < m; r++) {
      const wr = W[row + r]!;
      if (wr === 0) continue;
      for (let c = 0; c < m; c++) {
        const v = wr * W[row + c]!;
        N[r * d + c]! += v;
        N[(m + r) * d + m + c]! += v;
      }
      rhs[r]! += wr * yx;
      rhs[m + r]! += wr * yy;
    }
    for (let a = 0; a < q; a++) {
      const ax = ti * dx[a * n + i]!,
        ay = ti * dy[a * n + i]!,
        ca = 2 * m + a;
      for (let r = 0; r < m; r++) {
        const wr = W[row + r]!;
        N[r * d + ca]! += wr * ax;
        N[ca * d + r]! += wr * ax;
        N[(m + r) * d + ca]! += wr * ay;
        N[ca * d + m + r]! += wr * ay;
      }
      rhs[ca]! += ax * yx + ay * yy;
      for (let b = 0; b < q; b++) N[ca * d + 2 * m + b]! += ax * ti * dx[b * n + i]! + ay * ti * dy[b * n + i]!;
    }
  }
  return { N, rhs };
}

/** Control i's design rows a_x, a_y (length 2m + q each). */
function rowsOf(sys: DenseSystem, i: number, ax: Float64Array, ay: Float64Array): void {
  const { m, q, W, t, dx, dy } = sys,
    n = t.length;
  ax.fill(0);
  ay.fill(0);
  for (let r = 0; r < m; r++) {
    ax[r] = W[i * m + r]!;
    ay[m + r] = W[i * m + r]!;
  }
  for (let k = 0; k < q; k++) {
    ax[2 * m + k] = t[i]! * dx[k * n + i]!;
    ay[2 * m + k] = t[i]! * dy[k * n + i]!;
  }
}

/** Build and solve the dense normal equations; undefined when they are singular. */
export function solveDense(sys: DenseSystem, mu: number): Solution | undefined {
  const { m, q, K } = sys;
  const d = 2 * m + q;
  const { N, rhs } = assemble(sys);
  for (let r = 0; r < m; r++) {
    for (let c = 0; c < m; c++) {
      const v = mu * K[r * m + c]!;
      N[r * d + c]! += v;
      N[(m + r) * d + m + c]! += v;
    }
  }
  const factor = cholesky(N, d);
  if (!factor) return undefined;
  const u = factor.solve(rhs);
  const { rx, ry, rss } = residualsOf(sys, u);
  let inv: Float64Array | undefined;
  const inverse = () => (inv ??= factor.inverse());
  const betaCovariance = () => {
    const M = inverse(),
      out = new Float64Array(q * q);
    for (let k = 0; k < q; k++) for (let l = 0; l < q; l++) out[k * q + l] = M[(2 * m + k) * d + 2 * m + l]!;
    return out;
  };
  let blocks: HatBlocks | undefined;
  const hat = (): HatBlocks => (blocks ??= denseHat(sys, inverse()));
  const edf = () => {
    // tr(N⁻¹ G), G = AᵀA the data part of N.
    const G = assemble(sys).N,
      M = inverse();
    let tr = 0;
    for (let r = 0; r < d; r++) for (let c = 0; c < d; c++) tr += M[r * d + c]! * G[c * d + r]!;
    return tr;
  };
  const hatColumns = (i: number) => denseHatColumns(sys, inverse(), i);
  return {
    u,
    rx,
    ry,
    rss,
    condition: factor.condition,
    betaCovariance,
    hat,
    hatColumns,
    edf,
    logDet: factor.logDet,
    roughness: pathRoughness(K, u, m),
  };
}

/** The residuals (fitted minus given) at the controls for the solution u, and their sum of squares. */
function residualsOf(sys: DenseSystem, u: Float64Array): { rx: Float64Array; ry: Float64Array; rss: number } {
  const { m, q, W, t, X, Y, dx, dy, fx, fy } = sys;
  const n = t.length;
  const rx = new Float64Array(n),
    ry = new Float64Array(n);
  let rss = 0;
  for (let i = 0; i < n; i++) {
    let vx = t[i]! * fx[i]!,
      vy = t[i]! * fy[i]!;
    for (let a = 0; a < q; a++) {
      vx += u[2 * m + a]! * t[i]! * dx[a * n + i]!;
      vy += u[2 * m + a]! * t[i]! * dy[a * n + i]!;
    }
    for (let r = 0; r < m; r++) {
      vx += W[i * m + r]! * u[r]!;
      vy += W[i * m + r]! * u[m + r]!;
    }
    rx[i] = vx - X[i]!;
    ry[i] = vy - Y[i]!;
    rss += rx[i]! ** 2 + ry[i]! ** 2;
  }
  return { rx, ry, rss };
}

/** The hat matrix's diagonal blocks at each control and the crab terms' rows (Solution.hat), from N⁻¹ = M. */
function denseHat(sys: DenseSystem, M: Float64Array): HatBlocks {
  const { m, q } = sys;
  const n = sys.t.length,
    d = 2 * m + q;
  const hxx = new Float64Array(n),
    hxy = new Float64Array(n),
    hyy = new Float64Array(n),
    beta = new Float64Array(2 * q * n);
  const ax = new Float64Array(d),
    ay = new Float64Array(d),
    nx = new Float64Array(d),
    ny = new Float64Array(d);
  for (let i = 0; i < n; i++) {
    rowsOf(sys, i, ax, ay);
    multiplyPair(M, d, ax, ay, nx, ny);
    let xx = 0,
      xy = 0,
      yy = 0;
    for (let r = 0; r < d; r++) {
      xx += ax[r]! * nx[r]!;
      xy += ax[r]! * ny[r]!;
      yy += ay[r]! * ny[r]!;
    }
    hxx[i] = xx;
    hxy[i] = xy;
    hyy[i] = yy;
    for (let k = 0; k < q; k++) {
      beta[2 * q * i + k] = nx[2 * m + k]!;
      beta[2 * q * i + q + k] = ny[2 * m + k]!;
    }
  }
  return { hxx, hxy, hyy, beta };
}

/** M (d x d, row-major) times ax and times ay, into outX and outY. */
function multiplyPair(
  M: Float64Array,
  d: number,
  ax: Float64Array,
  ay: Float64Array,
  outX: Float64Array,
  outY: Float64Array,
): void {
  for (let r = 0; r < d; r++) {
    let sx = 0,
      sy = 0;
    for (let c = 0; c < d; c++) {
      sx += M[r * d + c]! * ax[c]!;
      sy += M[r * d + c]! * ay[c]!;
    }
    outX[r] = sx;
    outY[r] = sy;
  }
}

/** The hat matrix's columns of control i's x and y rows (Solution.hatColumns), from N⁻¹ = M. */
function denseHatColumns(sys: DenseSystem, M: Float64Array, i: number): Float64Array {
  const n = sys.t.length,
    d = 2 * sys.m + sys.q;
  const out = new Float64Array(4 * n);
  const ax = new Float64Array(d),
    ay = new Float64Array(d),
    bx = new Float64Array(d),
    by = new Float64Array(d);
  rowsOf(sys, i, ax, ay);
  const vx = new Float64Array(d),
    vy = new Float64Array(d);
  multiplyPair(M, d, ax, ay, vx, vy);
  for (let j = 0; j < n; j++) {
    rowsOf(sys, j, bx, by);
    let xx = 0,
      yx = 0,
      xy = 0,
      yy = 0;
    for (let r = 0; r < d; r++) {
      xx += bx[r]! * vx[r]!;
      yx += by[r]! * vx[r]!;
      xy += bx[r]! * vy[r]!;
      yy += by[r]! * vy[r]!;
    }
    out.set([xx, yx, xy, yy], 4 * j);
  }
  return out;
}

/** pxᵀ K px + pyᵀ K py: the path's roughness at knot values u (px then py). */
function pathRoughness(K: Float64Array, u: Float64Array, m: number): number {
  let sum = 0;
  for (let r = 0; r < m; r++)
    for (let c = 0; c < m; c++) sum += K[r * m + c]! * (u[r]! * u[c]! + u[m + r]! * u[m + c]!);
  return sum;
}

/**
 * The dense reference system: the n x m cardinal basis of the spline on knots xs at each control.
 * A fit takes it as its solver (FlightpathOptions.solver: denseSystem) in the tests and the bench.
 */
export function denseSystem(rows: SystemRows, xs: Float64Array, s: Float64Array): DenseSystem {
  const m = xs.length,
    n = s.length;
  const W = new Float64Array(n * m),
    e = new Float64Array(m),
    out = new Float64Array(2);
  for (let j = 0; j < m; j++) {
    e.fill(0);
    e[j] = 1;
    const g = splineSecondDerivatives(xs, e);
    for (let i = 0; i < n; i++) {
      splineAt(xs, e, g, segmentIndex(xs, s[i]!), s[i]!, out, 0);
      W[i * m + j] = out[0]!;
    }
  }
  return { ...rows, kind: "dense", W, K: roughnessMatrix(xs), solve: solveDense };
}
