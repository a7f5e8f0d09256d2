import type { Page } from "@playwright/test";
import { expect, kept, settled, test } from "./fixtures";
import proj4 from "proj4";
import { greyPng } from "./image-files";

/** White squares this many strip pixels a side at the targets, on black. */
const DOT = 9;
/** Zoomed so that a strip pixel (0.05 km) is about 1.6 screen pixels: 2^5 screen pixels a km. */
const CLOSE_ZOOM = 5;

// eslint-disable-next-line @typescript-eslint/no-explicit-any -- the page's own objects, read as they are
type Any = any;

/** The Chukchi sample's strip size and its targets' strip pixels. */
const stripOf = (page: Page) =>
  page.evaluate(() => {
    const p = (window as unknown as { unbend: Any }).unbend.history.current;
    return {
      width: p.strip.image.width as number,
      height: p.strip.image.height as number,
      targets: p.targets.map((t: Any) => t.strip as [number, number]),
    };
  });

/**
 * The map pane centred at target i's projection by the current fit, close up; then the
 * rectified canvas there and 16 screen pixels away on four sides (red channel).
 */
function lookAt(page: Page, i: number, zoom = CLOSE_ZOOM) {
  return page.evaluate(
    async ({ i, zoom }) => {
      const unbend = (window as unknown as { unbend: Any }).unbend;
      const pane = unbend.mapPane,
        map = pane.map;
      const sol = unbend.fits.lastOutcome.solution;
      const at = pane.toLatLng(sol.targets[2 * i], sol.targets[2 * i + 1]);
      await new Promise((done) => {
        map.once("moveend", done);
        map.setView(at, zoom, { animate: false });
      });
      // A copy of the canvas, read as it is on screen, whether WebGL or Canvas 2D drew it.
      const canvas = map.getContainer().querySelector("canvas.unbend-rectified") as HTMLCanvasElement;
      const ratio = canvas.width / canvas.clientWidth,
        ctx = new OffscreenCanvas(canvas.width, canvas.height).getContext("2d")!;
      ctx.drawImage(canvas, 0, 0);
      const p = map.latLngToContainerPoint(at);
      const red = (dx: number, dy: number) =>
        ctx.getImageData(Math.floor((p.x + dx) * ratio), Math.floor((p.y + dy) * ratio), 1, 1).data[0]!;
      return { centre: red(0, 0), around: [red(16, 0), red(-16, 0), red(0, 16), red(0, -16)] };
    },
    { i, zoom },
  );
}

/** The page without WebGL 2 (as a browser without a GPU that no longer falls back to software WebGL): the layer draws by Canvas 2D. */
async function noWebGl(page: Page) {
  await page.addInitScript(() => {
    const get = HTMLCanvasElement.prototype.getContext as (this: HTMLCanvasElement, ...a: unknown[]) => unknown;
    (HTMLCanvasElement.prototype as unknown as { getContext: unknown }).getContext = function (
      this: HTMLCanvasElement,
      type: string,
      ...rest: unknown[]
    ) {
      return type === "webgl2" ? null : get.call(this, type, ...rest);
    };
  });
}

/** The Chukchi sample with its strip replaced by white squares at its targets (the same size, so the frame stays), or all white. */
async function dotsStrip(page: Page, white = false) {
  await page.goto("/?sample=chukchi");
  await expect(page.locator("#controls-table tbody tr")).toHaveCount(9);
  await settled(page);
  const { width, height, targets } = await stripOf(page);
  const buffer = greyPng(width, height, (y, out) => {
    out.fill(white ? 255 : 0);
    for (const [c, r] of targets)
      if (Math.abs(y - r) <= (DOT - 1) / 2)
        for (let x = Math.round(c) - (DOT - 1) / 2; x <= Math.round(c) + (DOT - 1) / 2; x++) out[x] = 255;
  });
  await page.locator("#open-strip-image").setInputFiles({ name: "dots.png", mimeType: "image/png", buffer });
  await expect(page.locator("#tool-status")).toContainText(`Opened dots.png (${width} x ${height} pixels)`);
  await settled(page);
  await expect
    .poll(() => page.evaluate(() => (window as unknown as { unbend: Any }).unbend.mapPane.rectified.stats.triangles))
    .toBeGreaterThan(0);
  return targets.length;
}

