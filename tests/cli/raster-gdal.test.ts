import { existsSync, mkdirSync, mkdtempSync, readFileSync, writeFileSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import { encode } from "fast-png";
import proj4 from "proj4";
import { beforeAll, describe, expect, it } from "vitest";
import { parseCsv } from "../../src/io";
import { gdal, gdalTransform } from "../raster/gdal";
import {
  BACKGROUND,
  DOT_HEIGHT,
  DOT_PIXEL_KM,
  DOT_VALUE,
  DOT_WIDTH,
  dotProject,
  dotStrip,
  dotsCsv,
} from "../raster/dots";
import { runRaster } from "../../src/cli/raster-run";
import { run } from "../../src/cli/run";
import { loadProjections } from "../../src/crs";
import { seededRng } from "../../src/sim";
import { root } from "./spawn";

/**
 * rectify and geoloc against the real GDAL (gdal-bin; .ci/run installs it): gdalinfo reads the
 * georeferencing, and at each target's map position from `unbend transform --project`,
 * gdallocationinfo finds the target within one output pixel, in rectify's GeoTIFF and in
 * gdalwarp -geoloc's warp of geoloc's VRT.
 */

await loadProjections();
const dir = mkdtempSync(join(tmpdir(), "unbend-raster-"));
const dots = dotStrip();
const write = (name: string, body: string | Uint8Array) => {
  const path = join(dir, name);
  writeFileSync(path, body);
  return path;
};
const png = write("dots.png", encode({ width: DOT_WIDTH, height: DOT_HEIGHT, data: dots.grey, channels: 1, depth: 8 }));
const targets = write("dots.csv", dotsCsv(dots));

/**
 * The command line in this process (its contract is tested by spawning in cli.test.ts and
 * raster-refusals.test.ts; here the start-up of a process per command would only cost time).
 */
async function unbend(...argv: string[]): Promise<void> {
  let stderr = "";
  const code = await runRaster(
    argv,
    () => {},
    (s) => (stderr += s),
  );
  if (code !== 0) throw new Error(`unbend ${argv[0]} failed (${code}): ${stderr}`);
}

/** The rows of `unbend transform --project`'s CSV, by column name. */
function transformed(project: string, points: string): Record<string, number>[] {
  const r = run(["transform", "--project", project, "--points", points], (path) => readFileSync(path, "utf8"));
  if (r.code !== 0) throw new Error(`unbend transform failed: ${r.stderr}`);
  const t = parseCsv(r.stdout, "stdout");
  return t.rows.map((row) => Object.fromEntries(t.header.map((h, i) => [h, Number(row.fields[i])])));
}

/** gdalinfo -json's geotransform: [left, pixel, 0, top, 0, -pixel]. */
const geoTransform = (file: string): number[] => JSON.parse(gdal("gdalinfo", ["-json", file])).geoTransform;

/**
 * Where the bright spot round each position is, by gdallocationinfo -geoloc: the values of the
 * 7 x 7 output pixels round it (queried by georeferenced position), weighted above the
 * background; the distance of their centroid from the position, in output pixels, and the value
 * at the position.
 */
function spotsAt(file: string, points: readonly (readonly [number, number])[], background: number) {
  const gt = geoTransform(file);
  const px = gt[1]!,
    py = -gt[5]!;
  const queries: string[] = [];
  for (const [x, y] of points) {
    queries.push(`${x} ${y}`);
    for (let dy = -3; dy <= 3; dy++) for (let dx = -3; dx <= 3; dx++) queries.push(`${x + dx * px} ${y + dy * py}`);
  }
  const values = gdal("gdallocationinfo", ["-valonly", "-geoloc", file], queries.join("\n") + "\n")
    .split("\n")
    .map((l) => Number(l.trim() || NaN));
  return points.map((_, k) => {
    const v = values.slice(50 * k, 50 * k + 50);
    let sum = 0,
      sx = 0,
      sy = 0;
    for (let q = 1; q < 50; q++) {
      const w = Math.max(0, (v[q] ?? 0) - background);
      sum += w;
      sx += w * (((q - 1) % 7) - 3);
      sy += w * (Math.floor((q - 1) / 7) - 3);
    }
    return { value: v[0]!, offset: Math.hypot(sx / sum, sy / sum) };
  });
}

describe("rectify and geoloc, read by GDAL", { timeout: 240_000 }, () => {
  describe("a synthetic strip with bright dots at known targets, planar map in km", () => {
    const project = write("dots.json", JSON.stringify(dotProject(dots, { kind: "planar" })));
    const out = join(dir, "dots.tif"),
      geo = join(dir, "geo");
    let positions: [number, number][];
    beforeAll(async () => {
      mkdirSync(geo);
      positions = transformed(project, targets).map((r) => [r.X!, r.Y!]);
      await unbend("rectify", "--project", project, "--strip", png, "--out", out);
      await unbend("geoloc", "--project", project, "--strip", png, "--out", geo);
    }, 120_000);

    it("gdalinfo reads rectify's georeferencing: the map's km, no datum, the strip's ground pixel, and the world file agrees", () => {
      const info = gdal("gdalinfo", [out]);
      expect(info).toMatch(/ENGCRS\["Dots \(km\)"/);
      expect(info).toMatch(/LENGTHUNIT\["kilometre",1000/);
      expect(info).toMatch(/NoData Value=0/);
      const gt = geoTransform(out);
      expect(gt[1]).toBeCloseTo(DOT_PIXEL_KM, 2);
      expect(gt[5]).toBeCloseTo(-gt[1]!, 12);
      const world = readFileSync(out.replace(/\.tif$/, ".tfw"), "utf8")
        .trim()
        .split("\n")
        .map(Number);
      expect(world).toEqual([gt[1], 0, 0, gt[5], gt[0]! + gt[1]! / 2, gt[3]! + gt[5]! / 2]);
    });

    it("gdallocationinfo finds every dot within one output pixel of its position, in rectify's GeoTIFF", () => {
      const spots = spotsAt(out, positions, BACKGROUND);
      for (const s of spots) {
        expect(s.value).toBeGreaterThan(0.8 * DOT_VALUE);
        expect(s.offset).toBeLessThan(1);
      }
    });

    it("gdalwarp -geoloc on geoloc's VRT puts every dot within one output pixel of its position", () => {
      const warped = join(dir, "warped.tif");
      gdal("gdalwarp", [
        "-q",
        "-geoloc",
        "-tr",
        "0.25",
        "0.25",
        "-r",
        "bilinear",
        "-dstnodata",
        "0",
        join(geo, "dots.vrt"),
        warped,
      ]);
      const spots = spotsAt(warped, positions, BACKGROUND);
      for (const s of spots) {
        expect(s.value).toBeGreaterThan(0.8 * DOT_VALUE);
        expect(s.offset).toBeLessThan(1);
      }
    });

    it("GDAL's geolocation transform agrees with the model within 0.1 strip pixel, both ways (so the corner convention holds)", () => {
      const vrt = join(geo, "dots.vrt");
      const text = readFileSync(vrt, "utf8");
      const step = Number(/PIXEL_STEP">(\d+)</.exec(text)![1]);
      expect(text).toMatch(/GEOREFERENCING_CONVENTION">TOP_LEFT_CORNER</);
      // Points clear of the ends of the controls' range (cols 30 to 452 at S = 7.5 .. 113 km), a step away from them.
      const rows = transformed(project, targets).filter((r) => r.col! > 30 + step && r.col! < 452 - step);
      expect(rows.length).toBeGreaterThan(50);
      const forward = gdalTransform(
        ["-geoloc", vrt],
        rows.map((r) => [r.col!, r.row!]),
      );
      const back = gdalTransform(
        ["-geoloc", "-i", vrt],
        rows.map((r) => [r.X!, r.Y!]),
      );
      let worstForward = 0,
        worstBack = 0;
      rows.forEach((r, i) => {
        // Map km to strip pixels: 0.25 km a pixel at k = 1.
        worstForward = Math.max(worstForward, Math.hypot(forward[i]![0] - r.X!, forward[i]![1] - r.Y!) / DOT_PIXEL_KM);
        worstBack = Math.max(worstBack, Math.hypot(back[i]![0] - r.col!, back[i]![1] - r.row!));
      });
      expect(worstForward).toBeLessThan(0.1);
      expect(worstBack).toBeLessThan(0.1);
    });

    it("... and within a step of the ends of the controls' range, where flightpath's curvature runs down to zero", () => {
      const vrt = join(geo, "dots.vrt");
      const step = Number(/PIXEL_STEP">(\d+)</.exec(readFileSync(vrt, "utf8"))![1]);
      // Seeded positions within a step either side of cols 30 and 452 (S = 7.5 and 113 km), across the swath.
      const rng = seededRng(17, 1);
      const at = Array.from({ length: 200 }, (_, i) => {
        const end = i % 2 === 0 ? 30 : 452;
        return [end + rng.uniform(-step, step), rng.uniform(0, DOT_HEIGHT)] as const;
      });
      const points = write("ends.csv", ["id,col,row", ...at.map(([c, r], i) => `E${i},${c},${r}`)].join("\n") + "\n");
      const rows = transformed(project, points);
      const forward = gdalTransform(["-geoloc", vrt], at);
      const back = gdalTransform(
        ["-geoloc", "-i", vrt],
        rows.map((r) => [r.X!, r.Y!]),
      );
      let worstForward = 0,
        worstBack = 0;
      rows.forEach((r, i) => {
        worstForward = Math.max(worstForward, Math.hypot(forward[i]![0] - r.X!, forward[i]![1] - r.Y!) / DOT_PIXEL_KM);
        worstBack = Math.max(worstBack, Math.hypot(back[i]![0] - at[i]![0], back[i]![1] - at[i]![1]));
      });
      // Straight beyond the end controls, the map had a kink there: 0.41 pixel forward, 0.39 back (measured).
      expect(worstForward).toBeLessThan(0.1);
      expect(worstBack).toBeLessThan(0.1);
    });
  });

  it("a geographic map with the local projection: GDAL reads the user-defined CRS and finds the dots by lon/lat, in rectify's output and gdalwarp -geoloc's", async () => {
    const aeqd = "+proj=aeqd +lat_0=69.5 +lon_0=-163 +datum=WGS84 +units=km +no_defs";
    const toLonLat = (X: number, Y: number) =>
      proj4(aeqd, "+proj=longlat +datum=WGS84 +no_defs", [X, Y]) as [number, number];
    const project = write("dots-geo.json", JSON.stringify(dotProject(dots, { kind: "geographic", crs: "", toLonLat })));
    const out = join(dir, "dots-geo.tif");
    const lonLat = transformed(project, targets).map((r) => [r.lon!, r.lat!] as const);
    await unbend("rectify", "--project", project, "--strip", png, "--out", out);
    expect(existsSync(out.replace(/\.tif$/, ".tfw"))).toBe(false);
    expect(gdal("gdalinfo", [out])).toMatch(/METHOD\["Modified Azimuthal Equidistant"/);
    // Metres, about the controls' mean.
    expect(geoTransform(out)[1]).toBeCloseTo(250, -1);
    // The value at each dot's lon/lat, through GDAL's own reading of the CRS.
    const values = gdal(
      "gdallocationinfo",
      ["-valonly", "-wgs84", out],
      lonLat.map((p) => `${p[0]} ${p[1]}`).join("\n") + "\n",
    )
      .trim()
      .split("\n")
      .map(Number);
    expect(values).toHaveLength(dots.dots.length);
    for (const v of values) expect(v).toBeGreaterThan(0.8 * DOT_VALUE);
    // geoloc's SRS is the proj string: gdalwarp warps into it, and finds the dots by lon/lat too.
    const geo = join(dir, "geo-lonlat");
    mkdirSync(geo);
    await unbend("geoloc", "--project", project, "--strip", png, "--out", geo);
    const warped = join(geo, "warped.tif");
    gdal("gdalwarp", ["-q", "-geoloc", "-dstnodata", "0", join(geo, "dots.vrt"), warped]);
    const warpedValues = gdal(
      "gdallocationinfo",
      ["-valonly", "-wgs84", warped],
      lonLat.map((p) => `${p[0]} ${p[1]}`).join("\n") + "\n",
    )
      .trim()
      .split("\n")
      .map(Number);
    for (const v of warpedValues) expect(v).toBeGreaterThan(0.8 * DOT_VALUE);
  });

  describe("the Chukchi sample", () => {
    const project = join(root, "public/samples/chukchi/project.json"),
      strip = join(root, "public/samples/chukchi/strip.png");
    const sample = JSON.parse(readFileSync(project, "utf8"));
    const floes = write(
      "floes.csv",
      [
        "id,col,row",
        ...sample.project.targets.map((t: { id: string; strip: number[] }) => `${t.id},${t.strip[0]},${t.strip[1]}`),
      ].join("\n") + "\n",
    );

    it("rectify at 0.1 km and gdalwarp -geoloc: GDAL places the floes where the model puts them", async () => {
      const out = join(dir, "chukchi.tif"),
        geo = join(dir, "chukchi-geo");
      mkdirSync(geo);
      const positions = transformed(project, floes).map((r) => [r.X!, r.Y!] as const);
      await unbend("rectify", "--project", project, "--strip", strip, "--out", out, "--pixel", "0.1");
      await unbend("geoloc", "--project", project, "--strip", strip, "--out", geo);
      const gt = geoTransform(out);
      expect([gt[1], gt[5]]).toEqual([0.1, -0.1]);
      // Whole multiples of the pixel: strips of one survey line up.
      expect(Math.abs(gt[0]! / 0.1 - Math.round(gt[0]! / 0.1))).toBeLessThan(1e-6);
      const warped = join(dir, "chukchi-warped.tif");
      gdal("gdalwarp", [
        "-q",
        "-geoloc",
        "-tr",
        "0.1",
        "0.1",
        "-r",
        "average",
        "-dstnodata",
        "0",
        join(geo, "strip.vrt"),
        warped,
      ]);
      // A floe is bright (grey 208 at near range, less far out) on dark water (34): the pixel at its position is floe.
      for (const file of [out, warped]) {
        const values = gdal(
          "gdallocationinfo",
          ["-valonly", "-geoloc", file],
          positions.map((p) => `${p[0]} ${p[1]}`).join("\n") + "\n",
        )
          .trim()
          .split("\n")
          .map(Number);
        expect(values.filter((v) => v > 100).length).toBeGreaterThanOrEqual(values.length - 1);
      }
    });
  });
});
