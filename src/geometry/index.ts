/**
 * The geometry's public face: what the other folders, the scripts and the benchmarks use. Pure
 * functions and immutable fitted transforms; no DOM, no Leaflet. Tests import the rest by path.
 */
export {
  FitError,
  type Control,
  type Diagnostics,
  type FitOptions,
  type Interpolation,
  type MapPoint,
  type StripPoint,
  type Transform,
} from "./types";
export {
  MODELS,
  COMPARISON_METHODS,
  ON_DEMAND_MODELS,
  DEFAULT_MODEL,
  fitModel,
  loadModels,
  loadsOnDemand,
  modelsLoaded,
  type FitFunction,
  type ModelDiagnostics,
  type ModelTransform,
} from "./models";
export { fitLing1978 } from "./ling1978";
export { fitSimilarity2 } from "./similarity2";
export {
  fitFlightpath,
  loadInverse,
  LOO_MAX_CONTROLS,
  type FlightpathOptions,
  type FlightpathDetails,
  type FlightpathDiagnostics,
} from "./flightpath";
export { envelope, samplePath, type Envelope } from "./envelope";
export { compareModels, type ModelReport, type ErrorSummary, type KnownPoint } from "./compare-models";
export { MAX_MAGNITUDE, MIN_SPREAD, magnitudeError, scaleMagnitudeProblem } from "./magnitudes";
export { fixedContradicts, FIXED_CONTRADICTS, FIXED_FLOOR } from "./fixed-caution";
export { CRAB_MAX_DEGREES, crabProblem, crabUnused, givenOptions, givenOver, type Given } from "./given";
export { SCALE_MISMATCH, sig, toSpan, withSd, zeroResiduals, type Caution, type CautionKind } from "./cautions";
export { parseInstant, zoneOfInstant, formatInstant } from "./time";
export { fitErrors, interpolatedErrors, leaveOneOutNodes, rangeErrorPerUnit, type ErrorNode } from "./position-error";
