/// <reference lib="webworker" />
import { loadProjections } from "../crs";
import { fitModel, type Diagnostics } from "../geometry";
import { deriveFrames, type Project } from "../state";

/** A full fit to make: the project as it stands, by its sequence number. */
export interface FitRequest {
  readonly seq: number;
  readonly project: Project;
}

/** The full fit's diagnostics (leave-one-out included; choicesOf reads its choices), or its refusal. */
export type FitReply =
  | { readonly seq: number; readonly ok: true; readonly diagnostics: Diagnostics }
  | { readonly seq: number; readonly ok: false; readonly message: string };

/**
 * The full flightpath fit, with every leave-one-out refit and the smoothing chosen by
 * cross-validation and restricted likelihood: tens to hundreds of milliseconds, so here, where
 * it cannot hold up a frame. The page refits with the choices it returns in a millisecond.
 */
self.onmessage = async (e: MessageEvent<FitRequest>) => {
  const { seq, project } = e.data;
  let reply: FitReply;
  try {
    if (project.map.kind === "geographic") await loadProjections();
    const { controls } = deriveFrames(project);
    const fit = fitModel(project.model, controls, project.k !== undefined ? { k: project.k } : {});
    const d = fit.diagnostics;
    reply = { seq, ok: true, diagnostics: { model: d.model, k: d.k, condition: d.condition, warnings: [...d.warnings], details: d.details } };
  } catch (err) {
    reply = { seq, ok: false, message: err instanceof Error ? err.message : String(err) };
  }
  try {
    self.postMessage(reply);
  } catch {
    // Details that do not clone (they should all be plain data): send them as JSON would.
    self.postMessage(reply.ok ? { ...reply, diagnostics: { ...reply.diagnostics, details: JSON.parse(JSON.stringify(reply.diagnostics.details)) as Diagnostics["details"] } } : reply);
  }
};
