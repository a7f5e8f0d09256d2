/**
 * A set of weighted monomials wt[k] x^ex[k] y^ey[k], with their evaluation and gradient. Powers go into
 * scratch arrays owned by the set, so evaluating allocates nothing.
 */
export interface TermSet {
  readonly ex: readonly number[];
  readonly ey: readonly number[];
  readonly wt: readonly number[];
  /** Number of terms. */
  readonly size: number;
  /** Write the terms at (x, y) into row[offset .. offset + size). */
  row(x: number, y: number, row: Float64Array, offset: number): void;
  /**
   * Sum_k coef[base + k] * term_k(x, y) to out[0], its d/dx to out[1] and d/dy to out[2]
   * (the gradient only when `grad`).
   */
  evaluate(coef: Float64Array, base: number, x: number, y: number, out: Float64Array, grad: boolean): void;
}

/** The term set with exponents (ex[k], ey[k]) and weights wt[k] (default 1). */
export function termSet(
  ex: readonly number[],
  ey: readonly number[],
  wt: readonly number[] = ex.map(() => 1),
): TermSet {
  const size = ex.length;
  const degree = Math.max(0, ...ex, ...ey);
  const px = new Float64Array(degree + 1),
    py = new Float64Array(degree + 1);
  const powers = (x: number, y: number) => {
    px[0] = 1;
    py[0] = 1;
    for (let i = 1; i <= degree; i++) {
      px[i] = px[i - 1]! * x;
      py[i] = py[i - 1]! * y;
    }
  };
  return Object.freeze({
    ex: Object.freeze([...ex]),
    ey: Object.freeze([...ey]),
    wt: Object.freeze([...wt]),
    size,
    row(x: number, y: number, row: Float64Array, offset: number) {
      powers(x, y);
      for (let k = 0; k < size; k++) row[offset + k] = wt[k]! * px[ex[k]!]! * py[ey[k]!]!;
    },
    evaluate(coef: Float64Array, base: number, x: number, y: number, out: Float64Array, grad: boolean) {
      powers(x, y);
      let v = 0,
        gx = 0,
        gy = 0;
      for (let k = 0; k < size; k++) {
        const i = ex[k]!,
          j = ey[k]!,
          ck = coef[base + k]! * wt[k]!;
        v += ck * px[i]! * py[j]!;
        if (grad) {
          if (i > 0) gx += ck * i * px[i - 1]! * py[j]!;
          if (j > 0) gy += ck * j * px[i]! * py[j - 1]!;
        }
      }
      out[0] = v;
      out[1] = gx;
      out[2] = gy;
    },
  });
}

/**
 * All monomials x^i y^j with i + j <= order: 3, 6, 10 terms for orders 1, 2, 3 (as GDAL).
 * Each is weighted by sqrt(binomial(i + j, i)), so that a rotation of (x, y) acts orthogonally
 * on each degree's terms: the condition number then depends on the controls' shape only, not
 * on the strip's orientation. The fitted polynomial is the same whatever the weights.
 */
export function fullPolynomial(order: number): TermSet {
  const ex: number[] = [],
    ey: number[] = [],
    wt: number[] = [];
  for (let d = 0; d <= order; d++) {
    let binom = 1; // binomial(d, j)
    for (let j = 0; j <= d; j++) {
      ex.push(d - j);
      ey.push(j);
      wt.push(Math.sqrt(binom));
      binom = (binom * (d - j)) / (j + 1);
    }
  }
  return termSet(ex, ey, wt);
}
