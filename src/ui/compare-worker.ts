/// <reference lib="webworker" />
import { compareModels, type Control, type KnownPoint, type ModelReport } from "../geometry";

/** A comparison to compute: every model on the controls, each tested on the known points. */
export interface CompareRequest {
  readonly seq: number;
  readonly controls: readonly Control[];
  readonly known: readonly KnownPoint[];
}

export interface CompareReply {
  readonly seq: number;
  readonly reports: readonly ModelReport[];
}

/**
 * Every model refitted, and each again without each control: tens to hundreds of milliseconds,
 * so off the page's thread, where it cannot hold up a frame.
 */
self.onmessage = (e: MessageEvent<CompareRequest>) => {
  const { seq, controls, known } = e.data;
  const reply: CompareReply = { seq, reports: compareModels(controls, known) };
  self.postMessage(reply);
};
