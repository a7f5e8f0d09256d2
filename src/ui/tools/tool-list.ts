/** The tools, each with its key, its name on the toolbar and the hint said when it is chosen. */

/** The tools, each with its key. */
export const TOOLS = {
  select: {
    key: "v",
    name: "Select and move",
    hint: "Drag a control to move it; click one to select it (Shift adds); Delete removes the selection.",
  },
  line: {
    key: "l",
    name: "Flight line",
    hint: "Click the start of the apparent flight line on the strip, then a point further along it in the direction of flight.",
  },
  pair: {
    key: "p",
    name: "Control pair",
    hint: "Click a point on the strip, then the same point on the map (or the map first). Once a fit exists the counterpart is predicted; Enter puts it there.",
  },
  target: { key: "t", name: "Target", hint: "Click the strip to add a target; it is projected onto the map at once." },
  measure: {
    key: "k",
    name: "Measure k",
    hint: "Click both ends of a segment across track on the strip, then the same two points on the map: k is the map length over the strip length.",
  },
} as const;
export type ToolName = keyof typeof TOOLS;
