/**
 * Regenerates public/samples/chukchi/: the "Synthetic Chukchi strip" sample (strip.png, map.png,
 * project.json) from the flight simulator and the synthetic scene in src/sim. Deterministic in
 * SEED. Run: npm run samples (which then runs scripts/two-pass-sample.ts)
 */
import { mkdirSync, statSync, writeFileSync } from "node:fs";
import { pathToFileURL } from "node:url";
import { crc32, deflateSync } from "node:zlib";
import type { Project } from "../src/state";
import { stripFrame, type FlightLine, type StripFrame } from "../src/strip";
import { seededRng, type Flight } from "../src/sim";
import { chukchi, CHUKCHI_FLIGHT, CHUKCHI_SWATH } from "../src/sim/chukchi";
import { hash2, radarGrey } from "../src/sim/radar";
import type { Scene, Surface } from "../src/sim/scene";

export const SEED = 1978;
/** Strip pixel (km along and across track). */
export const PIXEL_KM = 0.05;
/** Strip image: 125 km of the 126 km film, the +-25 km swath. */
export const STRIP_WIDTH = 2500;
export const STRIP_HEIGHT = Math.round((2 * CHUKCHI_SWATH) / PIXEL_KM);
/** Picking noise (km, sigma per map coordinate) on the controls' map positions. */
export const NOISE_KM = 0.07;
/** Strip positions are kept to this fraction of a pixel, map positions to this many km. */
const PIXEL_ROUND = 0.01;
const MAP_ROUND = 0.001;
/** Map raster pixel (km) and the margin (km) round the swath's footprint. */
const MAP_PIXEL_KM = 0.1;
const MAP_MARGIN_KM = 3;
/** Map graticule spacing (km). */
const GRID_KM = 10;
/** Speckle cells are this many pixels square: a radar resolution cell is larger than a scan pixel. */
const SPECKLE_CELL = 2;
const OUT_DIR = new URL("../public/samples/chukchi/", import.meta.url);

/** The flight line: the middle row, flight left to right, S = 0 at the first column's left edge. */
export const LINE: FlightLine = {
  p0: [0, STRIP_HEIGHT / 2],
  p1: [STRIP_WIDTH, STRIP_HEIGHT / 2],
  mirrored: false,
  pixelAlong: PIXEL_KM,
  pixelAcross: PIXEL_KM,
};

/** A project file as the app reads it. */
export interface ProjectFile {
  readonly format: "unbend-project";
  readonly version: 1;
  readonly project: Project;
  readonly generated: Record<string, unknown>;
}

type World = readonly [number, number, number, number, number, number];

/** Everything the images and the file are made from. */
export interface Sample {
  readonly flight: Flight;
  readonly scene: Scene;
  readonly frame: StripFrame;
  readonly file: ProjectFile;
  readonly map: { readonly width: number; readonly height: number; readonly world: World };
}

/** Rounded to `step` and printed as such (no 0.30000000000000004). */
const tidy = (x: number, step: number) =>
  Number((Math.round(x / step) * step).toFixed(Math.max(0, Math.ceil(-Math.log10(step)))));
const deg = (rad: number) => tidy((rad * 180) / Math.PI, 0.01);

/** The map raster's placement: north up, whole km edges, covering every flight's swath footprint with a margin. */
export function mapPlacement(...flights: Flight[]) {
  const xs: number[] = [],
    ys: number[] = [];
  for (const flight of flights) {
    for (let S = 0; S <= STRIP_WIDTH * PIXEL_KM; S += 0.5) {
      for (const t of [-CHUKCHI_SWATH, 0, CHUKCHI_SWATH]) {
        const p = flight.toMap(S, t);
        xs.push(p.X);
        ys.push(p.Y);
      }
    }
  }
  const x0 = Math.floor(Math.min(...xs) - MAP_MARGIN_KM),
    x1 = Math.ceil(Math.max(...xs) + MAP_MARGIN_KM);
  const y0 = Math.floor(Math.min(...ys) - MAP_MARGIN_KM),
    y1 = Math.ceil(Math.max(...ys) + MAP_MARGIN_KM);
  const width = Math.round((x1 - x0) / MAP_PIXEL_KM),
    height = Math.round((y1 - y0) / MAP_PIXEL_KM);
  // (C, F) is the centre of pixel (0, 0), half a pixel in from the top-left corner.
  const world: World = [
    MAP_PIXEL_KM,
    0,
    0,
    -MAP_PIXEL_KM,
    tidy(x0 + MAP_PIXEL_KM / 2, MAP_ROUND),
    tidy(y1 - MAP_PIXEL_KM / 2, MAP_ROUND),
  ];
  return { width, height, world };
}

