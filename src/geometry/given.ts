/**
 * What a person may give the fit instead of its estimate: k (measured across track) and the crab
 * angle (from the flight's log). Controls on the flight line cannot show the crab: in a crosswind a
 * target at range t lies about t tan(crab) along track from where they put it (docs/accuracy.md,
 * "Controls on the line with picking noise"), and the log's drift angle is then the only source.
 */
import { WIND_MAX } from "./flightpath/arc";
import { scaleMagnitudeProblem } from "./magnitudes";
import type { FitOptions } from "./types";

/** The largest crab taken (degrees): a wind of WIND_MAX of the airspeed, square to the track, the bound the fit puts on a wind it estimates. */
export const CRAB_MAX_DEGREES = (Math.asin(WIND_MAX) * 180) / Math.PI;

/** Why a crab angle (degrees) cannot be taken, or undefined: a sentence to follow its name. */
export function crabProblem(degrees: number): string | undefined {
  if (!Number.isFinite(degrees)) return "should be a finite number of degrees";
  if (Math.abs(degrees) > CRAB_MAX_DEGREES + 1e-9)
    return `${degrees}° is beyond ±${Math.round(CRAB_MAX_DEGREES)}°: a crab that large needs a wind over half the airspeed`;
  return undefined;
}

/** What a strip fixes of its fit: k, and the crab in degrees (track minus heading, + when the track runs left of the heading). */
export interface Given {
  readonly k?: number | undefined;
  readonly crabDegrees?: number | undefined;
}

/** `over`'s k and crab where it gives them, else `base`'s: the command line's flags over the project's own. */
export function givenOver(base: Given, over: Given): Given {
  const k = over.k ?? base.k,
    crabDegrees = over.crabDegrees ?? base.crabDegrees;
  return { ...(k !== undefined ? { k } : {}), ...(crabDegrees !== undefined ? { crabDegrees } : {}) };
}

/** A strip's given k and crab as the fit's options (the crab in radians); {} when it gives neither. */
export function givenOptions(g: Given): FitOptions {
  return {
    ...(g.k !== undefined ? { k: g.k } : {}),
    ...(g.crabDegrees !== undefined ? { crab: (g.crabDegrees * Math.PI) / 180 } : {}),
  };
}

/** The models with a crab: the others leave a crab given be. */
const HAS_CRAB = new Set(["flightpath"]);

/** A note when a crab is given to a model without one (it is not used), else undefined. */
export function crabUnused(model: string, options: FitOptions): string | undefined {
  if (options.crab === undefined || HAS_CRAB.has(model)) return undefined;
  return `${model} has no crab angle: the crab given (${Math.round(((options.crab * 180) / Math.PI) * 1000) / 1000}°) is not used; only flightpath takes one`;
}

/** Why the fit's options cannot be taken (k's magnitude, the crab's size), or undefined. */
export function givenProblem(options: FitOptions): string | undefined {
  const kWhy = options.k === undefined ? undefined : scaleMagnitudeProblem(options.k);
  if (kWhy) return `k = ${kWhy}`;
  const crabWhy = options.crab === undefined ? undefined : crabProblem((options.crab * 180) / Math.PI);
  if (crabWhy) return `the crab ${crabWhy}`;
  return undefined;
}
