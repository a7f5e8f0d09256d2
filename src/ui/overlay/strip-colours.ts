/**
 * Which strips the map draws and in what colour, pure (no DOM): a fixed colour-blind-safe palette
 * by strip order, the strips a person hid left out, the current strip drawn last (on top).
 */

/**
 * Okabe & Ito's palette (Color Universal Design, 2008), told apart with any common colour vision
 * deficiency: blue and vermillion first (the two-pass sample's pair), the yellow, faint on a light
 * map, last but one. A project of more strips than this repeats them (the legend names each).
 */
export const STRIP_PALETTE: readonly string[] = [
  "#0072b2", // blue
  "#d55e00", // vermillion
  "#009e73", // bluish green
  "#cc79a7", // reddish purple
  "#e69f00", // orange
  "#56b4e9", // sky blue
  "#f0e442", // yellow
  "#000000", // black
];

/** The colour of the strip at `index` in the project's order. */
export const stripColour = (index: number): string =>
  STRIP_PALETTE[((index % STRIP_PALETTE.length) + STRIP_PALETTE.length) % STRIP_PALETTE.length]!;

/** One strip as the map draws it. */
export interface StripDrawn {
  readonly id: string;
  /** Its place in the project's order (its colour's). */
  readonly index: number;
  readonly colour: string;
  /** The strip the strip pane shows (drawn on top, marked). */
  readonly current: boolean;
}

/**
 * The strips drawn, in drawing order: the others in the project's order, then the current one
 * (last, on top), each strip a person hid left out. `ids` in the project's order.
 */
export function stripsDrawn(ids: readonly string[], current: number, hidden: ReadonlySet<string>): StripDrawn[] {
  const drawn = ids.map((id, index) => ({ id, index, colour: stripColour(index), current: index === current }));
  const visible = drawn.filter((s) => !hidden.has(s.id));
  return [...visible.filter((s) => !s.current), ...visible.filter((s) => s.current)];
}

/** The hidden strips among `ids` (a strip deleted or renamed away is forgotten), in the project's order. */
export const hiddenAmong = (ids: readonly string[], hidden: ReadonlySet<string>): string[] =>
  ids.filter((id) => hidden.has(id));
