import { execFileSync } from "node:child_process";
import { mkdtempSync, readFileSync, writeFileSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import type { Page } from "@playwright/test";
import { encode as encodePng } from "fast-png";
import { fromArrayBuffer } from "geotiff";
import proj4 from "proj4";
import { expect, holdBack, openLing, settled, test } from "./fixtures";
import { tiff16 } from "./image-files";

/** The Data menu's GeoTIFF export against the command line's rectify on the same project (the Chukchi sample). */

const SAMPLE = "public/samples/chukchi";

/** rectify's output on the sample (its strip, or another scan of its size), read back with geotiff. */
async function rectified(strip = `${SAMPLE}/strip.png`) {
  const dir = mkdtempSync(join(tmpdir(), "unbend-e2e-geotiff-"));
  const out = join(dir, "chukchi.tif");
  execFileSync(
    "npm",
    [
      "run",
      "--silent",
      "unbend",
      "--",
      "rectify",
      "--project",
      `${SAMPLE}/project.json`,
      "--strip",
      strip,
      "--out",
      out,
    ],
    { stdio: ["ignore", "ignore", "pipe"] },
  );
  return read(readFileSync(out));
}

async function read(bytes: Buffer) {
  const image = await (await fromArrayBuffer(new Uint8Array(bytes).buffer)).getImage(0);
  const raster = (await image.readRasters({ interleave: true })) as unknown as Uint8Array | Uint16Array;
  return {
    width: image.getWidth(),
    height: image.getHeight(),
    origin: image.getOrigin().slice(0, 2),
    resolution: image.getResolution().slice(0, 2),
    bits: Array.from(image.getFileDirectory().getValue("BitsPerSample") as ArrayLike<number>),
    geoKeys: image.getGeoKeys() as Record<string, unknown>,
    raster,
  };
}

/** Where two rasters' samples differ, counted. */
function differing(a: ArrayLike<number>, b: ArrayLike<number>): number {
  let n = Math.abs(a.length - b.length);
  for (let i = 0; i < Math.min(a.length, b.length); i++) if (a[i] !== b[i]) n++;
  return n;
}

/** gdalinfo -json on a file. */
const gdalinfo = (path: string) =>
  JSON.parse(execFileSync("gdalinfo", ["-json", path], { encoding: "utf8", stdio: ["ignore", "pipe", "ignore"] })) as {
    size: number[];
    geoTransform: number[];
    coordinateSystem: { wkt: string };
    cornerCoordinates: { upperLeft: number[]; lowerRight: number[] };
    bands: { type: string }[];
  };

/** Export with the dialog's defaults and read the download back. */
async function exportDefault(page: Page) {
  const [tif] = await Promise.all([
    page.waitForEvent("download", { predicate: (d) => d.suggestedFilename().endsWith(".tif"), timeout: 90_000 }),
    page.locator("#geotiff-ok").click(),
  ]);
  const path = (await tif.path())!;
  return { path, got: await read(readFileSync(path)) };
}

let cli: Awaited<ReturnType<typeof rectified>>;
test.beforeAll(async () => {
  test.setTimeout(120_000);
  cli = await rectified();
});

/** Open the Chukchi sample and the GeoTIFF dialog, once the strip image is decoded (after `change`, if given). */
async function openDialog(page: Page, change?: (page: Page) => Promise<void>) {
  await page.goto("/?sample=chukchi");
  await expect(page.locator("#targets-table tbody tr")).toHaveCount(36);
  await settled(page);
  await change?.(page);
  // The item follows the strip's decoding with the menu open.
  await page.locator("#data-menu summary").click();
  await expect(page.locator("#export-geotiff")).toBeEnabled({ timeout: 30_000 });
  await page.locator("#export-geotiff").click();
  await expect(page.locator("dialog#geotiff-dialog")).toBeVisible();
}

test("the dialog shows rectify's default pixel and size; Export downloads the GeoTIFF rectify writes", async ({
  page,
}) => {
  test.setTimeout(120_000);
  await openDialog(page);
  // docs/raster.md: the Chukchi ground pixel is 0.0499 km (0.0500 before every control informed the path).
  await expect(page.locator("#geotiff-pixel")).toHaveValue(String(cli.resolution[0]));
  expect(cli.resolution[0]).toBeCloseTo(0.0499, 6);
  await expect(page.locator("#geotiff-size")).toContainText(`${cli.width} x ${cli.height} pixels`);
  await expect(page.locator("#geotiff-size")).toContainText(`${((cli.width * cli.height) / 1e6).toFixed(1)} MB`);
  await expect(page.locator("#geotiff-size")).toContainText("8-bit grey");
  const [tif, tfw] = await Promise.all([
    // By name: the two downloads may come in either order (the .tfw, a few bytes, first).
    page.waitForEvent("download", { predicate: (d) => d.suggestedFilename().endsWith(".tif"), timeout: 90_000 }),
    page.waitForEvent("download", { predicate: (d) => d.suggestedFilename().endsWith(".tfw"), timeout: 90_000 }),
    page.locator("#geotiff-ok").click(),
  ]);
  expect(tif.suggestedFilename()).toBe("Synthetic-Chukchi-strip-rectified.tif");
  expect(tfw.suggestedFilename()).toBe("Synthetic-Chukchi-strip-rectified.tfw");
  const path = (await tif.path())!;
  const got = await read(readFileSync(path));
  expect([got.width, got.height]).toEqual([cli.width, cli.height]);
  // The sample's strip is an 8-bit grey PNG: 8-bit grey out, as rectify writes.
  expect(got.bits).toEqual([8]);
  expect(cli.bits).toEqual([8]);
  expect(got.origin).toEqual(cli.origin);
  expect(got.resolution).toEqual(cli.resolution);
  // The grid's edges sit on whole multiples of the pixel.
  for (const v of got.origin)
    expect(Math.abs(v / cli.resolution[0]! - Math.round(v / cli.resolution[0]!))).toBeLessThan(1e-6);
  // The same samples as rectify's (the page's decoded PNG is the file's pixels): counted, not assumed.
  expect(differing(got.raster, cli.raster)).toBe(0);
  // The world file places pixel centres.
  const world = readFileSync((await tfw.path())!, "utf8")
    .trim()
    .split("\n")
    .map(Number);
  const px = cli.resolution[0]!;
  expect(world[0]).toBeCloseTo(px, 12);
  expect(world[4]).toBeCloseTo(cli.origin[0]! + px / 2, 9);
  expect(world[5]).toBeCloseTo(cli.origin[1]! - px / 2, 9);
  // GDAL reads the same grid: its geotransform to 1e-9, its corners as it prints them (to 3 decimals).
  const info = JSON.parse(
    execFileSync("gdalinfo", ["-json", path], { encoding: "utf8", stdio: ["ignore", "pipe", "ignore"] }),
  ) as { size: number[]; geoTransform: number[]; cornerCoordinates: { upperLeft: number[]; lowerRight: number[] } };
  expect(info.size).toEqual([cli.width, cli.height]);
  const transform = [cli.origin[0]!, px, 0, cli.origin[1]!, 0, -px];
  info.geoTransform.forEach((v, i) => expect(v).toBeCloseTo(transform[i]!, 9));
  const corners = [...info.cornerCoordinates.upperLeft, ...info.cornerCoordinates.lowerRight];
  const expected = [cli.origin[0]!, cli.origin[1]!, cli.origin[0]! + cli.width * px, cli.origin[1]! - cli.height * px];
  corners.forEach((v, i) => expect(v).toBeCloseTo(expected[i]!, 3));
  await expect(page.locator("#tool-status")).toContainText(
    "Saved the rectified strip to Synthetic-Chukchi-strip-rectified.tif",
  );
});

test("the size follows the pixel, and one too small is refused with rectify's limit", async ({ page }) => {
  await openDialog(page);
  await page.locator("#geotiff-pixel").fill(String(cli.resolution[0]! * 2));
  // Twice the pixel: half the size, within the pixel the snapped edges can add.
  await expect(page.locator("#geotiff-size")).not.toContainText(`${cli.width} x`);
  const [w, h] = (/(\d+) x (\d+) pixels/.exec((await page.locator("#geotiff-size").textContent())!) ?? [])
    .slice(1)
    .map(Number);
  expect(Math.abs(w! - cli.width / 2)).toBeLessThanOrEqual(1);
  expect(Math.abs(h! - cli.height / 2)).toBeLessThanOrEqual(1);
  await page.locator("#geotiff-pixel").fill("0.0001");
  await expect(page.locator("#geotiff-problem")).toContainText("a side over 500000 pixels");
  await expect(page.locator("#geotiff-ok")).toBeDisabled();
});

test("Cancel during the export stops the worker, says so, and downloads nothing", async ({ page }) => {
  await openDialog(page);
  let downloads = 0;
  page.on("download", () => downloads++);
  await page.locator("#geotiff-ok").click();
  await expect(page.locator("#geotiff-progress")).toBeVisible();
  await page.locator("#geotiff-cancel").click();
  await expect(page.locator("dialog#geotiff-dialog")).toHaveCount(0);
  await expect(page.locator("#tool-status")).toContainText("Cancelled the GeoTIFF export");
  await page.waitForTimeout(3000);
  expect(downloads).toBe(0);
});

test("without a strip image the item is disabled and says why", async ({ page }) => {
  await openLing(page);
  await page.locator("#data-menu summary").click();
  await expect(page.locator("#export-geotiff")).toBeDisabled();
  await expect(page.locator("#export-geotiff-why")).toHaveText(/no strip image/);
});

test("the item follows the project while the menu is open: the strip decoded, a fit gone and back", async ({
  page,
}) => {
  // The strip's file is held back until the menu is open and the fit has settled, so its decoding ends with the menu open.
  const release = await holdBack(page, "**/samples/chukchi/strip.png");
  await page.goto("/?sample=chukchi");
  await expect(page.locator("#targets-table tbody tr")).toHaveCount(36);
  await settled(page);
  await page.locator("#data-menu summary").click();
  const item = page.locator("#export-geotiff"),
    why = page.locator("#export-geotiff-why");
  await expect(item).toBeDisabled();
  await expect(why).toHaveText(/not decoded in this page yet/);
  release();
  await expect(item).toBeEnabled({ timeout: 30_000 });
  await expect(why).toHaveText("");
  // No fit (one control left enabled), then the fit back (undo), the menu open all along.
  await page.evaluate(() =>
    (
      window as unknown as { unbend: { history: { run(l: string, f: (p: unknown) => unknown): void } } }
    ).unbend.history.run("one control", (p) => {
      const q = p as { controls: { enabled?: boolean }[] };
      return { ...q, controls: q.controls.map((c, i) => ({ ...c, enabled: i === 0 })) };
    }),
  );
  await expect(item).toBeDisabled();
  await expect(why).toHaveText(/Not now/);
  await page.keyboard.press("Control+z");
  await expect(item).toBeEnabled();
  await expect(page.locator("#data-menu")).toHaveAttribute("open", "");
});

test("a 16-bit strip exports 16 bits: the samples rectify reads from the same file, UInt16 to GDAL", async ({
  page,
}) => {
  test.setTimeout(180_000);
  // The sample's size, samples over the whole 16-bit range (a ramp with detail finer than 8 bits keep).
  const width = 2500,
    height = 1000;
  const scan = join(mkdtempSync(join(tmpdir(), "unbend-e2e-geotiff16-")), "strip16.tif");
  writeFileSync(
    scan,
    tiff16(width, height, (c, r) => (c * 26 + r * 3 + ((c * r) % 7)) % 65536),
  );
  const want = await rectified(scan);
  expect(want.bits).toEqual([16]);
  await openDialog(page, async (p) => {
    await p.locator("#open-strip-image").setInputFiles(scan);
    await expect(p.locator("#tool-status")).toContainText(`Opened strip16.tif (${width} x ${height} pixels)`);
    await settled(p);
  });
  await expect(page.locator("#geotiff-size")).toContainText(`${want.width} x ${want.height} pixels`);
  await expect(page.locator("#geotiff-size")).toContainText(`${((want.width * want.height * 2) / 1e6).toFixed(1)} MB`);
  await expect(page.locator("#geotiff-size")).toContainText("16-bit grey");
  const { path, got } = await exportDefault(page);
  expect(got.bits).toEqual([16]);
  expect([got.width, got.height, ...got.origin]).toEqual([want.width, want.height, ...want.origin]);
  expect(differing(got.raster, want.raster)).toBe(0);
  // Values above 255 are there: 16 bits kept, not 8 stretched.
  expect(Array.from(got.raster).reduce((m, v) => Math.max(m, v), 0)).toBeGreaterThan(255);
  expect(gdalinfo(path).bands.map((b) => b.type)).toEqual(["UInt16"]);
});

test("a 16-bit PNG strip is exported at 16 bits too (the dialog says so before the export)", async ({ page }) => {
  const width = 2500,
    height = 1000;
  const data = Uint16Array.from({ length: width * height }, (_, i) => (i * 7) % 65536);
  const buffer = Buffer.from(encodePng({ width, height, data, channels: 1, depth: 16 }));
  await openDialog(page, async (p) => {
    await p.locator("#open-strip-image").setInputFiles({ name: "strip16.png", mimeType: "image/png", buffer });
    await expect(p.locator("#tool-status")).toContainText(`Opened strip16.png (${width} x ${height} pixels)`);
    await settled(p);
  });
  await expect(page.locator("#geotiff-size")).toContainText(`${cli.width} x ${cli.height} pixels`);
  await expect(page.locator("#geotiff-size")).toContainText(`${((cli.width * cli.height * 2) / 1e6).toFixed(1)} MB`);
  await expect(page.locator("#geotiff-size")).toContainText("16-bit grey");
});

// The sample laid on the globe as e2e/rectified.spec.ts lays it: its km read as EPSG:3413 metres / 1000 off (-2200 km, -200 km).
const STERE = "+proj=stere +lat_0=90 +lat_ts=70 +lon_0=-45 +x_0=0 +y_0=0 +datum=WGS84 +units=m +no_defs";
const OFFSET = [-2.2e6, -0.2e6] as const;

test("on a geographic map (EPSG:3413) the GeoTIFF carries EPSG 3413 and the planar fit's bounds in metres", async ({
  page,
}) => {
  test.setTimeout(120_000);
  await openDialog(page, async (p) => {
    const controls = await p.evaluate(
      () =>
        (window as unknown as { unbend: { history: { current: { controls: { map: [number, number] }[] } } } }).unbend
          .history.current.controls,
    );
    const lonLat = controls.map((c) =>
      proj4(STERE, "EPSG:4326", [OFFSET[0] + 1000 * c.map[0], OFFSET[1] + 1000 * c.map[1]]),
    );
    await p.evaluate((lonLat) => {
      type Any = Record<string, unknown> & { controls: object[]; targets: Record<string, unknown>[] };
      (window as unknown as { unbend: { history: { run(l: string, f: (p: Any) => Any): void } } }).unbend.history.run(
        "geographic",
        (q) => ({
          ...q,
          controls: q.controls.map((c, i) => ({ ...c, map: lonLat[i] })),
          targets: q.targets.map(({ truth: _t, ...t }: Record<string, unknown>) => t),
          map: { kind: "geographic", crs: "EPSG:3413", tiles: { url: "", attribution: "" } },
        }),
      );
    }, lonLat);
    await expect(p.locator("#map-pane")).toHaveAttribute("aria-label", "map (lon/lat)");
    await settled(p);
  });
  // The planar export's pixel, in metres.
  const px = 1000 * cli.resolution[0]!;
  expect(Number(await page.locator("#geotiff-pixel").inputValue())).toBeCloseTo(px, 6);
  let tfw = 0;
  page.on("download", (d) => (tfw += d.suggestedFilename().endsWith(".tfw") ? 1 : 0));
  const { path, got } = await exportDefault(page);
  expect(tfw).toBe(0);
  expect(got.geoKeys.ProjectedCSTypeGeoKey).toBe(3413);
  // The footprint is the planar one moved and scaled (the fit is the same up to 1e-9 of the scale): each edge within a pixel.
  const bounds = (g: typeof got, k: number, off: readonly [number, number]) => {
    const [left, top] = g.origin as [number, number],
      step = g.resolution[0]!;
    return [left, top - g.height * step, left + g.width * step, top].map((v, i) => off[i % 2]! + k * v);
  };
  const want = bounds(cli, 1000, OFFSET),
    have = bounds(got, 1, [0, 0]);
  have.forEach((v, i) => expect(Math.abs(v - want[i]!), `edge ${i}: ${v} against ${want[i]}`).toBeLessThanOrEqual(px));
  // GDAL reads the same: EPSG:3413, the geotransform, the corners.
  const info = gdalinfo(path);
  expect(info.coordinateSystem.wkt).toMatch(/ID\["EPSG",3413\]\]$/);
  expect(info.size).toEqual([got.width, got.height]);
  const transform = [got.origin[0]!, got.resolution[0]!, 0, got.origin[1]!, 0, got.resolution[1]!];
  info.geoTransform.forEach((v, i) => expect(v).toBeCloseTo(transform[i]!, 6));
  const corners = [...info.cornerCoordinates.upperLeft, ...info.cornerCoordinates.lowerRight];
  [have[0], have[3], have[2], have[1]].forEach((v, i) => expect(corners[i]).toBeCloseTo(v!, 2));
});
