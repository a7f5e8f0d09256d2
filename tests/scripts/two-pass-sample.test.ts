import { readFileSync, statSync } from "node:fs";
import { inflateSync } from "node:zlib";
import { describe, expect, it } from "vitest";
import { simulateFlight, type FlightSpec } from "../../src/sim";
import { stripFrame, type FlightLine } from "../../src/strip";
import { parseInstant } from "../../src/tracks";
import { observationsOfStrip, pooled, stripLegErrors } from "../../scripts/drift";
import { buildTwoPassSample } from "../../scripts/two-pass-sample";

const dir = new URL("../../public/samples/chukchi-two-pass/", import.meta.url);
const text = (name: string) => readFileSync(new URL(name, dir), "utf8");

interface Strip {
  id: string;
  image: { name: string; width: number; height: number; src: string };
  line: FlightLine;
  startTime: string;
  endTime: string;
  timeMarks: { S: number; time: string }[];
  controls: { id: string; strip: [number, number]; map: [number, number]; enabled: boolean }[];
  targets: { id: string; floe: string; label: string; strip: [number, number]; time: string }[];
}
interface TruthStrip {
  id: string;
  takeoff: string;
  flight: FlightSpec;
  controls: { id: string; S: number; t: number; X: number; Y: number }[];
  sightings: { floe: string; S: number; t: number; time: string; secondsAfterTakeoff: number; X: number; Y: number }[];
}
const sample = JSON.parse(text("sample.json")) as {
  format: string;
  version: number;
  map: { kind: string; image: { width: number; height: number; world: number[] } };
  strips: Strip[];
  generated: { controlNoiseKm: number };
};
const truth = JSON.parse(text("truth.json")) as {
  strips: TruthStrip[];
  legs: {
    floe: string;
    from: string;
    to: string;
    dtHours: number;
    dXKm: number;
    dYKm: number;
    speedKmPerDay: number;
  }[];
};
const ms = (iso: string) => parseInstant(iso) as number;

/** An 8-bit PNG's size and pixels (filters None, Sub, Up: what scripts/samples.ts's encoder writes). */
function readPng(name: string) {
  const buf = readFileSync(new URL(name, dir));
  const width = buf.readUInt32BE(16),
    height = buf.readUInt32BE(20);
  const idat: Buffer[] = [];
  for (let at = 8; at < buf.length;) {
    const len = buf.readUInt32BE(at);
    if (buf.toString("latin1", at + 4, at + 8) === "IDAT") idat.push(buf.subarray(at + 8, at + 8 + len));
    at += 12 + len;
  }
  const raw = inflateSync(Buffer.concat(idat)),
    px = new Uint8Array(width * height);
  for (let y = 0; y < height; y++) {
    const f = raw[y * (width + 1)]!,
      src = raw.subarray(y * (width + 1) + 1, (y + 1) * (width + 1));
    for (let x = 0; x < width; x++) {
      const pred = f === 1 ? (x > 0 ? px[y * width + x - 1]! : 0) : f === 2 && y > 0 ? px[(y - 1) * width + x]! : 0;
      px[y * width + x] = (src[x]! + pred) & 255;
    }
  }
  return { width, height, colour: buf[25], px };
}

