/** The default model, flightpath: a flight path P(S) with the beam square to the heading. */
export { fitFlightpath } from "./fit";
export { loadInverse } from "./map";
export { ESTIMATE_T_SPREAD } from "./offsets";
export { LOO_MAX_CONTROLS } from "./leave-one-out";
export { ARC_LOO_ADVANTAGE } from "./finish";
export type { FlightpathOptions, FlightpathControlFit, FlightpathDetails, FlightpathDiagnostics } from "./types";
