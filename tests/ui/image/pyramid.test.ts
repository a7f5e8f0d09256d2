import { describe, expect, it } from "vitest";
import {
  builtLevel,
  chooseLevel,
  chunkGrid,
  imageBoxOf,
  levelSizes,
  rectsTouching,
} from "../../../src/ui/image/pyramid";
import { displayRange, toGrey8 } from "../../../src/ui/image/scale";
import { sniffFormat } from "../../../src/ui/image/sniff";

describe("pyramid plan", () => {
  it("halves a 20,000 x 4,000 strip down to a tile or so", () => {
    expect(levelSizes(20000, 4000).map((s) => `${s.width}x${s.height}`)).toEqual([
      "20000x4000",
      "10000x2000",
      "5000x1000",
      "2500x500",
      "1250x250",
      "625x125",
      "313x63",
    ]);
    expect(levelSizes(300, 200)).toEqual([{ width: 300, height: 200 }]);
  });
  it("cuts a level into chunks that cover it exactly", () => {
    const rects = chunkGrid(5000, 1000, 2048);
    expect(rects.length).toBe(3);
    expect(rects.reduce((s, r) => s + r.w * r.h, 0)).toBe(5000 * 1000);
    expect(rects[2]).toEqual({ x: 4096, y: 0, w: 904, h: 1000 });
  });
  it("chooses the coarsest level with at least one level pixel per two screen pixels", () => {
    expect(chooseLevel(4, 7)).toBe(0);
    expect(chooseLevel(1, 7)).toBe(0);
    expect(chooseLevel(0.6, 7)).toBe(0);
    expect(chooseLevel(0.5, 7)).toBe(1);
    expect(chooseLevel(0.3, 7)).toBe(1);
    expect(chooseLevel(0.25, 7)).toBe(2);
    expect(chooseLevel(1 / 1000, 7)).toBe(6);
    expect(chooseLevel(0.01, 1)).toBe(0);
  });
  it("while the fine levels are still being built, draws the nearest coarser one that is there", () => {
    const built = [false, false, true, true];
    expect(builtLevel(0, built)).toBe(2);
    expect(builtLevel(3, built)).toBe(3);
    expect(builtLevel(3, [true, false, false, false])).toBe(0);
    expect(builtLevel(1, [false, false])).toBeUndefined();
  });
  it("finds the chunks a tile touches through an affine placement", () => {
    // Strip pane: lng = u, lat = -v.
    const box = imageBoxOf([1, 0, 0, 0, -1, 0], 2000, 2100, -50, 0);
    expect(box).toEqual({ u0: 2000, u1: 2100, v0: 0, v1: 50 });
    expect(rectsTouching(chunkGrid(5000, 1000, 2048), box.u0, box.u1, box.v0, box.v1)).toEqual([0, 1]);
  });
});

describe("16-bit display scaling", () => {
  it("stretches between percentiles, ignoring a few outliers", () => {
    const data = new Uint16Array(10000);
    for (let i = 0; i < data.length; i++) data[i] = 1000 + (i % 1000);
    data[0] = 0;
    data[1] = 65535;
    const [lo, hi] = displayRange(data)!;
    expect(lo).toBeGreaterThanOrEqual(1000);
    expect(hi).toBeLessThanOrEqual(1999);
    const g = toGrey8(Uint16Array.of(lo, hi, (lo + hi) / 2, 0, 65535), lo, hi);
    expect(Array.from(g)).toEqual([0, 255, 128, 0, 255]);
  });
  it("uses min and max when asked for the 0th and 100th percentiles", () => {
    expect(displayRange(Uint16Array.of(300, 5, 70000 % 65536, 12), 0, 1)).toEqual([5, 4464]);
  });
  it("inverts min-is-white, leaves NaN black, and makes a flat image mid grey", () => {
    expect(Array.from(toGrey8(Float32Array.of(0, 10, NaN), 0, 10, true))).toEqual([255, 0, 255]);
    expect(Array.from(toGrey8(Uint16Array.of(7, 7), 7, 7))).toEqual([128, 128]);
    expect(displayRange(Float32Array.of(NaN, Infinity))).toBeUndefined();
  });
});

describe("sniffFormat", () => {
  it("tells the formats by their first bytes", () => {
    expect(sniffFormat(Uint8Array.of(0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a))).toBe("png");
    expect(sniffFormat(Uint8Array.of(0xff, 0xd8, 0xff, 0xe0))).toBe("jpeg");
    expect(sniffFormat(new TextEncoder().encode("RIFF\0\0\0\0WEBPVP8 "))).toBe("webp");
    expect(sniffFormat(Uint8Array.of(0x49, 0x49, 0x2a, 0))).toBe("tiff");
    expect(sniffFormat(Uint8Array.of(0x4d, 0x4d, 0, 0x2a))).toBe("tiff");
    expect(sniffFormat(new TextEncoder().encode("GIF89a"))).toBeUndefined();
    expect(sniffFormat(new Uint8Array(0))).toBeUndefined();
  });
});