describe("the Chukchi two-pass sample's data", () => {
  it("is what the generator makes now, deterministically (run npm run samples after changing src/sim)", () => {
    const s = buildTwoPassSample();
    expect(JSON.stringify(s.sample, null, 2) + "\n").toBe(text("sample.json"));
    expect(JSON.stringify(s.truth, null, 2) + "\n").toBe(text("truth.json"));
  });

  it("has two grey strips and a palette map, under 1 MB in all (the single-strip sample is 0.98 MB)", () => {
    expect(sample.format).toBe("unbend-two-pass-sample");
    expect(sample.strips.map((s) => s.id)).toEqual(["A", "B"]);
    for (const s of sample.strips) {
      const png = readPng(s.image.name);
      expect([png.width, png.height, png.colour]).toEqual([s.image.width, s.image.height, 0]);
      expect(s.image.src).toBe(`samples/chukchi-two-pass/${s.image.name}`);
    }
    const map = readPng("map.png");
    expect([map.width, map.height, map.colour]).toEqual([sample.map.image.width, sample.map.image.height, 3]);
    const names = ["pass-a.png", "pass-b.png", "map.png", "sample.json", "truth.json"];
    expect(names.reduce((a, n) => a + statSync(new URL(n, dir)).size, 0)).toBeLessThan(1e6);
  });

  it("times each strip from its flight: start, end and marks at the instants the film read those S, a day apart", () => {
    for (const [i, s] of sample.strips.entries()) {
      const t = truth.strips[i]!,
        flight = simulateFlight(t.flight),
        frame = stripFrame(s.line);
      expect(ms(s.startTime)).toBe(ms(t.takeoff));
      const [S1] = frame.toST(s.image.width, s.line.p0[1]);
      expect(ms(s.endTime) - ms(t.takeoff)).toBeCloseTo(1000 * flight.timeAt(S1), 0);
      for (const m of s.timeMarks) expect(ms(m.time) - ms(t.takeoff)).toBeCloseTo(1000 * flight.timeAt(m.S), 0);
    }
    const dt = (ms(sample.strips[1]!.startTime) - ms(sample.strips[0]!.startTime)) / 3.6e6;
    expect(dt).toBe(24.75);
  });

  it("puts each control's strip pixel on its landmark, and its map pick within 4 sigma of it, the same pick on both strips", () => {
    const sigma = sample.generated.controlNoiseKm;
    for (const [i, s] of sample.strips.entries()) {
      const t = truth.strips[i]!,
        flight = simulateFlight(t.flight),
        frame = stripFrame(s.line);
      expect(s.controls.length).toBe(9);
      for (const c of s.controls) {
        const z = t.controls.find((q) => q.id === c.id)!;
        const [S, tt] = frame.toST(c.strip[0], c.strip[1]);
        // Pixels kept to 0.01: 1 m at 0.1 km.
        expect(flight.toMap(S, tt), `${s.id} ${c.id}`).toBeNearPoint(z, 1e-3);
        expect(Math.abs(c.map[0] - z.X)).toBeLessThan(4 * sigma);
        expect(Math.abs(c.map[1] - z.Y)).toBeLessThan(4 * sigma);
      }
    }
    expect(sample.strips[1]!.controls.map((c) => c.map)).toEqual(sample.strips[0]!.controls.map((c) => c.map));
  });

  it("puts each floe pick where its flight saw the floe, and its time off the marks within 0.15 s of the truth's", () => {
    let worst = 0;
    for (const [i, s] of sample.strips.entries()) {
      const t = truth.strips[i]!,
        flight = simulateFlight(t.flight),
        frame = stripFrame(s.line);
      expect(s.targets.length).toBeGreaterThanOrEqual(30);
      for (const q of s.targets) {
        expect(q.id).toBe(q.floe);
        const z = t.sightings.find((w) => w.floe === q.floe)!;
        const [S, tt] = frame.toST(q.strip[0], q.strip[1]);
        expect(flight.toMap(S, tt), `${s.id} ${q.floe}`).toBeNearPoint(z, 2e-4);
        expect(Math.abs(ms(z.time) - ms(t.takeoff) - 1000 * z.secondsAfterTakeoff)).toBeLessThanOrEqual(0.5);
        worst = Math.max(worst, Math.abs(ms(q.time) - ms(z.time)));
      }
    }
    // Linear between marks 100 s apart while the ground speed changes in the turns (measured 78 ms at
    // worst); a floe drifts 0.01 m in that.
    expect(worst).toBeLessThan(150);
  });

  it("shows each floe bright on its strip where the pick is, on both strips", () => {
    for (const s of sample.strips) {
      const png = readPng(s.image.name),
        frame = stripFrame(s.line);
      for (const q of s.targets) {
        // Mean grey over 3 x 3 pixels (0.3 km; the smallest floe is 0.6 km across).
        let g = 0;
        for (let dr = -1; dr <= 1; dr++)
          for (let dc = -1; dc <= 1; dc++)
            g += png.px[(Math.floor(q.strip[1]) + dr) * png.width + Math.floor(q.strip[0]) + dc]! / 9;
        if (Math.abs(frame.toST(q.strip[0], q.strip[1])[1]) > 1) expect(g, `${s.id} ${q.floe}`).toBeGreaterThan(110);
      }
    }
  });

  it("gives legs that join each floe's two sightings, a day and several km apart", () => {
    const [a, b] = truth.strips;
    expect(truth.legs.length).toBe(
      sample.strips[1]!.targets.filter((q) => sample.strips[0]!.targets.some((p) => p.floe === q.floe)).length,
    );
    for (const l of truth.legs) {
      const p = a!.sightings.find((s) => s.floe === l.floe)!,
        q = b!.sightings.find((s) => s.floe === l.floe)!;
      expect(l.dXKm).toBeCloseTo(q.X - p.X, 12);
      expect(l.dYKm).toBeCloseTo(q.Y - p.Y, 12);
      expect(l.dtHours).toBeCloseTo((ms(q.time) - ms(p.time)) / 3.6e6, 6);
      expect(l.speedKmPerDay).toBeGreaterThan(1);
      expect(l.speedKmPerDay).toBeLessThan(9);
    }
  });

  it("gives the drift back from the strips alone within 0.5 km RMS: each fitted by flightpath, the legs by src/tracks", () => {
    const passes = sample.strips.map(observationsOfStrip);
    const f = pooled(
      stripLegErrors(
        passes,
        truth.legs.map((l) => ({ floe: l.floe, dX: l.dXKm, dY: l.dYKm, dtHours: l.dtHours })),
      ),
    );
    // Measured: 0.40 km RMS, 1.06 max; speed 0.37 km/day RMS.
    expect(f.legs).toBe(truth.legs.length);
    expect(f.rms).toBeLessThan(0.5);
    expect(f.speedRms).toBeLessThan(0.5);
  });
});
