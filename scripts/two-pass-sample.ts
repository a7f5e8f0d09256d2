/**
 * Regenerates public/samples/chukchi-two-pass/: the "Chukchi, two passes" sample's data in a
 * neutral form (pass-a.png, pass-b.png, map.png, sample.json, truth.json; docs/two-pass.md) from
 * src/sim's two-pass case. Deterministic. Run: npm run samples (after the single-strip sample).
 */
import { mkdirSync, statSync, writeFileSync } from "node:fs";
import { pathToFileURL } from "node:url";
import { stripFrame, type FlightLine, type StripFrame } from "../src/strip";
import { CHUKCHI_SWATH } from "../src/sim/chukchi";
import { isoInstant } from "../src/sim/instant";
import { hash2, radarGrey } from "../src/sim/radar";
import { twoPass, type FloeAt, type Pass, type TwoPass } from "../src/sim/two-pass";
import { chukchiTwoPassSpec } from "../src/sim/two-pass-cases";
import { markedTime } from "./drift";
import { encodePng, MAP_PALETTE, mapPlacement, renderMap } from "./samples";

/** Strip pixel (km along and across track): twice the single-strip sample's, so two strips weigh what its one does. */
export const TWO_PASS_PIXEL_KM = 0.1;
/** The strip images: film S 0-125 km, the +-25 km swath. */
export const TWO_PASS_WIDTH = Math.round(125 / TWO_PASS_PIXEL_KM);
export const TWO_PASS_HEIGHT = Math.round((2 * CHUKCHI_SWATH) / TWO_PASS_PIXEL_KM);
/** Control picks are kept to this fraction of a pixel (their map positions carry the noise); floe picks to a finer one, so that their truth holds to 0.1 m. */
const CONTROL_ROUND = 0.01;
const TARGET_ROUND = 0.001;
const MAP_ROUND = 0.001;
/** Speckle cells are this many pixels square, as the single-strip sample's. */
const SPECKLE_CELL = 2;
const OUT = "public/samples/chukchi-two-pass/";
const OUT_DIR = new URL(`../${OUT}`, import.meta.url);

/** The flight line of both strips: the middle row, left to right, S = 0 at the first column's left edge. */
export const TWO_PASS_LINE: FlightLine = {
  p0: [0, TWO_PASS_HEIGHT / 2],
  p1: [TWO_PASS_WIDTH, TWO_PASS_HEIGHT / 2],
  mirrored: false,
  pixelAlong: TWO_PASS_PIXEL_KM,
  pixelAcross: TWO_PASS_PIXEL_KM,
};

const tidy = (x: number, step: number) =>
  Number((Math.round(x / step) * step).toFixed(Math.max(0, Math.ceil(-Math.log10(step)))));

/** The case, its strip frame and map placement, and the two files' contents (no images). */
export interface TwoPassSample {
  readonly tp: TwoPass;
  readonly frame: StripFrame;
  readonly map: ReturnType<typeof mapPlacement>;
  readonly sample: Record<string, unknown>;
  readonly truth: Record<string, unknown>;
}

/** A pass as the sample file gives it: image, line, times, controls, and floe picks with floe ids. */
function stripOf(p: Pass, frame: StripFrame, name: string) {
  const at = (T: number) => isoInstant(p.spec.takeoffMs + 1000 * T, p.spec.zoneMinutes);
  const pixel = (S: number, t: number, step: number) => frame.toPixel(S, t).map((v) => tidy(v, step));
  const file = `pass-${p.spec.id.toLowerCase()}.png`;
  return {
    id: p.spec.id,
    name,
    image: { name: file, width: TWO_PASS_WIDTH, height: TWO_PASS_HEIGHT, src: `samples/chukchi-two-pass/${file}` },
    line: TWO_PASS_LINE,
    startTime: at(p.marks[0]!.T),
    endTime: at(p.marks[p.marks.length - 1]!.T),
    timeMarks: p.marks.map((m) => ({ S: m.S, time: at(m.T) })),
    controls: p.controls.map((c) => ({
      id: c.id,
      strip: pixel(c.S, c.t, CONTROL_ROUND),
      map: [tidy(c.X, MAP_ROUND), tidy(c.Y, MAP_ROUND)],
      enabled: true,
    })),
    targets: p.sightings.map((s) => ({
      id: s.floe,
      floe: s.floe,
      label: `floe ${s.floe.slice(1)}`,
      strip: pixel(s.S, s.t, TARGET_ROUND),
      time: at(markedTime(p.marks, s.S)),
    })),
  };
}

