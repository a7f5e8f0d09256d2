import { readFileSync } from "node:fs";
import { encode as encodePng } from "fast-png";
import jpeg from "jpeg-js";
import { describe, expect, it } from "vitest";
import { formatOf, readScan, scanHeader } from "../../src/raster/scan";
import { concat, stripBytes, tiffParts, type TiffSpec } from "../../src/raster/tiff-write";

/** Scans made by other encoders (fast-png, jpeg-js) and by the TIFF writer, read back as the command line and the app's export read them. */
const W = 5,
  H = 3;
const grey8 = Uint8Array.from({ length: W * H }, (_, i) => 10 + 16 * i);
const rgb8 = Uint8Array.from({ length: W * H * 3 }, (_, i) => (37 * i) % 256);

function tiff(
  spec: Omit<TiffSpec, "width" | "height" | "rowsPerStrip" | "deflate" | "alpha">,
  data: Uint8Array | Uint16Array,
) {
  const s: TiffSpec = {
    width: W,
    height: H,
    rowsPerStrip: H,
    deflate: false,
    alpha: spec.samples === 2 || spec.samples === 4,
    ...spec,
  };
  return concat(tiffParts(s, [stripBytes(s, data)]));
}

describe("reading a strip scan", () => {
  it("reads the files GDAL wrote (tests/fixtures/images): PNG, JPEG baseline and progressive, TIFF both byte orders, BigTIFF, tiled 16-bit", async () => {
    const dir = new URL("../fixtures/images/", import.meta.url);
    const files = [
      "size-37x23.png",
      "size-37x23.jpg",
      "size-37x23-progressive.jpg",
      "size-37x23-le.tif",
      "size-37x23-be.tif",
    ];
    for (const f of [...files, "size-37x23-bigtiff.tif", "size-37x23-tiled16.tif"]) {
      const bytes = new Uint8Array(readFileSync(new URL(f, dir)));
      const { image } = await readScan(f, bytes);
      expect([f, image.width, image.height, image.data.length]).toEqual([f, 37, 23, 37 * 23 * image.bands]);
      expect(image.depth).toBe(f.includes("16") ? 16 : 8);
      expect(await scanHeader(f, bytes)).toMatchObject({ width: 37, height: 23 });
    }
  });

  it("tells the formats apart by their first bytes", async () => {
    expect(formatOf(encodePng({ width: W, height: H, data: grey8, channels: 1, depth: 8 }))).toBe("PNG");
    expect(formatOf(tiff({ samples: 1, kind: "uint8" }, grey8))).toBe("TIFF");
    expect(formatOf(new Uint8Array(jpeg.encode({ width: W, height: H, data: new Uint8Array(W * H * 4) }).data))).toBe(
      "JPEG",
    );
    expect(formatOf(new TextEncoder().encode("GIF89a"))).toBeUndefined();
  });

  it("reads PNG grey 8 and 16 bits, grey + alpha and RGBA (alpha dropped), a palette as RGB, and 1-bit grey", async () => {
    const g8 = await readScan("a.png", encodePng({ width: W, height: H, data: grey8, channels: 1, depth: 8 }));
    expect(g8.image).toMatchObject({ width: W, height: H, bands: 1, depth: 8 });
    expect(Array.from(g8.image.data)).toEqual(Array.from(grey8));
    const g16data = Uint16Array.from(grey8, (v) => v * 257 + 1);
    const g16 = await readScan("a.png", encodePng({ width: W, height: H, data: g16data, channels: 1, depth: 16 }));
    expect(g16.image).toMatchObject({ bands: 1, depth: 16 });
    expect(Array.from(g16.image.data)).toEqual(Array.from(g16data));
    const ga = Uint8Array.from({ length: 2 * W * H }, (_, i) => (i % 2 ? 255 : grey8[i >> 1]!));
    const gaScan = await readScan("ga.png", encodePng({ width: W, height: H, data: ga, channels: 2, depth: 8 }));
    expect(Array.from(gaScan.image.data)).toEqual(Array.from(grey8));
    expect(gaScan.notes).toEqual(["ga.png: its alpha channel is dropped"]);
    const rgba = Uint8Array.from({ length: 4 * W * H }, (_, i) => (i % 4 === 3 ? 128 : rgb8[3 * (i >> 2) + (i % 4)]!));
    const rgbaScan = await readScan("c.png", encodePng({ width: W, height: H, data: rgba, channels: 4, depth: 8 }));
    expect(rgbaScan.image).toMatchObject({ bands: 3, depth: 8 });
    expect(Array.from(rgbaScan.image.data)).toEqual(Array.from(rgb8));
    const palette = [
      [0, 0, 0],
      [200, 100, 50],
    ] as [number, number, number][];
    const indexed = Uint8Array.from({ length: W * H }, (_, i) => i % 2);
    const pal = await readScan(
      "p.png",
      encodePng({ width: W, height: H, data: indexed, channels: 1, depth: 8, palette }),
    );
    expect(pal.image).toMatchObject({ bands: 3, depth: 8 });
    expect(Array.from(pal.image.data.subarray(0, 6))).toEqual([0, 0, 0, 200, 100, 50]);
    // 1-bit grey, rows packed into whole bytes: 0 and 1 stretched to 0 and 255.
    const bits = Uint8Array.from([0b10101000, 0b01010000, 0b11111000]);
    const b1 = await readScan("b.png", encodePng({ width: W, height: H, data: bits, channels: 1, depth: 1 }));
    expect(Array.from(b1.image.data)).toEqual([255, 0, 255, 0, 255, 0, 255, 0, 255, 0, 255, 255, 255, 255, 255]);
  });

  it("reads a JPEG: colour as RGB, an image of equal channels as grey", async () => {
    const grey = Uint8Array.from({ length: 4 * W * H }, (_, i) => (i % 4 === 3 ? 255 : 120));
    const g = await readScan("g.jpg", new Uint8Array(jpeg.encode({ width: W, height: H, data: grey }, 95).data));
    expect(g.image).toMatchObject({ width: W, height: H, bands: 1, depth: 8 });
    expect(Math.max(...Array.from(g.image.data, (v) => Math.abs(v - 120)))).toBeLessThanOrEqual(2);
    const red = Uint8Array.from({ length: 4 * W * H }, (_, i) => [220, 30, 40, 255][i % 4]!);
    const c = await readScan("c.jpg", new Uint8Array(jpeg.encode({ width: W, height: H, data: red }, 95).data));
    expect(c.image).toMatchObject({ bands: 3 });
    expect(Math.abs(c.image.data[0]! - 220)).toBeLessThanOrEqual(4);
    const h = await scanHeader("c.jpg", new Uint8Array(jpeg.encode({ width: W, height: H, data: red }).data));
    expect(h).toMatchObject({ format: "JPEG", width: W, height: H, samples: 3, depth: 8, palette: false });
  });

  it("reads TIFF grey 8 and 16 bits and RGB with alpha (dropped), and refuses float", async () => {
    const t8 = await readScan("a.tif", tiff({ samples: 1, kind: "uint8" }, grey8));
    expect(Array.from(t8.image.data)).toEqual(Array.from(grey8));
    const g16 = Uint16Array.from(grey8, (v) => v * 250);
    const t16 = await readScan("b.tif", tiff({ samples: 1, kind: "uint16" }, g16));
    expect(t16.image).toMatchObject({ bands: 1, depth: 16 });
    expect(Array.from(t16.image.data)).toEqual(Array.from(g16));
    const rgba = Uint8Array.from({ length: 4 * W * H }, (_, i) => (i % 4 === 3 ? 9 : rgb8[3 * (i >> 2) + (i % 4)]!));
    const t4 = await readScan("c.tif", tiff({ samples: 4, kind: "uint8" }, rgba));
    expect(t4.image).toMatchObject({ bands: 3, depth: 8 });
    expect(Array.from(t4.image.data)).toEqual(Array.from(rgb8));
    expect(t4.notes).toEqual(["c.tif: its 1 extra sample is dropped"]);
    expect(await scanHeader("c.tif", tiff({ samples: 4, kind: "uint8" }, rgba))).toMatchObject({
      format: "TIFF",
      samples: 4,
      depth: 8,
    });
    await expect(
      readScan("f.tif", tiff({ samples: 1, kind: "float64" }, new Float64Array(W * H) as unknown as Uint16Array)),
    ).rejects.toMatchObject({
      name: "ScanRefused",
      file: "f.tif",
      message: expect.stringMatching(/^a TIFF of 64-bit float samples: only 8- and 16-bit unsigned are read$/),
    });
  });
});
