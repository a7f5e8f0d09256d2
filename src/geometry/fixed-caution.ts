/**
 * A k (or crab) given to the fit that the controls contradict. A fixed k is taken as it is: `--k
 * 100` on the Chukchi sample left the controls' own residuals at 260-1,900 km (0.01-0.1 km
 * with k estimated), and nothing said so. Here the same controls are fitted again with nothing
 * fixed, and the two residual RMS compared.
 */
import { CRAB_SD_BOUND_DEG, sig, withSd, type Caution } from "./cautions";
import type { FlightpathDetails, FlightpathOptions } from "./flightpath";
import { fitModel } from "./models";
import type { Control, Transform } from "./types";

/**
 * Residual RMS this many times the free fit's is a contradiction, not a measured k a little off:
 * on the Chukchi sample a k 10 % off raises it 5 times (0.09 to 0.45 km); k = 100 12,000 times.
 */
export const FIXED_CONTRADICTS = 10;
/** ... and only where it also exceeds this fraction of the controls' map extent: exact controls have residuals near 0, and any ratio to 0 is large. */
export const FIXED_FLOOR = 0.01;

/** The residual distances of the enabled controls under a fit. */
function residuals(fit: Transform, on: readonly Control[]): number[] {
  return on.map((c) => {
    const q = fit.toMap(c.S, c.t);
    return Math.hypot(q.X - c.X, q.Y - c.Y);
  });
}

/** A given crab this many of the free fit's standard deviations from the crab the controls show (and CRAB_SD_BOUND_DEG or more) contradicts them. */
export const CRAB_CONTRADICTS_SD = 4;

/**
 * The caution when the free fit (flightpath with nothing given, leave-one-out included, so its crab
 * has a standard deviation) estimated the crab and `crab` (radians) lies far from it: a log's drift
 * angle typed with its sign turned (the fit's crab is + to the left, a log's drift angle + to
 * starboard), or another strip's. The residual test below misses it: on the Chukchi sample the
 * controls show 3.62° ± 0.31°, and given -3° the spline path bends through every control (residuals
 * under 0.001 km).
 */
function crabAgainst(crab: number, free: Transform): Caution | undefined {
  const d = free.diagnostics;
  if (d.model !== "flightpath") return undefined;
  const est = (d.details as FlightpathDetails).crab;
  const given = (crab * 180) / Math.PI,
    off = Math.abs(given - est.degrees);
  if (est.source !== "estimated" || !(off >= Math.max(CRAB_SD_BOUND_DEG, CRAB_CONTRADICTS_SD * est.sdDegrees)))
    return undefined;
  return {
    kind: "fixed-contradicts",
    text:
      `a crab of ${sig(given, 3)}°, as given, contradicts the controls, which show ${withSd(est.degrees, est.sdDegrees, "°")} ` +
      `when it is left to flightpath (${sig(off, 2)}° apart, ${sig(off / est.sdDegrees, 2)} standard deviations): ` +
      `check the value given and its sign (+ when the track runs left of the heading; a log's drift angle to starboard is -), or leave it to the model`,
  };
}

const rms = (v: readonly number[]) => Math.sqrt(v.reduce((s, x) => s + x * x, 0) / v.length);

/**
 * A caution when `fit` (of `model` on `controls` with `options`) was given k or a crab and the
 * controls contradict it: a crab far from the one they show (crabAgainst), or their residual RMS
 * FIXED_CONTRADICTS times that of the fit given neither and above FIXED_FLOOR of the controls'
 * extent; undefined otherwise (nothing fixed, or a free fit refused).
 */
export function fixedContradicts(
  model: string,
  controls: readonly Control[],
  options: FlightpathOptions,
  fit: Transform,
): Caution | undefined {
  const { k, crab, ...rest } = options;
  if (k === undefined && crab === undefined) return undefined;
  let free: Transform;
  // The free fit's residuals are what is compared, and with a crab given its crab's standard
  // deviation too (crabAgainst): only then are its leave-one-out refits needed.
  const freeOptions: FlightpathOptions = crab === undefined ? { ...rest, skipLeaveOneOut: true } : rest;
  try {
    free = fitModel(model, controls, freeOptions);
  } catch {
    return undefined;
  }
  const crabOff = crab === undefined ? undefined : crabAgainst(crab, free);
  if (crabOff) return crabOff;
  const on = controls.filter((c) => c.enabled !== false);
  if (on.length === 0) return undefined;
  const fixedRes = residuals(fit, on),
    freeRms = rms(residuals(free, on)),
    fixedRms = rms(fixedRes);
  const span = (key: "X" | "Y") => Math.max(...on.map((c) => c[key])) - Math.min(...on.map((c) => c[key]));
  const extent = Math.max(span("X"), span("Y"));
  if (!(fixedRms > FIXED_CONTRADICTS * freeRms && fixedRms > FIXED_FLOOR * extent)) return undefined;
  const given = [
    ...(k !== undefined ? [`k = ${sig(k, 4)}`] : []),
    ...(crab !== undefined ? [`a crab of ${sig((crab * 180) / Math.PI, 3)}°`] : []),
  ].join(" and ");
  const ratio = freeRms > 0 ? `${sig(fixedRms / freeRms)} times` : "far above";
  return {
    kind: "fixed-contradicts",
    text:
      `${given}, as given, contradicts the controls: with it their residuals are ${sig(Math.min(...fixedRes))}-${sig(Math.max(...fixedRes))} map units (RMS ${sig(fixedRms)}), ` +
      `${ratio} the RMS of ${sig(freeRms)} that ${model} gets when it is given neither (k = ${sig(free.diagnostics.k, 4)}); ` +
      `warned above ${FIXED_CONTRADICTS} times that and ${100 * FIXED_FLOOR}% of the controls' extent, which a k measured a few percent off stays below: check the value given, or leave it to the model`,
  };
}
