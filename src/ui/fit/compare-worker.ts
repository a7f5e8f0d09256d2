/// <reference lib="webworker" />
import { compareModels, type Control, type FlightpathOptions, type KnownPoint } from "../../geometry";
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
serve(self, ({ controls, known, options }: CompareRequest) => compareModels(controls, known, undefined, options));
