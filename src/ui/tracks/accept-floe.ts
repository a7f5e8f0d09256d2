/** Enter on a floe's prediction: the sighting it adds (a target with the floe id on the other strip, where the prediction is), or why none. */
import {
  addTargetOn,
  floeHolder,
  idsOf,
  nextId,
  onStrip,
  stripById,
  stripNameOf,
  stripPixelAt,
  StripProblem,
  targetTime,
  type Command,
  type Project,
  type Target,
} from "../../state";
import type { PredictedFloe } from "./floe-prediction";

/** New targets are T1, T2, ... (the first free on their strip), as the target tool names them. */
const TARGET_PREFIX = "T";
/** Pixels are said to this many decimals (a tenth of a pixel is below any pick). */
const PIXEL_DECIMALS = 1;

/** What Enter does: run `command` (one undoable step, `label`) and say `said`; or say `problem` and change nothing. */
export type Acceptance =
  { readonly command: Command; readonly label: string; readonly said: string } | { readonly problem: string };

/**
 * The sighting a prediction makes on `p`: a target carrying the floe id on strip `predicted.strip`
 * (current or not), at the image pixel the strip's fit's inverse gives for the predicted map
 * position. It takes its time from its S, or the prediction's time where the strip has none.
 * Refused, with the reason: no such strip, the floe on that strip already, a fit that cannot be
 * made, a position off the strip's image.
 */
export function acceptFloe(
  p: Project,
  predicted: Pick<PredictedFloe, "floe" | "strip" | "time" | "X" | "Y">,
): Acceptance {
  const { floe, strip: id, X, Y } = predicted;
  const at = `Floe ${floe} predicted on strip ${id} at X ${X.toFixed(3)}, Y ${Y.toFixed(3)}`;
  const strip = stripById(p, id);
  if (!strip) return { problem: `${at}, but the project has no strip ${id}: no sighting added.` };
  const name = stripNameOf(strip);
  const there = floeHolder(strip, floe);
  if (there) return { problem: `${at}: floe ${floe} is target ${there.id} on strip ${name} already; nothing added.` };
  let place: ReturnType<typeof stripPixelAt>;
  try {
    place = stripPixelAt(p, id, X, Y);
  } catch (e) {
    if (!(e instanceof StripProblem)) throw e;
    return { problem: `${at}, but it cannot be placed on the strip: ${e.message}; nothing added.` };
  }
  if (!place) return { problem: `${at}, but the project has no strip ${id}: no sighting added.` };
  const [col, row] = place.pixel;
  const image = strip.strip.image;
  if (!Number.isFinite(col) || !Number.isFinite(row))
    return { problem: `${at}, but strip ${name}'s fit places it nowhere on the strip; nothing added.` };
  if (image && (col < 0 || row < 0 || col > image.width || row > image.height))
    return {
      problem: `${at}: that is off strip ${name}'s image (col ${col.toFixed(PIXEL_DECIMALS)}, row ${row.toFixed(PIXEL_DECIMALS)}); nothing added.`,
    };
  const tid = nextId(idsOf(onStrip(p, id)!), TARGET_PREFIX);
  const bare: Target = { id: tid, floe, strip: [col, row] };
  // The strip's clock gives its time where it has one; else the time the prediction was made for.
  const target = targetTime(strip, bare, place.S) === undefined ? { ...bare, time: predicted.time } : bare;
  const where = `col ${col.toFixed(PIXEL_DECIMALS)}, row ${row.toFixed(PIXEL_DECIMALS)}`;
  return {
    command: addTargetOn(id, target),
    label: `add target ${tid} (floe ${floe}) on strip ${name}`,
    said:
      `Added target ${tid} on strip ${name}: floe ${floe} where its prediction is (${where})` +
      `${place.beyondControls ? ", beyond the strip's controls" : ""}; Ctrl+Z takes it back.`,
  };
}
