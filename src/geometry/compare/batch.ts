/**
 * Check a batch call's arrays before it writes: the second input, both outputs and the flags
 * (when given) must hold at least as many elements as the first input. A typed array silently
 * drops writes past its end, so a short output would lose points without a word.
 *
 * @example
 * checkBatch("toMapInto", ["S", "t", "X", "Y"], S, t, X, Y, flags);
 * // RangeError: toMapInto: X has length 3, shorter than S (length 4)
 */
export function checkBatch(
  method: string,
  names: readonly [string, string, string, string],
  a: ArrayLike<number>,
  b: ArrayLike<number>,
  p: ArrayLike<number>,
  q: ArrayLike<number>,
  flags?: ArrayLike<number>,
): void {
  const n = a.length;
  const short = (name: string, arr: ArrayLike<number>) => {
    if (arr.length < n)
      throw new RangeError(`${method}: ${name} has length ${arr.length}, shorter than ${names[0]} (length ${n})`);
  };
  short(names[1], b);
  short(names[2], p);
  short(names[3], q);
  if (flags) short("flags", flags);
}
