/** The full fit as the worker runs it, and its reply as plain data. */
import { fitModel, fixedContradicts, givenOptions, type Caution, type ModelDiagnostics } from "../../geometry";
import { deriveFrames, type Project } from "../../state";

/** The full fit's diagnostics (leave-one-out included; choicesOf reads its choices), or its refusal. */
export type FitReply =
  { readonly ok: true; readonly diagnostics: ModelDiagnostics } | { readonly ok: false; readonly message: string };

/**
 * The diagnostics with a caution of the page's added: to the warnings, and to the details' own
 * cautions where the model has them (flightpath, ling1978), so the panel gives its advice.
 */
function withCaution(d: ModelDiagnostics, c: Caution | undefined): ModelDiagnostics {
  if (!c) return d;
  const warnings = [...d.warnings, c.text];
  // Two returns, one a model: each spread keeps its own details' type.
  if (d.model === "flightpath")
    return { ...d, warnings, details: { ...d.details, cautions: [...d.details.cautions, c] } };
  if (d.model === "ling1978")
    return { ...d, warnings, details: { ...d.details, cautions: [...d.details.cautions, c] } };
  return { ...d, warnings };
}

/**
 * The full fit of a project (its model with every refit it makes), as plain data; with the
 * command line's caution when the k or crab the strip gives contradicts its controls (a crab
 * typed with the log's opposite sign, a k measured in the wrong unit).
 */
export function fullFit(project: Project): FitReply {
  try {
    const { controls } = deriveFrames(project);
    const options = givenOptions(project);
    const fit = fitModel(project.model, controls, options);
    const d = withCaution(fit.diagnostics, fixedContradicts(project.model, controls, options, fit));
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
