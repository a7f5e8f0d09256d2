/** The arc refinement's state and its evaluation: residuals and Jacobian at the current parameters. */
import type { ArcData, ArcSetup, ArcStart } from "./arc-setup";

/**
 * A refinement in progress: its parameters, which of them are free, and the buffers each
 * evaluation fills (the residuals r, their Jacobian J with np columns: θ at the m knots, P0, λ,
 * then κ, c, the linear crab's slope, a steady wind's two components and the film's drift where free).
 */
export interface Refinement {
  readonly data: ArcData;
  readonly start: ArcStart;
  readonly setup: ArcSetup;
  readonly m: number;
  readonly n: number;
  readonly nb: number;
  readonly np: number;
  readonly freeK: number;
  readonly freeC: number;
  readonly freeL: number;
  /** 2 where a steady wind sets the crab (then freeC is 0), else 0. */
  readonly freeW: number;
  /** 1 where the film scale drifts (ArcStart's drift), else 0. */
  readonly freeD: number;
  /** Each control's σ for the linear crab (0 without one). */
  readonly sig: Float64Array;
  theta: Float64Array;
  P0x: number;
  P0y: number;
  lambda: number;
  kappa: number;
  crab: number;
  slope: number;
  /** The steady wind (a fraction of the airspeed), where freeW. */
  wx: number;
  wy: number;
  /** The film's drift e: the ground per unit S is λ (1 + e σ) (0 where not freeD). */
  drift: number;
  /** Cumulative ∫(cos θ, sin θ) at the bounds, and its θ-Jacobian (m per coordinate). */
  readonly cumX: Float64Array;
  readonly cumY: Float64Array;
  readonly dcx: Float64Array;
  readonly dcy: Float64Array;
  /** Cumulative ∫ σ (cos θ, sin θ) at the bounds, the drift's derivative (where freeD). */
  readonly cumSX: Float64Array;
  readonly cumSY: Float64Array;
  readonly r: Float64Array;
  readonly J: Float64Array;
  /** One control's ∫ to its S and that integral's θ-Jacobian (scratch). */
  readonly ix: Float64Array;
  readonly iy: Float64Array;
  Ix: number;
  Iy: number;
  /** That control's ∫ σ (cos θ, sin θ) (where freeD). */
  Isx: number;
  Isy: number;
  /** θ at that control's S (set with Ix, Iy). */
  thS: number;
  /** One quadrature row's sums (scratch, see addNodes). */
  qx: number;
  qy: number;
  qsx: number;
  qsy: number;
  rss: number;
  cost: number;
  damping: number;
  iterations: number;
  condition: number;
  logDet: number;
}

export function newRefinement(data: ArcData, start: ArcStart, setup: ArcSetup): Refinement {
  const m = setup.knots.length,
    n = data.S.length,
    nb = setup.bounds.length;
  const freeK = start.freeKappa ? 1 : 0,
    freeC = start.freeCrab ? 1 : 0;
  const lin = start.linear,
    freeL = lin ? 1 : 0,
    freeW = start.wind ? 2 : 0,
    freeD = start.drift !== undefined ? 1 : 0;
  const np = m + 3 + freeK + (freeW ? 0 : freeC) + freeL + freeW + freeD;
  return {
    data,
    start,
    setup,
    m,
    n,
    nb,
    np,
    freeK,
    freeC: freeW ? 0 : freeC,
    freeL,
    freeW,
    freeD,
    sig: Float64Array.from(data.S, (S) => (lin ? (S - lin.ref) / setup.half : 0)),
    theta: Float64Array.from(start.theta),
    P0x: start.P0[0],
    P0y: start.P0[1],
    lambda: start.lambda,
    kappa: start.kappa,
    crab: start.crab,
    slope: lin?.slope ?? 0,
    wx: start.wind?.wx ?? 0,
    wy: start.wind?.wy ?? 0,
    drift: start.drift ?? 0,
    cumX: new Float64Array(nb),
    cumY: new Float64Array(nb),
    dcx: new Float64Array(nb * m),
    dcy: new Float64Array(nb * m),
    cumSX: new Float64Array(freeD ? nb : 0),
    cumSY: new Float64Array(freeD ? nb : 0),
    r: new Float64Array(2 * n),
    J: new Float64Array(2 * n * np),
    ix: new Float64Array(m),
    iy: new Float64Array(m),
    Ix: 0,
    Iy: 0,
    Isx: 0,
    Isy: 0,
    thS: 0,
    qx: 0,
    qy: 0,
    qsx: 0,
    qsy: 0,
    rss: NaN,
    cost: NaN,
    damping: 1e-6,
    iterations: 0,
    condition: 1,
    logDet: NaN,
  };
}

/** θ at a point whose basis values are B[o..o+m). */
export function thetaAt(st: Refinement, B: Float64Array, o: number): number {
  let v = 0;
  for (let r = 0; r < st.m; r++) v += B[o + r]! * st.theta[r]!;
  return v;
}

/**
 * The cumulative integrals at the bounds from the first knot (and, with jac, their θ-Jacobian), by
 * the quadrature: forward from it, and back over the run-out before it, so that P0 stays the
 * path's point at the first knot.
 */