const renderer = (page: Page) =>
  page.evaluate(() => (window as unknown as { unbend: Any }).unbend.mapPane.rectified.stats.renderer as string);

for (const drawer of ["webgl", "2d"] as const)
  test(`the rectified strip (${drawer}) puts each target's dot where the fit projects the target, and hatches the extrapolated ends`, async ({
    page,
  }) => {
    if (drawer === "2d") await noWebGl(page);
    const n = await dotsStrip(page);
    expect(await renderer(page)).toBe(drawer);
    for (let i = 0; i < n; i += 5) {
      const { centre, around } = await lookAt(page, i);
      expect(centre, `target ${i}: its dot under its projection`).toBeGreaterThan(200);
      for (const a of around) expect(a, `target ${i}: black 16 px from its projection`).toBeLessThan(60);
    }
    await expect(page.locator(".unbend-rectified-legend")).toContainText(
      "hatched: beyond the end controls (extrapolated)",
    );
    await expect(page.locator(".unbend-rectified-legend")).toBeVisible();
  });

/**
 * Pixels of the rectified canvas left transparent between white ones of a white strip (within 2 px
 * on both sides, across or down): a seam between triangles.
 */
const seams = (page: Page) =>
  page.evaluate(() => {
    const map = (window as unknown as { unbend: Any }).unbend.mapPane.map;
    const canvas = map.getContainer().querySelector("canvas.unbend-rectified") as HTMLCanvasElement;
    const ctx = new OffscreenCanvas(canvas.width, canvas.height).getContext("2d")!;
    ctx.drawImage(canvas, 0, 0);
    const { width: w, height: h, data } = ctx.getImageData(0, 0, canvas.width, canvas.height);
    // The strip's white within 2 px that way (the outline's band and the hatching's lines are dark).
    const white = (x: number, y: number, dx: number, dy: number) => {
      for (let k = 1; k <= 2; k++) {
        const i = 4 * ((y + k * dy) * w + x + k * dx);
        if (data[i + 3]! > 0 && data[i]! > 200) return true;
      }
      return false;
    };
    let holes = 0,
      drawn = 0;
    for (let y = 2; y < h - 2; y++)
      for (let x = 2; x < w - 2; x++) {
        if (data[4 * (y * w + x) + 3]! > 0) {
          drawn++;
          continue;
        }
        if ((white(x, y, -1, 0) && white(x, y, 1, 0)) || (white(x, y, 0, -1) && white(x, y, 0, 1))) holes++;
      }
    return { holes, drawn };
  });

for (const drawer of ["webgl", "2d"] as const)
  test(`no seam shows between the triangles (${drawer}), at rest or in a drag's frames (a white strip, drawn whole)`, async ({
    page,
  }) => {
    if (drawer === "2d") await noWebGl(page);
    await dotsStrip(page, true);
    expect(await renderer(page)).toBe(drawer);
    const c = page.getByRole("button", { name: "control C7 on the map" });
    const box = (await c.boundingBox())!;
    // At rest, zoomed in on C7 (the triangles are small there) and as the sample opens.
    const atRest = await seams(page);
    expect(atRest.drawn).toBeGreaterThan(10_000);
    expect(atRest.holes).toBe(0);
    await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
    await page.mouse.down();
    // 3 km a frame, 18 km in all: held at the full fit's weights the arc path folded its far range
    // over itself from the second frame on (holes where the outline crossed itself); the quick fit
    // now leaves those choices once it strays from the full fit's k and crab (fitting.ts, strayed).
    for (let k = 1; k <= 6; k++) {
      await page.mouse.move(box.x + box.width / 2 + 4 * k, box.y + box.height / 2 + 3 * k);
      await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => r(undefined))));
      const s = await seams(page);
      expect(s.holes, `drag frame ${k}`).toBe(0);
    }
    await page.mouse.up();
  });

