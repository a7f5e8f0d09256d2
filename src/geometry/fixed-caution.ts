/**
 * A k (or crab) given to the fit that the controls contradict. A fixed k is taken as it is: `--k
 * 100` on the Chukchi sample left the controls' own residuals at 260-1,900 km (0.01-0.1 km
 * with k estimated), and nothing said so. Here the same controls are fitted again with nothing
 * fixed, and the two residual RMS compared.
 */
import { sig, withSd, type Caution } from "./cautions";
import type { FlightpathOptions } from "./flightpath";
import { fitModel, type ModelTransform } from "./models";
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

/**
 * A given crab this far (degrees) from the crab the controls show contradicts them: a log's drift
 * angle is read to a degree or so, and 2 apart is a log misread, its sign turned, or another strip's.
 */
export const CRAB_CONTRADICTS_DEG = 2;
/** ... and this many of the free fit's standard deviations, where its controls scatter (exact ones give none). */
export const CRAB_CONTRADICTS_SD = 4;

/** What a free fit says of the crab: whether the controls show it, and where they put it. */
function shownCrab(free: ModelTransform): { degrees: number; sdDegrees: number } | undefined {
  const d = free.diagnostics;
  if (d.model !== "flightpath" || d.details.crab.source !== "estimated") return undefined;
  return d.details.crab;
}

/**
 * The caution when the controls show the crab (the free fit estimated it) and `crab` (radians) lies
 * far from it. The residual test below misses it: the spline path can bend through every control
 * with the crab's sign turned (docs/cautions.md).
 */
function crabAgainst(crab: number, shown: { degrees: number; sdDegrees: number }): Caution | undefined {
  const given = (crab * 180) / Math.PI,
    off = Math.abs(given - shown.degrees),
    sd = Number.isFinite(shown.sdDegrees) ? shown.sdDegrees : 0;
  if (!(off >= Math.max(CRAB_CONTRADICTS_DEG, CRAB_CONTRADICTS_SD * sd))) return undefined;
  const apart = sd > 0 ? `${sig(off, 2)}° apart, ${sig(off / sd, 2)} standard deviations` : `${sig(off, 2)}° apart`;
  return {
    kind: "fixed-contradicts",
    given: ["crab"],
    text:
      `a crab of ${sig(given, 3)}°, as given, contradicts the controls, which show ${sd > 0 ? withSd(shown.degrees, sd, "°") : `${sig(shown.degrees, 3)}°`} ` +
      `when it is left to flightpath (${apart}): ` +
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
  let free: ModelTransform;
  // The free fit's residuals and crab are what is compared: its leave-one-out refits are not needed.
  const freeOptions: FlightpathOptions = { ...rest, skipLeaveOneOut: true };
  try {
    free = fitModel(model, controls, freeOptions);
  } catch {
    return undefined;
  }
  const shown = crab === undefined ? undefined : shownCrab(free);
  const crabOff = crab !== undefined && shown ? crabAgainst(crab, shown) : undefined;
  if (crabOff) return crabOff;
  const on = controls.filter((c) => c.enabled !== false);
  if (on.length === 0) return undefined;
  const fixedRes = residuals(fit, on),
    freeRms = rms(residuals(free, on)),
    fixedRms = rms(fixedRes);
  const span = (key: "X" | "Y") => Math.max(...on.map((c) => c[key])) - Math.min(...on.map((c) => c[key]));
  const extent = Math.max(span("X"), span("Y"));
  if (!(fixedRms > FIXED_CONTRADICTS * freeRms && fixedRms > FIXED_FLOOR * extent)) return undefined;
  // A crab the controls show and agree with is not at fault: k is.
  const named: ("k" | "crab")[] = [
    ...(k !== undefined ? (["k"] as const) : []),
    ...(crab !== undefined && !(shown && k !== undefined) ? (["crab"] as const) : []),
  ];
  const given = named
    .map((g) => (g === "k" ? `k = ${sig(k!, 4)}` : `a crab of ${sig((crab! * 180) / Math.PI, 3)}°`))
    .join(" and ");
  const ratio = freeRms > 0 ? `${sig(fixedRms / freeRms)} times` : "far above";
  return {
    kind: "fixed-contradicts",
    given: named,
    text:
      `${given}, as given, contradicts the controls: with it their residuals are ${sig(Math.min(...fixedRes))}-${sig(Math.max(...fixedRes))} map units (RMS ${sig(fixedRms)}), ` +
      `${ratio} the RMS of ${sig(freeRms)} that ${model} gets when it is given neither (k = ${sig(free.diagnostics.k, 4)}); ` +
      `warned above ${FIXED_CONTRADICTS} times that and ${100 * FIXED_FLOOR}% of the controls' extent, which a k measured a few percent off stays below: check the value given, or leave it to the model`,
  };
}