export function integrate(st: Refinement, jac: boolean): void {
  const { m, nb, cumX, cumY, dcx, dcy, cumSX, cumSY, freeD } = st,
    { nodeB, nodeW, nodeSig, first } = st.setup;
  for (let k = first; k < nb - 1; k++) {
    if (jac) {
      dcx.copyWithin((k + 1) * m, k * m, (k + 1) * m);
      dcy.copyWithin((k + 1) * m, k * m, (k + 1) * m);
    }
    addNodes(st, nodeB, nodeW, nodeSig, k, 0, 0, jac, dcx, dcy, (k + 1) * m);
    cumX[k + 1] = cumX[k]! + st.qx;
    cumY[k + 1] = cumY[k]! + st.qy;
    if (freeD) {
      cumSX[k + 1] = cumSX[k]! + st.qsx;
      cumSY[k + 1] = cumSY[k]! + st.qsy;
    }
  }
  for (let k = first - 1; k >= 0; k--) {
    if (jac) {
      dcx.fill(0, k * m, (k + 1) * m);
      dcy.fill(0, k * m, (k + 1) * m);
    }
    addNodes(st, nodeB, nodeW, nodeSig, k, 0, 0, jac, dcx, dcy, k * m);
    for (let q = 0; jac && q < m; q++) {
      dcx[k * m + q] = dcx[(k + 1) * m + q]! - dcx[k * m + q]!;
      dcy[k * m + q] = dcy[(k + 1) * m + q]! - dcy[k * m + q]!;
    }
    cumX[k] = cumX[k + 1]! - st.qx;
    cumY[k] = cumY[k + 1]! - st.qy;
    if (freeD) {
      cumSX[k] = cumSX[k + 1]! - st.qsx;
      cumSY[k] = cumSY[k + 1]! - st.qsy;
    }
  }
}

/**
 * The three Gauss nodes of quadrature row `row` (basis B, weights W, σ Sig): their ∫ (1 + e σ)
 * (cos θ, sin θ) added to (x0, y0) into st.qx, st.qy, and with jac their θ-derivatives added to
 * dx, dy from d; where the film drifts, their ∫ σ (cos θ, sin θ) into st.qsx, st.qsy.
 */
function addNodes(
  st: Refinement,
  B: Float64Array,
  W: Float64Array,
  Sig: Float64Array,
  row: number,
  x0: number,
  y0: number,
  jac: boolean,
  dx: Float64Array,
  dy: Float64Array,
  d: number,
): void {
  const { m, freeD, drift } = st;
  let sx = x0,
    sy = y0,
    ssx = 0,
    ssy = 0;
  for (let g = 0; g < 3; g++) {
    const o = (3 * row + g) * m,
      th = thetaAt(st, B, o),
      sig = Sig[3 * row + g]!,
      w0 = W[3 * row + g]!,
      w = freeD ? w0 * (1 + drift * sig) : w0;
    const cs = Math.cos(th),
      sn = Math.sin(th);
    sx += w * cs;
    sy += w * sn;
    if (freeD) {
      ssx += w0 * sig * cs;
      ssy += w0 * sig * sn;
    }
    for (let r = 0; jac && r < m; r++) {
      dx[d + r]! -= w * sn * B[o + r]!;
      dy[d + r]! += w * cs * B[o + r]!;
    }
  }
  st.qx = sx;
  st.qy = sy;
  st.qsx = ssx;
  st.qsy = ssy;
}

/** ∫ to control i into st.Ix, st.Iy (θ there into st.thS) and its θ-Jacobian into st.ix, st.iy: whole sub-steps, its own partial step, then straight beyond the ends. */
function integralTo(st: Refinement, i: number): void {
  const { m, ix, iy, freeD } = st,
    { bounds, ctlStep, partB, partW, partSig, ctlB, mid, half } = st.setup;
  const S = st.data.S[i]!,
    k = ctlStep[i]!;
  for (let q = 0; q < m; q++) {
    ix[q] = st.dcx[k * m + q]!;
    iy[q] = st.dcy[k * m + q]!;
  }
  addNodes(st, partB, partW, partSig, i, st.cumX[k]!, st.cumY[k]!, true, ix, iy, 0);
  let Ix = st.qx,
    Iy = st.qy,
    Isx = freeD ? st.cumSX[k]! + st.qsx : 0,
    Isy = freeD ? st.cumSY[k]! + st.qsy : 0;
  const thS = (st.thS = thetaAt(st, ctlB, i * m));
  // Past the run-outs the path runs straight.
  const K0 = bounds[0]!,
    K1 = bounds[bounds.length - 1]!;
  const beyond = S > K1 ? S - K1 : S < K0 ? S - K0 : 0;
  if (beyond !== 0) {
    const cs = Math.cos(thS),
      sn = Math.sin(thS);
    // The straight run at the end's speed: with the film's drift, its σ held there (as the output's, pathCubics).
    const sigInt = freeD ? (beyond * ((S > K1 ? K1 : K0) - mid)) / half : 0,
      run = beyond + st.drift * sigInt;
    Ix += run * cs;
    Iy += run * sn;
    if (freeD) {
      Isx += sigInt * cs;
      Isy += sigInt * sn;
    }
    for (let q = 0; q < m; q++) {
      ix[q]! -= run * sn * ctlB[i * m + q]!;
      iy[q]! += run * cs * ctlB[i * m + q]!;
    }
  }
  st.Ix = Ix;
  st.Iy = Iy;
  st.Isx = Isx;
  st.Isy = Isy;
}

