/** The default model, flightpath: a flight path P(S) with the beam square to the heading. */
export { fitFlightpath, ESTIMATE_T_SPREAD } from "./fit";
export { LOO_MAX_CONTROLS, ARC_LOO_ADVANTAGE } from "./finish";
export type { FlightpathOptions, FlightpathControlFit } from "./types";