test("the rectified strip follows a dragged control, and the drop draws it exact", async ({ page }) => {
  await dotsStrip(page);
  const c = page.getByRole("button", { name: "control C7 on the map" });
  const box = (await c.boundingBox())!;
  const stats = () =>
    page.evaluate(
      () =>
        (window as unknown as { unbend: Any }).unbend.mapPane.rectified.stats as {
          triangles: number;
          tolerance: number;
        },
    );
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  await page.mouse.down();
  const seen: { triangles: number; tolerance: number }[] = [];
  for (let k = 1; k <= 10; k++) {
    await page.mouse.move(box.x + box.width / 2 + 3 * k, box.y + box.height / 2 + 2 * k);
    await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => r(undefined))));
    seen.push(await stats());
  }
  await page.mouse.up();
  await settled(page);
  // While dragging: redrawn through each quick fit (the mesh changes with it), at the drag's tolerance; exact after the drop.
  expect(new Set(seen.map((s) => s.triangles)).size).toBeGreaterThan(1);
  expect(seen.every((s) => s.tolerance === 1 && s.triangles > 0)).toBe(true);
  await expect.poll(async () => (await stats()).tolerance).toBe(0.25);
  // The dots are where the new fit projects the targets.
  for (const i of [3, 17, 30]) {
    const { centre } = await lookAt(page, i);
    expect(centre, `target ${i} after the drag`).toBeGreaterThan(200);
  }
});

test("the rectified strip's box, R and its opacity are kept over a reload", async ({ page }) => {
  await dotsStrip(page);
  const box = page.locator("#show-rectified"),
    canvas = page.locator("#map-pane canvas.unbend-rectified");
  await expect(box).toBeChecked();
  await page.locator("#rectified-opacity").fill("40");
  await expect(canvas).toHaveCSS("opacity", "0.4");
  await page.locator("#map-pane").click({ position: { x: 5, y: 200 } });
  await page.keyboard.press("r");
  await expect(box).not.toBeChecked();
  await expect(page.locator(".unbend-rectified-legend")).toBeHidden();
  await kept(page);
  await page.reload();
  await settled(page);
  await expect(box).not.toBeChecked();
  await expect(page.locator("#rectified-opacity")).toHaveValue("40");
  await page.keyboard.press("r");
  await expect(box).toBeChecked();
  await expect(canvas).toHaveCSS("opacity", "0.4");
  await expect
    .poll(() => page.evaluate(() => (window as unknown as { unbend: Any }).unbend.mapPane.rectified.stats.triangles))
    .toBeGreaterThan(0);
  await page.keyboard.press("?");
  await expect(page.locator("#shortcuts")).toContainText("show or hide the rectified strip");
});

// The same strip on a geographic map: the sample's km read as EPSG:3413 metres / 1000 off a point
// near 75 N, 160 W (proj4 here, in the test), no tiles; web Mercator at zoom 10 is about 1.3 screen
// pixels a strip pixel there.
test("on a geographic map (EPSG:3413, web Mercator), each target's dot is under its projection", async ({ page }) => {
  const n = await dotsStrip(page);
  const controls = await page.evaluate(
    () => (window as unknown as { unbend: Any }).unbend.history.current.controls as { map: [number, number] }[],
  );
  const stere = "+proj=stere +lat_0=90 +lat_ts=70 +lon_0=-45 +x_0=0 +y_0=0 +datum=WGS84 +units=m +no_defs";
  const lonLat = controls.map((c) => proj4(stere, "EPSG:4326", [-2.2e6 + 1000 * c.map[0], -0.2e6 + 1000 * c.map[1]]));
  await page.evaluate((lonLat) => {
    (window as unknown as { unbend: Any }).unbend.history.run("geographic", (p: Any) => ({
      ...p,
      controls: p.controls.map((c: Any, i: number) => ({ ...c, map: lonLat[i] })),
      targets: p.targets.map(({ truth: _t, ...t }: Any) => t),
      map: { kind: "geographic", crs: "EPSG:3413", tiles: { url: "", attribution: "" } },
    }));
  }, lonLat);
  await expect(page.locator("#map-pane")).toHaveAttribute("aria-label", "map (lon/lat)");
  await settled(page);
  await expect
    .poll(() => page.evaluate(() => (window as unknown as { unbend: Any }).unbend.mapPane.rectified.stats.triangles))
    .toBeGreaterThan(0);
  for (let i = 0; i < n; i += 7) {
    const { centre, around } = await lookAt(page, i, 10);
    expect(centre, `target ${i}: its dot under its projection`).toBeGreaterThan(200);
    for (const a of around) expect(a, `target ${i}: black 16 px from its projection`).toBeLessThan(60);
  }
});
