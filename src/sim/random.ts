/** Seeded pseudo-random numbers for the simulator: xoshiro128** seeded through splitmix32. */

/** A seeded stream of numbers. Same seed and stream, same sequence, on every platform. */
export interface Rng {
  /** Uniform on [0, 1), 32 bits of resolution. */
  next(): number;
  /** Uniform on [a, b). */
  uniform(a: number, b: number): number;
  /** Normal with mean 0 and standard deviation `sigma` (Box-Muller). `sigma = 0` gives exactly 0. */
  gaussian(sigma?: number): number;
}

const TWO_POW_32 = 2 ** 32;

/** splitmix32: spreads a seed over the state so that nearby seeds give unrelated streams. */
function splitmix32(state: { a: number }): number {
  state.a = (state.a + 0x9e3779b9) | 0;
  let z = state.a;
  z = Math.imul(z ^ (z >>> 16), 0x85ebca6b);
  z = Math.imul(z ^ (z >>> 13), 0xc2b2ae35);
  return (z ^ (z >>> 16)) >>> 0;
}

const rotl = (x: number, k: number) => (x << k) | (x >>> (32 - k));

/**
 * A seeded generator. `stream` picks an independent sub-stream of the same seed, so that one
 * part of a scenario (say its targets) does not shift when another (its controls) changes.
 *
 * @example
 * const r = seededRng(42);
 * r.uniform(-25, 25); // same value on every run
 * r.gaussian(0.1);    // picking noise, sigma 0.1 km
 */
export function seededRng(seed: number, stream = 0): Rng {
  if (!Number.isSafeInteger(seed) || !Number.isSafeInteger(stream)) {
    throw new RangeError(`seed and stream must be safe integers, got ${seed} and ${stream}`);
  }
  // Mix the low and high words of both numbers, so every bit of a large seed counts.
  const mix = { a: (seed >>> 0) ^ Math.imul(Math.floor(seed / TWO_POW_32) >>> 0, 0x27d4eb2d) };
  mix.a = splitmix32(mix) ^ (stream >>> 0) ^ Math.imul(Math.floor(stream / TWO_POW_32) >>> 0, 0x165667b1);
  let s0 = splitmix32(mix),
    s1 = splitmix32(mix),
    s2 = splitmix32(mix),
    s3 = splitmix32(mix);
  // xoshiro's one forbidden state; splitmix32 practically never yields it, but guard it.
  if ((s0 | s1 | s2 | s3) === 0) s0 = 1;

  const next = () => {
    const result = Math.imul(rotl(Math.imul(s1, 5), 7), 9) >>> 0;
    const t = s1 << 9;
    s2 ^= s0;
    s3 ^= s1;
    s1 ^= s2;
    s0 ^= s3;
    s2 ^= t;
    s3 = rotl(s3, 11);
    return result / TWO_POW_32;
  };
  let spare: number | undefined;
  const gaussian = (sigma = 1) => {
    if (spare !== undefined) {
      const z = spare;
      spare = undefined;
      return sigma * z;
    }
    // 1 - u lies in (0, 1], so the logarithm is finite.
    const r = Math.sqrt(-2 * Math.log(1 - next()));
    const theta = 2 * Math.PI * next();
    spare = r * Math.sin(theta);
    return sigma * r * Math.cos(theta);
  };
  return { next, uniform: (a, b) => a + (b - a) * next(), gaussian };
}
