import type { Control, Diagnostics, FitOptions, Transform } from "../types";
import { FitError } from "../types";
import { TPS_ILL_CONDITIONED } from "./constants";
import { type Frame, frameOf } from "./frame";
import { centredMap, controlLabel, prepareCompare } from "./prepare";
import { fittedSmooth } from "./smooth-map";
import { solveChecked } from "./solve";

/** The details of a tps fit: how many controls it interpolates, and its strip frame. */
export interface TpsDetails {
  readonly controls: number;
  readonly frame: Frame;
}

/** What a tps fit says of itself. */
export type TpsDiagnostics = Diagnostics<"tps", TpsDetails>;

/** The fewest controls the spline takes: three, for its affine part. */
const TPS_MIN_CONTROLS = 3;

/** The TPS kernel r^2 log r^2 (0 at r = 0), from r^2; GDAL's choice, same spline as r^2 log r. */
const kernel = (r2: number) => (r2 > 0 ? r2 * Math.log(r2) : 0);

/**
 * The thin-plate spline with its affine part, as `gdaltransform -tps`: exact at every control,
 * smooth between them, X(S, t) = a0 + a1 s + a2 u + sum_i w_i phi(|(s, u) - (s_i, u_i)|) with
 * sum w_i = sum w_i s_i = sum w_i u_i = 0, on centred, isotropically scaled strip coordinates
 * (a similarity of the inputs changes neither the spline nor its interpolant). Needs three
 * controls not on one line, and no two at one strip point. Newton inverse. `k` is ignored.
 */
export function fitTps(controls: readonly Control[], _options: FitOptions = {}): Transform<TpsDiagnostics> {
  const method = "tps";
  const c = prepareCompare(method, controls, TPS_MIN_CONTROLS, "the affine part of the spline");
  const n = c.length;
  for (let j = 0; j < n; j++) {
    for (let i = 0; i < j; i++) {
      if (c.S[i] === c.S[j] && c.t[i] === c.t[j]) {
        throw new FitError(
          `${method}: ${controlLabel(c, j)} is at the same strip point as ${controlLabel(c, i)}: an interpolating spline cannot pass through both`,
          c.source[j],
        );
      }
    }
  }
  const f = frameOf(method, "strip", c.S, c.t);
  const inv = 1 / f.scale;
  const s = Float64Array.from(c.S, (v) => (v - f.cx) * inv),
    u = Float64Array.from(c.t, (v) => (v - f.cy) * inv);
  // [K P; P^T 0] [w; a] = [v; 0], P = [1 s u]: (n + 3) x (n + 3), symmetric.
  const N = n + 3;
  const A = new Float64Array(N * N),
    bx = new Float64Array(N),
    by = new Float64Array(N);
  // Interpolate X and Y about their mean, so that large map coordinates keep their digits.
  const { mx, my, dx: vx, dy: vy } = centredMap(c);
  for (let i = 0; i < n; i++) {
    for (let j = 0; j < n; j++) A[i * N + j] = kernel((s[i]! - s[j]!) ** 2 + (u[i]! - u[j]!) ** 2);
    const p = [1, s[i]!, u[i]!];
    for (let k = 0; k < 3; k++) {
      A[i * N + n + k] = p[k]!;
      A[(n + k) * N + i] = p[k]!;
    }
    bx[i] = vx[i]!;
    by[i] = vy[i]!;
  }
  const r = solveChecked(
    method,
    A,
    N,
    N,
    [bx, by],
    "the controls lie on one line in the strip, so the spline's affine part is undetermined",
    TPS_ILL_CONDITIONED,
  );
  const wx = r.x[0]!,
    wy = r.x[1]!;
  const forward = (S: number, t: number, w: Float64Array, jac: boolean) => {
    const x = (S - f.cx) * inv,
      y = (t - f.cy) * inv;
    let X = wx[n]! + wx[n + 1]! * x + wx[n + 2]! * y,
      Y = wy[n]! + wy[n + 1]! * x + wy[n + 2]! * y;
    let Xs = wx[n + 1]!,
      Xt = wx[n + 2]!,
      Ys = wy[n + 1]!,
      Yt = wy[n + 2]!;
    for (let i = 0; i < n; i++) {
      const dx = x - s[i]!,
        dy = y - u[i]!,
        r2 = dx * dx + dy * dy;
      if (r2 === 0) continue; // phi and its gradient vanish at the node
      const lg = Math.log(r2);
      const phi = r2 * lg;
      X += wx[i]! * phi;
      Y += wy[i]! * phi;
      if (jac) {
        const g = 2 * (lg + 1); // d phi / dx = 2 dx (log r^2 + 1)
        Xs += wx[i]! * g * dx;
        Xt += wx[i]! * g * dy;
        Ys += wy[i]! * g * dx;
        Yt += wy[i]! * g * dy;
      }
    }
    w[0] = mx + X;
    w[1] = my + Y;
    w[2] = Xs * inv;
    w[3] = Xt * inv;
    w[4] = Ys * inv;
    w[5] = Yt * inv;
  };
  // Exact at every control, however many; at its fewest (three) the spline is the affine through them.
  return fittedSmooth(method, forward, c, f, r, { controls: n }, n === TPS_MIN_CONTROLS ? "fewest" : "every");
}
