/** The panes' grids: a "nice" step for a span, and the lines at its whole multiples. Pure (no Leaflet). */

/** A "nice" grid step (1, 2 or 5 times a power of ten) for a span, about `lines` lines across. */
export function gridStep(span: number, lines = 8): number {
  const raw = span / lines;
  const p = 10 ** Math.floor(Math.log10(raw));
  const m = raw / p;
  return (m < 1.5 ? 1 : m < 3.5 ? 2 : m < 7.5 ? 5 : 10) * p;
}

/**
 * The grid lines over [a, b] every `step`: whole multiples of it, each its own product (a sum
 * of steps gathers round-off, and a line at 0 read -5.55112e-17).
 */
export function gridLines(a: number, b: number, step: number): number[] {
  const out: number[] = [];
  // Within round-off of a multiple counts as on it: -0.3 / 0.1 is -2.9999999999999996.
  for (let i = Math.ceil(a / step - 1e-9); i * step <= b + 1e-9 * step; i++) out.push(i * step + 0);
  return out;
}
