/** A copy of an object without one member (an optional member cleared, not set to undefined: files round-trip with toEqual). */
export function omit<T extends object, K extends keyof T>(o: T, key: K): Omit<T, K> {
  const copy = { ...o };
  delete copy[key];
  return copy;
}