/** The sample's pure core: flight, scene, map placement and the project file; no images. */
export function buildSample(seed = SEED): Sample {
  const frame = stripFrame(LINE);
  const pixelOf = (S: number, t: number) => frame.toPixel(S, t).map((v) => tidy(v, PIXEL_ROUND)) as [number, number];
  // Every chosen strip position is moved onto the 0.01-pixel grid first, so the pixel in the file is the truth's exact source.
  const { flight, scene } = chukchi(seed, (S, t) => {
    const [c, r] = pixelOf(S, t);
    return frame.toST(c, r);
  });
  const map = mapPlacement(flight);
  const rng = seededRng(seed, 7);
  const controls = scene.landmarks.map((l) => ({
    id: l.id,
    strip: pixelOf(l.S, l.t),
    map: [tidy(l.X + rng.gaussian(NOISE_KM), MAP_ROUND), tidy(l.Y + rng.gaussian(NOISE_KM), MAP_ROUND)] as const,
    enabled: true,
  }));
  const targets = scene.floes.map((f) => ({
    id: f.id,
    label: `floe ${f.id.slice(1)}`,
    strip: pixelOf(f.S, f.t),
    truth: [f.X, f.Y] as const,
  }));
  const project: Project = {
    name: "Synthetic Chukchi strip",
    model: "flightpath",
    strip: {
      image: { name: "strip.png", width: STRIP_WIDTH, height: STRIP_HEIGHT, src: "samples/chukchi/strip.png" },
      line: LINE,
    },
    map: {
      kind: "planar",
      kmPerUnit: 1,
      units: "km",
      image: {
        name: "map.png",
        width: map.width,
        height: map.height,
        src: "samples/chukchi/map.png",
        world: map.world,
      },
    },
    controls,
    targets,
  };
  const times = Array.from({ length: 201 }, (_, i) => (flight.duration * i) / 200);
  const headings = times.map((T) => flight.headingAt(T)),
    crabs = times.map((T) => flight.crabAt(T));
  const wind = CHUKCHI_FLIGHT.wind ?? { X: 0, Y: 0 };
  const generated = {
    by: "npm run samples",
    seed,
    note: "Synthetic: strip and map made by src/sim from one scene; target truth is the simulator's exact ground position of each floe's strip pixel. Controls' map positions carry Gaussian picking noise.",
    pixelKm: PIXEL_KM,
    swathKm: CHUKCHI_SWATH,
    controlNoiseKm: NOISE_KM,
    summary: {
      filmKm: tidy(flight.sRange[1] - flight.sRange[0], 0.001),
      headingDeg: {
        start: deg(headings[0]!),
        end: deg(headings[200]!),
        min: deg(Math.min(...headings)),
        max: deg(Math.max(...headings)),
      },
      crabDeg: { min: deg(Math.min(...crabs)), max: deg(Math.max(...crabs)) },
      windMs: tidy(1000 * Math.hypot(wind.X, wind.Y), 0.01),
      windFromDeg: tidy(((Math.atan2(-wind.X, -wind.Y) * 180) / Math.PI + 360) % 360, 0.1),
    },
    flight: CHUKCHI_FLIGHT,
  };
  return { flight, scene, frame, map, file: { format: "unbend-project", version: 1, project, generated } };
}

/** The strip as the radar saw it: grey levels, row by row (row 0 is t = +25 km, the sea side). */
export function renderStrip(s: Sample): Uint8Array {
  const out = new Uint8Array(STRIP_WIDTH * STRIP_HEIGHT),
    seed = s.scene.spec.seed;
  for (let col = 0; col < STRIP_WIDTH; col++) {
    // toMap is linear in t at fixed S: the pixel centres of a column lie on one beam.
    const [S] = s.frame.toST(col + 0.5, LINE.p0[1]),
      p = s.flight.toMap(S, 0),
      q = s.flight.toMap(S, 1);
    const dx = q.X - p.X,
      dy = q.Y - p.Y;
    for (let row = 0; row < STRIP_HEIGHT; row++) {
      const [, t] = s.frame.toST(col + 0.5, row + 0.5),
        X = p.X + t * dx,
        Y = p.Y + t * dy;
      const speckle = hash2(Math.floor(col / SPECKLE_CELL), Math.floor(row / SPECKLE_CELL), seed + 7);
      out[row * STRIP_WIDTH + col] = radarGrey(s.scene.classify(X, Y), X, Y, t, CHUKCHI_SWATH, speckle, seed);
    }
  }
  return out;
}

/** Map palette: land tan, fast ice pale blue-white, floes white, water blue; shore, floe edge, graticule. */
export const MAP_PALETTE = [
  [222, 203, 160],
  [228, 239, 246],
  [255, 255, 255],
  [128, 178, 216],
  [140, 110, 64],
  [150, 178, 200],
  [90, 110, 130],
] as const;
const CODE: Record<Surface, number> = { land: 0, fastIce: 1, floe: 2, water: 3 };
const SHORE = 4,
  FLOE_EDGE = 5,
  GRID = 6;