/** A cosine of the crab this small is a beam along the track: the wind's derivatives are held finite there. */
const MIN_COS_CRAB = 1e-12;

/**
 * The crab at track heading θ (st.crab, or a steady wind's asin(w · n(θ))), into beam: the crab,
 * dψ/dθ of the beam's angle ψ = θ - c, and dψ/dwx, dψ/dwy (0 without a wind).
 */
export function crabAt(st: Refinement, th: number, beam: Float64Array): void {
  if (!st.freeW) {
    beam[0] = st.crab;
    beam[1] = 1;
    beam[2] = 0;
    beam[3] = 0;
    return;
  }
  const cs = Math.cos(th),
    sn = Math.sin(th);
  const sc = Math.min(1, Math.max(-1, -st.wx * sn + st.wy * cs));
  const cc = Math.max(Math.sqrt(1 - sc * sc), MIN_COS_CRAB);
  beam[0] = Math.asin(sc);
  beam[1] = 1 + (st.wx * cs + st.wy * sn) / cc;
  beam[2] = sn / cc;
  beam[3] = -cs / cc;
}

/** Control i's two rows of the Jacobian, from its integral (st.Ix, st.ix ...) and beam terms (crabAt's). */
function jacobianRows(st: Refinement, i: number, thS: number, nx: number, ny: number, beam: Float64Array): void {
  const { m, np, J, ix, iy, lambda, kappa } = st,
    ctlB = st.setup.ctlB;
  const ti = st.data.t[i]!,
    ls = st.slope * st.sig[i]! * ti,
    tcx = Math.cos(thS),
    tcy = Math.sin(thS);
  const rx = 2 * i * np,
    ry = (2 * i + 1) * np;
  // The beam κ t n(ψ) moves with θ through ψ = θ - c(θ).
  const kt = kappa * ti * beam[1]!;
  for (let q = 0; q < m; q++) {
    // d n(psi) / d psi = (-cos psi, -sin psi) = (-ny, nx).
    J[rx + q] = lambda * ix[q]! - (kt * ny + ls * tcy) * ctlB[i * m + q]!;
    J[ry + q] = lambda * iy[q]! + (kt * nx + ls * tcx) * ctlB[i * m + q]!;
  }
  J[rx + m] = 1;
  J[ry + m] = 0;
  J[rx + m + 1] = 0;
  J[ry + m + 1] = 1;
  J[rx + m + 2] = st.Ix;
  J[ry + m + 2] = st.Iy;
  let col = m + 3;
  if (st.freeK) {
    J[rx + col] = ti * nx;
    J[ry + col] = ti * ny;
    col++;
  }
  if (st.freeC) {
    J[rx + col] = kappa * ti * ny;
    J[ry + col] = -kappa * ti * nx;
    col++;
  }
  if (st.freeL) {
    J[rx + col] = st.sig[i]! * ti * tcx;
    J[ry + col] = st.sig[i]! * ti * tcy;
    col++;
  }
  if (st.freeW) {
    for (let w = 0; w < 2; w++) {
      const d = kappa * ti * beam[2 + w]!;
      J[rx + col + w] = -d * ny;
      J[ry + col + w] = d * nx;
    }
    col += 2;
  }
  if (st.freeD) {
    J[rx + col] = lambda * st.Isx;
    J[ry + col] = lambda * st.Isy;
  }
}

/** Residuals (and, with jac, the Jacobian) at the current parameters; returns the RSS. */
export function evaluate(st: Refinement, jac: boolean): number {
  integrate(st, jac);
  const { data, r } = st;
  const beam = new Float64Array(4);
  let rss = 0;
  for (let i = 0; i < st.n; i++) {
    integralTo(st, i);
    const thS = st.thS;
    crabAt(st, thS, beam);
    const psi = thS - beam[0]!,
      ti = data.t[i]!;
    const nx = -Math.sin(psi),
      ny = Math.cos(psi);
    // The linear crab's term, slope σ t τ(θ), and its derivative in θ, slope σ t n(θ).
    const ls = st.slope * st.sig[i]! * ti,
      tcx = Math.cos(thS),
      tcy = Math.sin(thS);
    r[2 * i] = st.P0x + st.lambda * st.Ix + st.kappa * ti * nx + ls * tcx - data.X[i]!;
    r[2 * i + 1] = st.P0y + st.lambda * st.Iy + st.kappa * ti * ny + ls * tcy - data.Y[i]!;
    rss += r[2 * i]! ** 2 + r[2 * i + 1]! ** 2;
    if (jac) jacobianRows(st, i, thS, nx, ny, beam);
  }
  return rss;
}
