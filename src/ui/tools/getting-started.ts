/** The five steps of getting started (the README's "Your own strip and map"), for the help dialog. */
import { el } from "../dom";

/** Each step: what it is, then what to do. */
const STEPS: readonly (readonly [string, string])[] = [
  ["Strip", "open the scan on the left pane: drop it there, or use “open strip image…” under it."],
  ["Flight line", "press L and click two points along the apparent flight line, in the direction of flight."],
  [
    "Map",
    "open a scanned map on the right pane and place it by its world file or two known points; or choose “geographic” under the map.",
  ],
  [
    "Controls",
    "press P and click the same feature on both panes, once per feature; after two or three pairs the next counterpart is predicted.",
  ],
  [
    "Targets",
    "press T and click each floe, ship or coast point on the strip: its map position is in the targets table. The Data menu exports them.",
  ],
];

/** The getting-started section: a line on projects, then the five steps. */
export function gettingStarted(): HTMLElement {
  return el(
    "section",
    { id: "getting-started", "aria-labelledby": "getting-started-title" },
    el("h2", { id: "getting-started-title" }, "Getting started"),
    el(
      "p",
      {},
      "Your own work goes in a project of your own: Projects, New project (a sample shows a finished one). Then:",
    ),
    el("ol", {}, ...STEPS.map(([what, how]) => el("li", {}, el("strong", {}, what), `: ${how}`))),
  );
}
