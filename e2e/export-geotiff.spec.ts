import { execFileSync } from "node:child_process";
import { mkdtempSync, readFileSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import type { Page } from "@playwright/test";
import { fromArrayBuffer } from "geotiff";
import { expect, openLing, settled, test } from "./fixtures";

/** The Data menu's GeoTIFF export against the command line's rectify on the same project (the Chukchi sample). */

const SAMPLE = "public/samples/chukchi";

/** rectify's output on the sample, read back with geotiff: made once. */
async function rectified() {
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
      `${SAMPLE}/strip.png`,
      "--out",
      out,
    ],
    { stdio: ["ignore", "ignore", "pipe"] },
  );
  return read(readFileSync(out));
}

async function read(bytes: Buffer) {
  const image = await (await fromArrayBuffer(new Uint8Array(bytes).buffer)).getImage(0);
  const raster = (await image.readRasters({ interleave: true })) as unknown as Uint8Array;
  return {
    width: image.getWidth(),
    height: image.getHeight(),
    origin: image.getOrigin().slice(0, 2),
    resolution: image.getResolution().slice(0, 2),
    raster,
  };
}

let cli: Awaited<ReturnType<typeof rectified>>;
test.beforeAll(async () => {
  test.setTimeout(120_000);
  cli = await rectified();
});

/** Open the Chukchi sample and the GeoTIFF dialog, once the strip image is decoded. */
async function openDialog(page: Page) {
  await page.goto("/?sample=chukchi");
  await expect(page.locator("#targets-table tbody tr")).toHaveCount(36);
  await settled(page);
  // The item follows the strip's decoding with the menu open.
  await page.locator("#data-menu summary").click();
  await expect(page.locator("#export-geotiff")).toBeEnabled({ timeout: 30_000 });
  await page.locator("#export-geotiff").click();
  await expect(page.locator("dialog#export-geotiff")).toBeVisible();
}

test("the dialog shows rectify's default pixel and size; Export downloads the GeoTIFF rectify writes", async ({
  page,
}) => {
  test.setTimeout(120_000);
  await openDialog(page);
  // docs/raster.md: the Chukchi ground pixel is 0.0502 km.
  await expect(page.locator("#geotiff-pixel")).toHaveValue(String(cli.resolution[0]));
  expect(cli.resolution[0]).toBeCloseTo(0.0502, 6);
  await expect(page.locator("#geotiff-size")).toContainText(`${cli.width} x ${cli.height} pixels`);
  await expect(page.locator("#geotiff-size")).toContainText(`${((cli.width * cli.height) / 1e6).toFixed(1)} MB`);
  const [tif, tfw] = await Promise.all([
    page.waitForEvent("download", { timeout: 90_000 }),
    page.waitForEvent("download", { predicate: (d) => d.suggestedFilename().endsWith(".tfw"), timeout: 90_000 }),
    page.locator("#geotiff-ok").click(),
  ]);
  expect(tif.suggestedFilename()).toBe("Synthetic-Chukchi-strip-rectified.tif");
  expect(tfw.suggestedFilename()).toBe("Synthetic-Chukchi-strip-rectified.tfw");
  const path = (await tif.path())!;
  const got = await read(readFileSync(path));
  expect([got.width, got.height]).toEqual([cli.width, cli.height]);
  expect(got.origin).toEqual(cli.origin);
  expect(got.resolution).toEqual(cli.resolution);
  // The grid's edges sit on whole multiples of the pixel.
  for (const v of got.origin)
    expect(Math.abs(v / cli.resolution[0]! - Math.round(v / cli.resolution[0]!))).toBeLessThan(1e-6);
  // The same samples as rectify's (the page's decoded PNG is the file's pixels): counted, not assumed.
  let differ = 0;
  for (let i = 0; i < got.raster.length; i++) if (got.raster[i] !== cli.raster[i]) differ++;
  expect(differ).toBe(0);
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
  await expect(page.locator("dialog#export-geotiff")).toHaveCount(0);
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
  let release = () => {};
  const held = new Promise<void>((done) => (release = done));
  await page.route("**/samples/chukchi/strip.png", async (route) => {
    await held;
    await route.continue();
  });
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
