/**
 * Slope dy/dx at x[j] of the quadratic through (x[a], y[a]), (x[a+1], y[a+1]), (x[a+2], y[a+2])
 * (the derivative of the Lagrange form).
 */
function quadraticSlope(x: Float64Array, y: Float64Array, a: number, j: number): number {
  const x0 = x[a]!,
    x1 = x[a + 1]!,
    x2 = x[a + 2]!;
  const y0 = y[a]!,
    y1 = y[a + 1]!,
    y2 = y[a + 2]!;
  const xj = x[j]!;
  const l0 = (2 * xj - x1 - x2) / ((x0 - x1) * (x0 - x2));
  const l1 = (2 * xj - x0 - x2) / ((x1 - x0) * (x1 - x2));
  const l2 = (2 * xj - x0 - x1) / ((x2 - x0) * (x2 - x1));
  return y0 * l0 + y1 * l1 + y2 * l2;
}

/**
 * Tangent slopes at the control nodes, as the paper takes them: the quadratic y(x) through a node
 * and its two neighbours; an end node shares its neighbour's quadratic. With two nodes, the chord.
 * The caller guarantees x strictly increasing.
 */
export function nodeSlopes(x: Float64Array, y: Float64Array): Float64Array {
  const n = x.length;
  const m = new Float64Array(n);
  if (n === 2) {
    m[0] = m[1] = (y[1]! - y[0]!) / (x[1]! - x[0]!);
    return m;
  }
  for (let j = 0; j < n; j++) {
    const a = Math.min(Math.max(j - 1, 0), n - 3);
    m[j] = quadraticSlope(x, y, a, j);
  }
  return m;
}
