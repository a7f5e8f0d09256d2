/**
 * Which strips the map draws and in what colour, pure (no DOM): a fixed colour-blind-safe palette
 * by strip order, the strips a person hid left out, the current strip drawn last (on top).
 */

/**
 * Okabe & Ito's palette (Color Universal Design, 2008), told apart with any common colour vision
 * deficiency: blue and vermillion first (the two-pass sample's pair), the yellow, faint on a light
 * map, last but one. Strips past these take stripColour's further hues (the legend names each).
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
 * The colour of the strip at `index` in the project's order: the palette's, then (a ninth strip on)
 * each the candidate colour farthest, in CIELAB, from every colour before it: distinct, though not
 * told apart with every colour vision deficiency as the palette's are.
 */
export function stripColour(index: number): string {
  const i = Math.max(0, Math.floor(index));
  while (extra.length <= i) extra.push(farthest(extra.map(labOf)));
  return extra[i]!;
}

/** The colours handed out so far, the palette's first. */
const extra: string[] = [...STRIP_PALETTE];

/** The candidates past the palette: hues 10 degrees apart at three lightnesses, one saturation. */
const CANDIDATES: readonly string[] = Array.from({ length: 108 }, (_, k) =>
  hslHex(((k % 36) * 10) / 360, 0.7, [0.35, 0.5, 0.65][Math.floor(k / 36)]!),
);

/** The candidate whose least CIE76 distance to `taken` is the largest (the first such). */
function farthest(taken: readonly (readonly number[])[]): string {
  let best = CANDIDATES[0]!,
    bestDistance = -1;
  for (const c of CANDIDATES) {
    const lab = labOf(c);
    const d = Math.min(...taken.map((t) => Math.hypot(lab[0]! - t[0]!, lab[1]! - t[1]!, lab[2]! - t[2]!)));
    if (d > bestDistance) {
      bestDistance = d;
      best = c;
    }
  }
  return best;
}

/** An HSL colour (each 0-1) as #rrggbb. */
function hslHex(h: number, s: number, l: number): string {
  const a = s * Math.min(l, 1 - l);
  const channel = (n: number) => {
    const k = (n + h * 12) % 12;
    const v = l - a * Math.max(-1, Math.min(k - 3, 9 - k, 1));
    return Math.round(255 * v)
      .toString(16)
      .padStart(2, "0");
  };
  return `#${channel(0)}${channel(8)}${channel(4)}`;
}

/** #rrggbb in CIELAB (D65). */
function labOf(hex: string): number[] {
  const lin = [1, 3, 5].map((k) => {
    const v = parseInt(hex.slice(k, k + 2), 16) / 255;
    return v <= 0.04045 ? v / 12.92 : ((v + 0.055) / 1.055) ** 2.4;
  });
  const [r, g, b] = lin as [number, number, number];
  const xyz = [
    (0.4124 * r + 0.3576 * g + 0.1805 * b) / 0.95047,
    0.2126 * r + 0.7152 * g + 0.0722 * b,
    (0.0193 * r + 0.1192 * g + 0.9505 * b) / 1.08883,
  ].map((v) => (v > 216 / 24389 ? Math.cbrt(v) : (24389 / 27 / 116) * v + 16 / 116));
  const [x, y, z] = xyz as [number, number, number];
  return [116 * y - 16, 500 * (x - y), 200 * (y - z)];
}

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
