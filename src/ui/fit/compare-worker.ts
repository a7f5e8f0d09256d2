/// <reference lib="webworker" />
import type { Control, FlightpathOptions, KnownPoint } from "../../geometry";
import { compareAll } from "./compare-all";
import { serve } from "./latest-worker";

/** A comparison to compute: every model on the controls, each tested on the known points. */
export interface CompareRequest {
  readonly controls: readonly Control[];
  readonly known: readonly KnownPoint[];
  /** The project's k, and the full flightpath fit's choices (see compareModels). */
  readonly options: FlightpathOptions;
}

/**
 * Every model refitted, and each again without each control: tens to hundreds of milliseconds,
 * so off the page's thread, where it cannot hold up a frame.
 */
serve(self, (request: CompareRequest) => compareAll(request));
