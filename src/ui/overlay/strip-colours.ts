/**
 * Which strips the map draws and in what colour, pure (no DOM): a fixed colour-blind-safe palette
 * by strip id (moving or deleting a strip recolours no other), the strips a person hid left out,
 * the current strip drawn last (on top).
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

/** The palette, then the extra colours: what stripColours hands out, in this order. */
export const STRIP_COLOURS: readonly string[] = [...STRIP_PALETTE, ...STRIP_EXTRA];

const N = STRIP_COLOURS.length;

/** The number an id ends in (S3: 3), else a lone letter's place in the alphabet (A: 1), else undefined. */
function ordinal(id: string): number | undefined {
  const digits = /\d{1,9}$/.exec(id)?.[0];
  if (digits !== undefined) return Number(digits);
  return /^[A-Za-z]$/.test(id) ? id.toUpperCase().charCodeAt(0) - 64 : undefined;
}

/**
 * The place in STRIP_COLOURS an id asks for, and its rank (of two asking for one place, the lower
 * rank has it): an id with an ordinal n (S<n>, the ids new strips get; the two-pass sample's A and B)
 * the nth colour, ranked n; any other id a place by a hash of it (FNV-1a), ranked after those.
 */
function asked(id: string): { at: number; rank: number } {
  const n = ordinal(id);
  if (n !== undefined) return { at: (((n - 1) % N) + N) % N, rank: n };
  let h = 0x811c9dc5;
  for (let i = 0; i < id.length; i++) h = Math.imul(h ^ id.charCodeAt(i), 0x01000193) >>> 0;
  return { at: h % N, rank: Infinity };
}

/**
 * Each strip's colour, for its id among `ids` (unique), whatever their order: the one its id asks
 * for, unless a lower-ranked id (ties: the first by code unit) asks for it too; then the next one
 * free of those the ids have. The project's order never enters: moving a strip recolours none, nor
 * does deleting one where no two ids asked alike; the ids are in the project file, so the colours
 * come back with it. S1, S2, ... take the palette in order; past 32 strips the colours repeat.
 */
export function stripColours(ids: readonly string[]): string[] {
  const wants = ids.map((id, i) => ({ id, i, ...asked(id) }));
  wants.sort((a, b) => a.rank - b.rank || (a.id < b.id ? -1 : a.id > b.id ? 1 : 0));
  const out = new Array<string>(ids.length),
    taken = new Set<number>(),
    displaced: typeof wants = [];
  // Every place asked for goes to its first asker first, so one displaced moves no other asker.
  for (const w of wants) {
    if (taken.has(w.at)) displaced.push(w);
    else {
      taken.add(w.at);
      out[w.i] = STRIP_COLOURS[w.at]!;
    }
  }
  for (const w of displaced) {
    let at = w.at;
    while (taken.has(at) && taken.size < N) at = (at + 1) % N;
    taken.add(at);
    out[w.i] = STRIP_COLOURS[at]!;
  }
  return out;
}

/** One strip as the map draws it. */
export interface StripDrawn {
  readonly id: string;
  /** Its place in the project's order. */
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
  const colours = stripColours(ids);
  const drawn = ids.map((id, index) => ({ id, index, colour: colours[index]!, current: index === current }));
  const visible = drawn.filter((s) => !hidden.has(s.id));
  return [...visible.filter((s) => !s.current), ...visible.filter((s) => s.current)];
}

/** The hidden strips among `ids` (a strip deleted or renamed away is forgotten), in the project's order. */
export const hiddenAmong = (ids: readonly string[], hidden: ReadonlySet<string>): string[] =>
  ids.filter((id) => hidden.has(id));
