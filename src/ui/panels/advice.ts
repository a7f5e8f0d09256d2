/** What to do about a fit's caution, with the page's own controls (the geometry's sentence says what is wrong). */
import { zeroResiduals, type Caution, type ModelDiagnostics } from "../../geometry";

const ADD_OFF_LINE = "add controls with Control pair (P) far off the flight line, on both sides of it";
const MEASURE_K = "or measure k with Measure k (K): two points across track on the strip, then the same two on the map";
const GIVE_CRAB = `or give the crab from the flight's log in "crab from the log" under the strip`;
/** The crab's sign in words, with a log's example: the crab field's and its advice's. */
export const CRAB_SIGN = "+ when the track runs left of the heading: a log's drift 4° to starboard is -4";

/** The page's advice for a caution: which tool, field or row to use. */
export function adviceFor(c: Caution): string {
  switch (c.kind) {
    case "not-constrained":
      return c.given?.includes("crab")
        ? `On this page: ${ADD_OFF_LINE}; ${MEASURE_K}. The crab is held as given in "crab from the log" (${CRAB_SIGN}).`
        : `On this page: ${ADD_OFF_LINE}; ${MEASURE_K}; ${GIVE_CRAB}.`;
    case "loose-crab":
      return `On this page: ${ADD_OFF_LINE} and spread along the strip; ${GIVE_CRAB}.`;
    case "loose-k":
      return `On this page: ${ADD_OFF_LINE}; ${MEASURE_K}.`;
    case "far-leave-one-out":
      return `On this page: click ${c.id ?? "the control"}'s row in the controls table to centre both panes on it and drag it where it belongs, or untick its "enabled" box to see the fit without it.`;
    case "fixed-contradicts": {
      const what = c.given ?? ["k"];
      return `On this page: ${[
        ...(what.includes("k") ? [`measure k again with Measure k (K), or choose "let the model estimate k"`] : []),
        ...(what.includes("crab")
          ? [`check the crab's sign and value in "crab from the log" (${CRAB_SIGN}), or empty it`]
          : []),
      ].join("; ")}.`;
    }
    case "mirrored":
      return `On this page: switch "mirrored film" under the strip (tick it, or untick it if it is ticked); Ctrl+Z takes it back.`;
    case "scale-mismatch":
      return `On this page: give the pixel sizes under the strip in the map's units per pixel (S and t are then in the map's units), ${MEASURE_K}.`;
    case "zero-residuals":
      return `On this page: each control's leave-one-out error is in the controls table (the default model's) and every model's under "Every model on these controls"; where there is none yet, add a control with Control pair (P).`;
  }
}

/**
 * The cautions of a fit for the page: those its details carry (flightpath, ling1978), and, for any
 * model, residuals zero by construction where it passes through every control (the controls table
 * shows them; the command line, which does not, leaves this one out).
 */
export function cautionsIn(d: ModelDiagnostics): readonly Caution[] {
  const own = d.model === "flightpath" || d.model === "ling1978" ? d.details.cautions : [];
  return d.interpolates ? [...own, zeroResiduals(d.interpolates)] : own;
}
