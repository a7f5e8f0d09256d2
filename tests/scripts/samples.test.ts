import { readFileSync, statSync } from "node:fs";
import { inflateSync } from "node:zlib";
import { describe, expect, it } from "vitest";
import { fitModel, type Control, type Transform } from "../../src/geometry";
import { simulateFlight, type FlightSpec } from "../../src/sim";
import { stripFrame } from "../../src/strip";
import type { Project } from "../../src/state";
import { buildSample, type ProjectFile } from "../../scripts/samples";

const TRUTH = 1e-9; // km
const dir = new URL("../../public/samples/chukchi/", import.meta.url);
const file = JSON.parse(readFileSync(new URL("project.json", dir), "utf8")) as ProjectFile & {
  generated: { flight: FlightSpec; controlNoiseKm: number };
};
const project: Project = file.project;
// The flight from the file's own spec: the file says which flight made it.
const flight = simulateFlight(file.generated.flight);
const frame = stripFrame(project.strip.line);
const sigma = file.generated.controlNoiseKm;

/** An 8-bit grey or palette PNG's size, colour type and pixels (filters None, Sub, Up: what scripts/samples.ts writes). */
function readPng(name: string) {
  const buf = readFileSync(new URL(name, dir));
  expect(buf.subarray(0, 8)).toEqual(Buffer.from([0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a]));
  expect(buf.toString("latin1", 12, 16)).toBe("IHDR");
  const width = buf.readUInt32BE(16),
    height = buf.readUInt32BE(20),
    depth = buf[24],
    colour = buf[25];
  const idat: Buffer[] = [];
  for (let at = 8; at < buf.length;) {
    const len = buf.readUInt32BE(at),
      type = buf.toString("latin1", at + 4, at + 8);
    if (type === "IDAT") idat.push(buf.subarray(at + 8, at + 8 + len));
    at += 12 + len;
  }
  const raw = inflateSync(Buffer.concat(idat)),
    px = new Uint8Array(width * height);
  for (let y = 0; y < height; y++) {
    const f = raw[y * (width + 1)]!,
      src = raw.subarray(y * (width + 1) + 1, (y + 1) * (width + 1));
    if (f > 2) throw new Error(`row ${y}: filter ${f} not read here`);
    for (let x = 0; x < width; x++) {
      const pred = f === 1 ? (x > 0 ? px[y * width + x - 1]! : 0) : f === 2 && y > 0 ? px[(y - 1) * width + x]! : 0;
      px[y * width + x] = (src[x]! + pred) & 255;
    }
  }
  return { width, height, depth, colour, px, bytes: buf.length };
}

const strip = readPng("strip.png"),
  map = readPng("map.png");
const stOf = (p: readonly [number, number]) => frame.toST(p[0], p[1]);
const controls: Control[] = project.controls.map((c) => {
  const [S, t] = stOf(c.strip);
  return { id: c.id, S, t, X: c.map[0], Y: c.map[1] };
});

/** RMS and max distance (km) of the floes' fitted positions from their truth. */
function floeErrors(fit: Pick<Transform, "toMap">) {
  const e = project.targets.map((q) => {
    const [S, t] = stOf(q.strip),
      p = fit.toMap(S, t);
    return Math.hypot(p.X - q.truth![0], p.Y - q.truth![1]);
  });
  return { rms: Math.sqrt(e.reduce((s, x) => s + x * x, 0) / e.length), max: Math.max(...e) };
}

/** ling1978 at its best: the controls on the flight line only, in a frame turned so the flight runs along +X (as scripts/accuracy.ts does). */
function ling1978Best(cs: readonly Control[]): Pick<Transform, "toMap"> {
  const line = cs.filter((c) => Math.abs(c.t) <= 3),
    a = line[0]!,
    b = line[line.length - 1]!;
  const ang = Math.atan2(b.Y - a.Y, b.X - a.X),
    c = Math.cos(ang),
    s = Math.sin(ang);
  const fit = fitModel(
    "ling1978",
    line.map((q) => ({ ...q, X: q.X * c + q.Y * s, Y: -q.X * s + q.Y * c })),
  );
  return {
    toMap(S, t) {
      const p = fit.toMap(S, t);
      return { X: p.X * c - p.Y * s, Y: p.X * s + p.Y * c, extrapolated: p.extrapolated };
    },
  };
}

