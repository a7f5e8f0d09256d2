/** The geometry's public face: pure functions and immutable fitted transforms. No DOM, no Leaflet. */
export * from "./types";
export * from "./constants";
export { prepareControls, segmentIndex } from "./controls";
export { nodeSlopes } from "./tangents";
export { fitLing1978, type Ling1978Options, type Ling1978Segment } from "./ling1978";
export { fitSimilarity2 } from "./similarity2";
export { MODELS, DEFAULT_MODEL, fitModel, type FitFunction } from "./models";
export {
  envelope,
  samplePath,
  distanceToPolyline,
  PATH_SAMPLES_PER_SEGMENT,
  type Envelope,
  type EnvelopeCircle,
} from "./envelope";
export { crossTrackScale, type MatchedLength, type ScaleEstimate } from "./scale";
export {
  fitFlightpath,
  type FlightpathOptions,
  type FlightpathControlFit,
  ESTIMATE_T_SPREAD,
  LOO_MAX_CONTROLS,
  ARC_LOO_ADVANTAGE,
} from "./flightpath";
export * from "./compare";
export { compareModels, type ModelReport, type ErrorSummary, type KnownPoint } from "./compare-models";