const deg = (rad: number) => (rad * 180) / Math.PI;

/** The truth: the field, each pass's flight and exact sightings, and each leg's true drift. */
function truthOf(tp: TwoPass) {
  const at = (p: Pass, T: number) => isoInstant(p.spec.takeoffMs + 1000 * T, p.spec.zoneMinutes);
  const [a, b] = tp.passes;
  const seen = new Map(b.sightings.map((s) => [s.floe, s]));
  return {
    format: "unbend-two-pass-truth",
    version: 1,
    note: "Synthetic: every number from src/sim. A sighting's truth is the floe centre's position at the instant the beam crossed it (time here to the ms; secondsAfterTakeoff exact). Map km, X east, Y north.",
    drift: {
      ...tp.spec.drift,
      field:
        "Steady; along the fast-ice edge's own shape, offset by the distance d seaward of it, at speed speedKmPerDay (1 - exp(-d / shearKm)); nothing moves on the fast ice or land. Floes turn at half the shear's vorticity. src/sim/drift.ts.",
    },
    dropped: tp.dropped,
    strips: tp.passes.map((p) => ({
      id: p.spec.id,
      takeoff: at(p, 0),
      flight: p.spec.flight,
      controls: p.controls.map((c) => ({ id: c.id, S: c.S, t: c.t, X: c.trueX, Y: c.trueY })),
      sightings: p.sightings.map((s) => ({
        floe: s.floe,
        S: s.S,
        t: s.t,
        time: at(p, s.T),
        secondsAfterTakeoff: s.T,
        X: s.X,
        Y: s.Y,
        turnDeg: deg(s.angle),
      })),
    })),
    legs: tp.legs.map((l) => {
      const from = a.sightings.find((s) => s.floe === l.floe)!,
        to = seen.get(l.floe)!;
      const km = Math.hypot(l.dX, l.dY);
      return {
        floe: l.floe,
        from: l.from,
        to: l.to,
        timeFrom: at(a, from.T),
        timeTo: at(b, to.T),
        dtHours: l.dtSeconds / 3600,
        dXKm: l.dX,
        dYKm: l.dY,
        distanceKm: km,
        speedKmPerDay: km / (l.dtSeconds / 86_400),
        directionDeg: (deg(Math.atan2(l.dX, l.dY)) + 360) % 360,
      };
    }),
  };
}

/** The sample's pure core: the case on the strips' pixel grid, the map's placement and both files. */
export function buildTwoPassSample(): TwoPassSample {
  const frame = stripFrame(TWO_PASS_LINE);
  // The first pass's picks are chosen on the 0.01-pixel grid, so its pixels are its truth's exact source.
  const tp = twoPass(
    chukchiTwoPassSpec((S, t) => {
      const [c, r] = frame.toPixel(S, t).map((v) => tidy(v, CONTROL_ROUND)) as [number, number];
      return frame.toST(c, r);
    }),
  );
  const map = mapPlacement(...tp.passes.map((p) => p.flight));
  const sample = {
    format: "unbend-two-pass-sample",
    version: 1,
    name: "Chukchi, two passes",
    note: "Synthetic: two strips of one coast flown a day apart by src/sim, the pack ice drifting between them (truth.json). Controls' map positions carry Gaussian picking noise; one pick per landmark serves both strips. Targets are floe picks: the same floe id on both strips is a track. A target's time is read off its strip's time marks. Strip frame: S and t in km (pixel sizes).",
    map: {
      kind: "planar",
      kmPerUnit: 1,
      units: "km",
      image: {
        name: "map.png",
        width: map.width,
        height: map.height,
        src: "samples/chukchi-two-pass/map.png",
        world: map.world,
      },
    },
    strips: [
      stripOf(tp.passes[0], frame, "Pass A, 16 April 2024"),
      stripOf(tp.passes[1], frame, "Pass B, 17 April 2024"),
    ],
    generated: {
      by: "npm run samples",
      seed: tp.spec.seed,
      pixelKm: TWO_PASS_PIXEL_KM,
      swathKm: tp.spec.swathKm,
      controlNoiseKm: tp.spec.mapNoiseKm,
      sharedMapPicks: tp.spec.sharedMapPicks,
    },
  };
  return { tp, frame, map, sample, truth: truthOf(tp) };
}

