import type { Surface } from "./scene";

/**
 * A radar-like grey level for a scene point: a mean return per surface, a texture that lives
 * on the ground (so it moves with the terrain, not the image), a fall-off with range, a dark
 * nadir band (no return from straight below), and multiplicative speckle from a few levels so
 * that the image compresses.
 */

/** Mean return (0-255) and texture depth (fraction) per surface: water dark, floes bright. */
const LOOK: Record<Surface, { readonly grey: number; readonly texture: number; readonly scale: number }> = {
  water: { grey: 34, texture: 0.2, scale: 3 },
  fastIce: { grey: 86, texture: 0.18, scale: 0.8 },
  floe: { grey: 208, texture: 0.1, scale: 0.5 },
  land: { grey: 150, texture: 0.3, scale: 2 },
};
/** Half-width of the nadir band (km) and of its edge ramp beyond it. */
const NADIR = 0.35;
const NADIR_RAMP = 0.5;
/** Return at the far edge of the swath relative to near range. */
const FAR_RANGE_GAIN = 0.7;
/** Speckle factors, equally likely: 8 levels keep the entropy to 3 bits per speckle cell. */
const SPECKLE = [0.62, 0.75, 0.86, 0.95, 1.04, 1.13, 1.25, 1.4] as const;

/** A 32-bit hash of two integers and a seed, in [0, 1). */
export function hash2(i: number, j: number, seed: number): number {
  let h = Math.imul(i | 0, 0x27d4eb2d) ^ Math.imul(j | 0, 0x165667b1) ^ Math.imul(seed | 0, 0x9e3779b9);
  h = Math.imul(h ^ (h >>> 15), 0x85ebca6b);
  h = Math.imul(h ^ (h >>> 13), 0xc2b2ae35);
  return ((h ^ (h >>> 16)) >>> 0) / 2 ** 32;
}

/** Smooth value noise in [-1, 1] on a lattice of spacing `scale` (km). */
export function valueNoise(x: number, y: number, scale: number, seed: number): number {
  const u = x / scale,
    v = y / scale,
    i = Math.floor(u),
    j = Math.floor(v);
  // Smoothstep weights: no creases at the lattice lines.
  const fu = u - i,
    fv = v - j,
    wu = fu * fu * (3 - 2 * fu),
    wv = fv * fv * (3 - 2 * fv);
  const a = hash2(i, j, seed),
    b = hash2(i + 1, j, seed),
    c = hash2(i, j + 1, seed),
    d = hash2(i + 1, j + 1, seed);
  return 2 * (a + (b - a) * wu + (c - a) * wv + (a - b - c + d) * wu * wv) - 1;
}

/**
 * Grey level 0-255 of ground point (X, Y) of surface `s`, seen at range t (km, either side) and
 * swath half-width `swath`, with speckle drawn from `speckle` in [0, 1).
 */
export function radarGrey(
  s: Surface,
  X: number,
  Y: number,
  t: number,
  swath: number,
  speckle: number,
  seed: number,
): number {
  const look = LOOK[s];
  const tex =
    1 + look.texture * (0.7 * valueNoise(X, Y, look.scale, seed) + 0.3 * valueNoise(X, Y, look.scale / 4, seed + 1));
  const range = Math.abs(t),
    gain = 1 - (1 - FAR_RANGE_GAIN) * Math.min(range / swath, 1);
  const nadir = range <= NADIR ? 0.05 : range < NADIR + NADIR_RAMP ? 0.05 + 0.95 * ((range - NADIR) / NADIR_RAMP) : 1;
  const g =
    look.grey * tex * gain * nadir * SPECKLE[Math.min(Math.floor(speckle * SPECKLE.length), SPECKLE.length - 1)]!;
  return Math.max(0, Math.min(255, Math.round(g)));
}