describe("the Synthetic Chukchi sample", () => {
  it("is a project in the app's format", () => {
    expect(file.format).toBe("unbend-project");
    expect(file.version).toBe(1);
    expect(project.name).toBe("Synthetic Chukchi strip");
    expect(project.model).toBe("flightpath");
    expect(project.map).toMatchObject({ kind: "planar", kmPerUnit: 1, units: "km" });
    expect(project.strip.line).toMatchObject({ mirrored: false, pixelAlong: 0.05, pixelAcross: 0.05 });
    const ids = [...project.controls, ...project.targets].map((p) => p.id);
    expect(new Set(ids).size).toBe(ids.length);
    expect(project.targets.map((q) => q.label)).toEqual(project.targets.map((q) => `floe ${q.id.slice(1)}`));
  });

  it("sizes its images as the PNG headers say: a grey strip, a palette map, 3 MB in all", () => {
    expect([strip.width, strip.height, strip.depth, strip.colour]).toEqual([
      project.strip.image!.width,
      project.strip.image!.height,
      8,
      0,
    ]);
    const img = project.map.kind === "planar" ? project.map.image! : undefined;
    expect([map.width, map.height, map.depth, map.colour]).toEqual([img!.width, img!.height, 8, 3]);
    const total = ["strip.png", "map.png", "project.json"].reduce((s, n) => s + statSync(new URL(n, dir)).size, 0);
    expect(total).toBeLessThan(3e6);
  });

  it("flies a curved, crabbed line left to right along the middle row", () => {
    const { p0, p1 } = project.strip.line;
    expect(p0[1]).toBe(strip.height / 2);
    expect(p1[1]).toBe(p0[1]);
    expect(p1[0]).toBeGreaterThan(p0[0]);
    const T = Array.from({ length: 101 }, (_, i) => (flight.timeAt(stOf([strip.width, p0[1]])[0]) * i) / 100);
    const h = T.map((x) => (flight.headingAt(x) * 180) / Math.PI),
      crab = T.map((x) => (flight.crabAt(x) * 180) / Math.PI);
    expect(Math.max(...h) - Math.min(...h)).toBeGreaterThan(20);
    expect(Math.max(...h) - Math.min(...h)).toBeLessThan(40);
    expect(Math.min(...crab)).toBeGreaterThan(3);
    expect(Math.max(...crab)).toBeLessThan(4);
  });

  it("puts each control's map position within 4 sigma of the exact ground image of its strip pixel", () => {
    const off = project.controls.map((c) => {
      const [S, t] = stOf(c.strip),
        p = flight.toMap(S, t);
      return [c.map[0] - p.X, c.map[1] - p.Y] as const;
    });
    for (const [dx, dy] of off) {
      expect(Math.abs(dx)).toBeLessThan(4 * sigma);
      expect(Math.abs(dy)).toBeLessThan(4 * sigma);
    }
    // The noise is there, and about as large as stated.
    const rms = Math.sqrt(off.reduce((s, [dx, dy]) => s + dx * dx + dy * dy, 0) / (2 * off.length));
    expect(rms).toBeGreaterThan(sigma / 2);
    expect(rms).toBeLessThan(2 * sigma);
  });

  it("spreads 8-10 controls on and off the line, and covers the floes' S range with them", () => {
    expect(controls.length).toBeGreaterThanOrEqual(8);
    expect(controls.length).toBeLessThanOrEqual(10);
    const near = controls.filter((c) => Math.abs(c.t) <= 3),
      off = controls.filter((c) => Math.abs(c.t) >= 10 && Math.abs(c.t) <= 20);
    expect(near.length).toBeGreaterThanOrEqual(4);
    expect(off.filter((c) => c.t > 0).length).toBeGreaterThanOrEqual(2);
    expect(off.filter((c) => c.t < 0).length).toBeGreaterThanOrEqual(2);
    const S = controls.map((c) => c.S);
    for (const q of project.targets) {
      const [s] = stOf(q.strip);
      expect(s).toBeGreaterThan(Math.min(...S));
      expect(s).toBeLessThan(Math.max(...S));
    }
  });

  it("gives each floe's truth as the simulator's exact ground image of its strip pixel", () => {
    expect(project.targets.length).toBeGreaterThanOrEqual(24);
    for (const q of project.targets) {
      const [S, t] = stOf(q.strip);
      expect(flight.toMap(S, t), q.id).toBeNearPoint({ X: q.truth![0], Y: q.truth![1] }, TRUTH);
    }
  });

  it("shows the floes bright on the strip and white on the map, where the file says", () => {
    const [A, , , E, C, F] = project.map.kind === "planar" ? project.map.image!.world : [0, 0, 0, 0, 0, 0];
    for (const q of project.targets) {
      // Mean grey over 5 x 5 pixels (0.25 km; the smallest floe is 0.6 km across): speckle averages out.
      let g = 0;
      for (let dr = -2; dr <= 2; dr++)
        for (let dc = -2; dc <= 2; dc++)
          g += strip.px[(Math.floor(q.strip[1]) + dr) * strip.width + Math.floor(q.strip[0]) + dc]! / 25;
      const [, t] = stOf(q.strip);
      // Bright unless the floe sits in the dark nadir band; open water averages below 50.
      if (Math.abs(t) > 1) expect(g, q.id).toBeGreaterThan(110);
      const col = Math.round((q.truth![0] - C) / A),
        row = Math.round((q.truth![1] - F) / E);
      expect(col).toBeGreaterThan(10);
      expect(row).toBeGreaterThan(10);
      expect(col).toBeLessThan(map.width - 10);
      expect(row).toBeLessThan(map.height - 10);
      // Floe (2) or floe edge (5), or a graticule line (6) across it.
      expect([2, 5, 6], q.id).toContain(map.px[row * map.width + col]);
    }
    for (const c of project.controls) {
      const col = (c.map[0] - C) / A,
        row = (c.map[1] - F) / E;
      expect(Math.min(col, row, map.width - col, map.height - row)).toBeGreaterThan(10);
    }
  });

  it("regenerates the same file, deterministically", () => {
    const a = JSON.stringify(buildSample().file, null, 2) + "\n",
      b = JSON.stringify(buildSample().file, null, 2) + "\n";
    expect(a).toBe(b);
    // The committed file is what the generator makes now: run `npm run samples` after changing src/sim.
    expect(a).toBe(readFileSync(new URL("project.json", dir), "utf8"));
  });

  it("is fitted well by flightpath and much better than by ling1978 (errors against the simulator's truth)", () => {
    const fp = floeErrors(fitModel("flightpath", controls)),
      ling = floeErrors(ling1978Best(controls));
    // Measured: flightpath 0.28 km RMS, 0.61 max; ling1978 (line controls, turned frame) 1.87 RMS, 4.2 max.
    expect(fp.rms).toBeLessThan(0.5);
    expect(fp.max).toBeLessThan(1);
    expect(fp.rms).toBeLessThan(ling.rms / 4);
    expect(ling.rms).toBeGreaterThan(1);
  });
});
