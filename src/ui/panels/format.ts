/** Numbers as shown in the tables: fixed decimals, an en dash for what is not known. */
export const fixed = (x: number | undefined, digits: number): string =>
  x === undefined || !Number.isFinite(x) ? "–" : x.toFixed(digits);

/** Coordinates in map or strip units. */
export const coord = (x: number | undefined) => fixed(x, 3);