/** The floes that reach the beam from (px, py) along (bx, by) per km of t, within the swath. */
function nearBeam(poses: readonly FloeAt[], px: number, py: number, bx: number, by: number, swath: number) {
  const len = Math.hypot(bx, by);
  return poses.filter((q) => {
    const dx = q.X - px,
      dy = q.Y - py,
      r = q.floe.outline.radius;
    const across = Math.abs(dx * by - dy * bx) / len,
      along = (dx * bx + dy * by) / len;
    return across <= r && Math.abs(along) <= swath * len + r;
  });
}

/** Pass p's strip as its radar saw it: each column at its own time, the floes where the drift has them then. */
export function renderPass(s: TwoPassSample, p: 0 | 1): Uint8Array {
  const { tp, frame } = s,
    pass = tp.passes[p],
    swath = tp.spec.swathKm,
    seed = tp.spec.seed;
  const out = new Uint8Array(TWO_PASS_WIDTH * TWO_PASS_HEIGHT);
  for (let col = 0; col < TWO_PASS_WIDTH; col++) {
    const [S] = frame.toST(col + 0.5, TWO_PASS_LINE.p0[1]),
      T = pass.flight.timeAt(S);
    const a = pass.flight.toMap(S, 0),
      b = pass.flight.toMap(S, 1);
    const bx = b.X - a.X,
      by = b.Y - a.Y;
    const poses = nearBeam(tp.posesAt(p, T), a.X, a.Y, bx, by, swath);
    for (let row = 0; row < TWO_PASS_HEIGHT; row++) {
      const [, t] = frame.toST(col + 0.5, row + 0.5);
      const at = tp.surfaceAt(poses, a.X + t * bx, a.Y + t * by);
      // Each pass its own speckle: two looks are independent.
      const speckle = hash2(Math.floor(col / SPECKLE_CELL), Math.floor(row / SPECKLE_CELL), seed + 7 + 1000 * (p + 1));
      out[row * TWO_PASS_WIDTH + col] = radarGrey(at.surface, at.X, at.Y, t, swath, speckle, seed);
    }
  }
  return out;
}

/** Write the sample's files; their sizes to stderr. */
export function writeTwoPassSample(): void {
  const t0 = performance.now(),
    s = buildTwoPassSample();
  mkdirSync(OUT_DIR, { recursive: true });
  const files: [string, Buffer | string][] = [
    ["pass-a.png", encodePng(TWO_PASS_WIDTH, TWO_PASS_HEIGHT, renderPass(s, 0))],
    ["pass-b.png", encodePng(TWO_PASS_WIDTH, TWO_PASS_HEIGHT, renderPass(s, 1))],
    ["map.png", encodePng(s.map.width, s.map.height, renderMap({ map: s.map, scene: s.tp.ground }), MAP_PALETTE)],
    ["sample.json", JSON.stringify(s.sample, null, 2) + "\n"],
    ["truth.json", JSON.stringify(s.truth, null, 2) + "\n"],
  ];
  for (const [name, body] of files) {
    const url = new URL(name, OUT_DIR);
    writeFileSync(url, body);
    process.stderr.write(`${OUT}${name}: ${statSync(url).size} bytes\n`);
  }
  const [a, b] = s.tp.passes;
  process.stderr.write(
    `${a.controls.length} + ${b.controls.length} controls, ${a.sightings.length} + ${b.sightings.length} sightings, ${s.tp.legs.length} legs, ${((performance.now() - t0) / 1000).toFixed(1)} s\n`,
  );
}

if (process.argv[1] !== undefined && import.meta.url === pathToFileURL(process.argv[1]).href) writeTwoPassSample();
