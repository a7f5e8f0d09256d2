/** The full fit as the worker runs it, and its reply as plain data. */
import { fitModel, givenOptions, type ModelDiagnostics } from "../../geometry";
import { deriveFrames, type Project } from "../../state";

/** The full fit's diagnostics (leave-one-out included; choicesOf reads its choices), or its refusal. */
export type FitReply =
  { readonly ok: true; readonly diagnostics: ModelDiagnostics } | { readonly ok: false; readonly message: string };

/** The full fit of a project (its model with every refit it makes), as plain data. */
export function fullFit(project: Project): FitReply {
  try {
    const { controls } = deriveFrames(project);
    const d = fitModel(project.model, controls, givenOptions(project)).diagnostics;
    // Plain data (the details are frozen objects, arrays and numbers), so it clones to the page.
    return {
      ok: true,
      diagnostics: {
        ...d,
        warnings: [...d.warnings],
        ...(d.notes ? { notes: [...d.notes] } : {}),
      },
    };
  } catch (err) {
    return { ok: false, message: err instanceof Error ? err.message : String(err) };
  }
}