/** The scene in map coordinates, as palette indices: classes, their edges, a 10 km graticule. */
export function renderMap(s: Pick<Sample, "map" | "scene">): Uint8Array {
  const {
    width: w,
    height: h,
    world: [A, , , E, C, F],
  } = s.map;
  const cls = new Uint8Array(w * h);
  for (let row = 0; row < h; row++)
    for (let col = 0; col < w; col++) cls[row * w + col] = CODE[s.scene.classify(A * col + C, E * row + F)];
  const out = cls.slice();
  const onGrid = (v: number, step: number) =>
    Math.floor((v - step / 2) / GRID_KM) !== Math.floor((v + step / 2) / GRID_KM);
  for (let row = 0; row < h; row++) {
    for (let col = 0; col < w; col++) {
      const i = row * w + col,
        c = cls[i]!;
      const edge =
        (col + 1 < w && cls[i + 1] !== c) ||
        (row + 1 < h && cls[i + w] !== c) ||
        (col > 0 && cls[i - 1] !== c) ||
        (row > 0 && cls[i - w] !== c);
      if (edge && c === CODE.land) out[i] = SHORE;
      else if (edge && c === CODE.floe) out[i] = FLOE_EDGE;
      if (onGrid(A * col + C, A) || onGrid(E * row + F, -E)) out[i] = GRID;
    }
  }
  return out;
}

/** A PNG: 8-bit grey, or 8-bit palette indices when `palette` is given. Rows filtered None, Sub or Up, whichever is smallest. */
export function encodePng(
  width: number,
  height: number,
  data: Uint8Array,
  palette?: readonly (readonly number[])[],
): Buffer {
  const raw = Buffer.alloc((width + 1) * height),
    cand = [0, 1, 2].map(() => Buffer.alloc(width));
  for (let y = 0; y < height; y++) {
    const row = data.subarray(y * width, (y + 1) * width),
      up = y > 0 ? data.subarray((y - 1) * width, y * width) : undefined;
    let best = 0,
      bestCost = Infinity;
    for (let f = 0; f < (palette ? 1 : 3); f++) {
      let cost = 0;
      for (let x = 0; x < width; x++) {
        const pred = f === 1 ? (x > 0 ? row[x - 1]! : 0) : f === 2 ? (up?.[x] ?? 0) : 0,
          v = (row[x]! - pred) & 255;
        cand[f]![x] = v;
        cost += v < 128 ? v : 256 - v;
      }
      if (cost < bestCost) [best, bestCost] = [f, cost];
    }
    raw[y * (width + 1)] = best;
    cand[best]!.copy(raw, y * (width + 1) + 1);
  }
  const chunk = (type: string, body: Buffer) => {
    const len = Buffer.alloc(4),
      tb = Buffer.concat([Buffer.from(type, "latin1"), body]),
      crc = Buffer.alloc(4);
    len.writeUInt32BE(body.length);
    crc.writeUInt32BE(crc32(tb));
    return Buffer.concat([len, tb, crc]);
  };
  const ihdr = Buffer.alloc(13);
  ihdr.writeUInt32BE(width, 0);
  ihdr.writeUInt32BE(height, 4);
  ihdr.set([8, palette ? 3 : 0, 0, 0, 0], 8);
  return Buffer.concat([
    Buffer.from([0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a]),
    chunk("IHDR", ihdr),
    ...(palette ? [chunk("PLTE", Buffer.from(palette.flat()))] : []),
    chunk("IDAT", deflateSync(raw, { level: 9 })),
    chunk("IEND", Buffer.alloc(0)),
  ]);
}

function main() {
  const t0 = performance.now(),
    s = buildSample();
  mkdirSync(OUT_DIR, { recursive: true });
  const files: [string, Buffer | string][] = [
    ["strip.png", encodePng(STRIP_WIDTH, STRIP_HEIGHT, renderStrip(s))],
    ["map.png", encodePng(s.map.width, s.map.height, renderMap(s), MAP_PALETTE)],
    ["project.json", JSON.stringify(s.file, null, 2) + "\n"],
  ];
  for (const [name, body] of files) {
    const url = new URL(name, OUT_DIR);
    writeFileSync(url, body);
    process.stderr.write(`public/samples/chukchi/${name}: ${statSync(url).size} bytes\n`);
  }
  process.stderr.write(
    `${s.scene.landmarks.length} controls, ${s.scene.floes.length} targets, ${((performance.now() - t0) / 1000).toFixed(1)} s\n`,
  );
}

if (process.argv[1] !== undefined && import.meta.url === pathToFileURL(process.argv[1]).href) main();
