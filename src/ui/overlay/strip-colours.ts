/**
 * Which strips the map draws and in what colour, pure (no DOM): a fixed colour-blind-safe palette
 * by strip order, the strips a person hid left out, the current strip drawn last (on top).
 */

/**
 * Okabe & Ito's palette (Color Universal Design, 2008), told apart with any common colour vision
 * deficiency: blue and vermillion first (the two-pass sample's pair), the yellow, faint on a light
 * map, last but one. Strips past these take STRIP_EXTRA's (the legend names each).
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

/**
 * Past the palette, 24 more, each the candidate (36 hues 10 degrees apart at 35, 50 and 65 %
 * lightness, 70 % saturation) farthest in CIELAB from every colour before it: distinct, though not
 * told apart with every colour vision deficiency as the palette's are. A 33rd strip repeats the
 * first's. tests/ui/overlay/strip-colours.test.ts makes the list again from its rule.
 */
export const STRIP_EXTRA: readonly string[] = [
  ...["#2626d9", "#26d926", "#d926bb", "#981b30", "#6e981b", "#1b3098", "#67e4e4", "#e49167"],
  ...["#a667e4", "#67e47c", "#d92680", "#9dd926", "#98831b", "#d92626", "#9d26d9", "#677ce4"],
  ...["#98441b", "#1b9898", "#e4677c", "#981b83", "#e4bb67", "#1b9830", "#6e1b98", "#26d99d"],
];

const ALL = [...STRIP_PALETTE, ...STRIP_EXTRA];

/** The colour of the strip at `index` in the project's order. */
export const stripColour = (index: number): string => ALL[Math.max(0, Math.floor(index)) % ALL.length]!;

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
