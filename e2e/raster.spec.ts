import type { Page } from "@playwright/test";
import { expect, kept, openLing, test } from "./fixtures";
import { png } from "./image-files";

type Rgba = [number, number, number, number];
interface AppWindow {
  unbend: {
    mapPane: { map: L.Map };
    history: {
      current: { map: { raster?: { bounds: number[]; key?: string; src?: string } } };
      run(label: string, f: (p: unknown) => unknown): void;
    };
  };
}

/** The raster pixel drawn at (lat, lng) on the map pane, read from the image layer's tile canvas there; null when none covers it. */
function rasterAt(page: Page, lat: number, lng: number): Promise<Rgba | null> {
  return page.evaluate(
    ({ lat, lng }) => {
      const map = (window as unknown as AppWindow).unbend.mapPane.map;
      const p = map.latLngToContainerPoint([lat, lng]),
        box = map.getContainer().getBoundingClientRect();
      const x = box.left + p.x,
        y = box.top + p.y;
      for (const c of [
        ...map.getContainer().querySelectorAll<HTMLCanvasElement>(".unbend-image-layer canvas.leaflet-tile-loaded"),
      ].reverse()) {
        const r = c.getBoundingClientRect();
        if (x < r.left || x >= r.right || y < r.top || y >= r.bottom) continue;
        const d = c
          .getContext("2d")!
          .getImageData(
            Math.floor(((x - r.left) * c.width) / r.width),
            Math.floor(((y - r.top) * c.height) / r.height),
            1,
            1,
          ).data;
        return [d[0]!, d[1]!, d[2]!, d[3]!] as Rgba;
      }
      return null;
    },
    { lat, lng },
  );
}

const projectJson = (page: Page) =>
  page.evaluate(() => JSON.stringify((window as unknown as AppWindow).unbend.history.current));
const bounds = (page: Page) =>
  page.evaluate(() => (window as unknown as AppWindow).unbend.history.current.map.raster?.bounds);

/** 40 x 20: the top half (rows 0-9) green, the bottom red; the right half (cols 20-39) with blue added. */
const QUARTERS = png(40, 20, (c, r) => [r < 10 ? 0 : 220, r < 10 ? 200 : 0, c < 20 ? 0 : 200]);
const GREEN: Rgba = [0, 200, 0, 255],
  GREEN_BLUE: Rgba = [0, 200, 200, 255],
  RED: Rgba = [220, 0, 0, 255],
  RED_BLUE: Rgba = [220, 0, 200, 255];

/** An empty project on a geographic map with no tiles, viewing 68-72N, 172-158W. */
async function geographic(page: Page, raster?: object): Promise<void> {
  await page.evaluate((raster) => {
    const app = (window as unknown as AppWindow).unbend;
    app.history.run("geographic", (p) => ({
      ...(p as object),
      controls: [],
      targets: [],
      map: { kind: "geographic", crs: "", tiles: { url: "", attribution: "" }, ...(raster ? { raster } : {}) },
    }));
  }, raster);
  await expect(page.locator("#map-pane")).toHaveAttribute("aria-label", "map (lon/lat)");
  await page.evaluate(() =>
    (window as unknown as AppWindow).unbend.mapPane.map.fitBounds(
      [
        [68, -172],
        [72, -158],
      ],
      { animate: false },
    ),
  );
}

/** Centre the map pane at (lat, lng) at `zoom` (no animation). */
const view = (page: Page, lat: number, lng: number, zoom: number) =>
  page.evaluate(
    ({ lat, lng, zoom }) =>
      (window as unknown as AppWindow).unbend.mapPane.map.setView([lat, lng], zoom, { animate: false }),
    { lat, lng, zoom },
  );

async function setBound(page: Page, name: string, value: string): Promise<void> {
  await page.locator(`#raster-${name}`).fill(value);
  await page.locator(`#raster-${name}`).press("Tab");
}

test.beforeEach(({ page }) => openLing(page));

test("a PNG opened on a geographic map becomes its raster, placed by four bounds, each undoable; its pixels land at their lon/lat", async ({
  page,
}) => {
  await geographic(page);
  await expect(page.locator("#raster-bounds")).toBeHidden();
  await page
    .locator("#open-map-image")
    .setInputFiles({ name: "quarters.png", mimeType: "image/png", buffer: QUARTERS });
  await expect(page.locator("#tool-status")).toContainText("Opened quarters.png (40 x 20 pixels) as the map's raster");
  await expect(page.locator("#raster-bounds")).toBeVisible();
  // The view's bounds to start with, in the fields.
  const start = (await bounds(page))!;
  expect(start[0]).toBeLessThanOrEqual(-172);
  expect(start[1]).toBeLessThanOrEqual(68);
  await expect(page.locator("#raster-west")).toHaveValue(String(start[0]));
  for (const [name, value] of [
    ["west", "-170"],
    ["south", "69"],
    ["east", "-160"],
    ["north", "71"],
  ])
    await setBound(page, name!, value!);
  expect(await bounds(page)).toEqual([-170, 69, -160, 71]);
  // Zoomed in on 70N, 165W (the raster about 2100 px tall): the middle row (70N) and column (165W) land where they belong,
  // to a few pixels (one affine through the corners would put 70N 1.2% of the raster's height, ~25 px, off).
  await view(page, 70, -165, 9);
  const d = 0.004; // about 5 px in lat, 1.5 px in lon at this zoom
  await expect.poll(() => rasterAt(page, 70 + d, -165 - d)).toEqual(GREEN);
  await expect.poll(() => rasterAt(page, 70 + d, -165 + d)).toEqual(GREEN_BLUE);
  await expect.poll(() => rasterAt(page, 70 - d, -165 - d)).toEqual(RED);
  await expect.poll(() => rasterAt(page, 70 - d, -165 + d)).toEqual(RED_BLUE);
  // Row 5 (70.5N) is green.
  await view(page, 70.5, -165, 9);
  await expect.poll(() => rasterAt(page, 70.5, -165.3)).toEqual(GREEN);
  // Undo takes back the north bound, then the east.
  await page.locator("#map-pane").click({ position: { x: 5, y: 5 } });
  await page.keyboard.press("Control+z");
  expect((await bounds(page))![3]).toBe(start[3]);
  await expect(page.locator("#raster-north")).toHaveValue(String(start[3]));
  await page.keyboard.press("Control+z");
  expect(await bounds(page)).toEqual([-170, 69, start[2], start[3]]);
});

test("a bad bound is refused next to its field and the project is unchanged", async ({ page }) => {
  await geographic(page);
  await page
    .locator("#open-map-image")
    .setInputFiles({ name: "quarters.png", mimeType: "image/png", buffer: QUARTERS });
  await expect(page.locator("#raster-bounds")).toBeVisible();
  const before = await projectJson(page);
  await setBound(page, "north", "90");
  await expect(page.locator("#raster-north-problem")).toContainText("within ±85.05");
  await setBound(page, "east", "-179.5");
  await expect(page.locator("#raster-east-problem")).toContainText("must be east of the west bound");
  await expect(page.locator("#raster-north-problem")).toHaveText("");
  await page.locator("#raster-south").fill("");
  await page.locator("#raster-south").press("Tab");
  await expect(page.locator("#raster-south-problem")).toContainText("finite number");
  expect(await projectJson(page)).toBe(before);
});

test("after a reload an opened raster is drawn again from the browser's storage; a bundled one (src) is fetched and drawn", async ({
  page,
}) => {
  await geographic(page);
  await page
    .locator("#open-map-image")
    .setInputFiles({ name: "quarters.png", mimeType: "image/png", buffer: QUARTERS });
  await expect(page.locator("#raster-bounds")).toBeVisible();
  await kept(page);
  await page.reload();
  await expect(page.locator("#raster-bounds")).toBeVisible();
  await expect(page.locator("#map-pane .unbend-image-layer canvas").first()).toBeAttached();
  await expect(page.locator("#map-pane .unbend-image-status")).toBeHidden();
  // The view came back with it: the raster's north-west quarter is green, its south-east red and blue.
  const [w, s, e, n] = await page.evaluate(
    () =>
      (window as unknown as { unbend: { history: { current: { map: { raster: { bounds: number[] } } } } } }).unbend
        .history.current.map.raster.bounds,
  );
  await expect.poll(() => rasterAt(page, n! - 0.25 * (n! - s!), w! + 0.25 * (e! - w!))).toEqual(GREEN);
  await expect.poll(() => rasterAt(page, s! + 0.25 * (n! - s!), e! - 0.25 * (e! - w!))).toEqual(RED_BLUE);
  // A raster with a URL: fetched from the page's origin (answered here) and drawn through the pyramid.
  await page.route("**/samples/test-raster.png", (route) =>
    route.fulfill({ status: 200, contentType: "image/png", body: QUARTERS }),
  );
  await geographic(page, {
    name: "test-raster.png",
    width: 40,
    height: 20,
    src: "samples/test-raster.png",
    bounds: [-170, 69, -160, 71],
  });
  await expect(page.locator("#map-pane .unbend-image-status")).toBeHidden();
  await view(page, 70.5, -165, 9);
  await expect.poll(() => rasterAt(page, 70.5, -165.3)).toEqual(GREEN);
  await expect.poll(() => rasterAt(page, 70.5, -164.7)).toEqual(GREEN_BLUE);
});

test("a world file in degrees dropped with the image places the raster", async ({ page }) => {
  await geographic(page);
  // 0.25 degree per column, 0.1 per row; pixel (0, 0)'s centre at (-169.875, 70.95): bounds -170, 69, -160, 71.
  const wld = "0.25\n0\n0\n-0.1\n-169.875\n70.95\n";
  await page.locator("#open-map-image").setInputFiles([
    { name: "quarters.png", mimeType: "image/png", buffer: QUARTERS },
    { name: "quarters.pgw", mimeType: "text/plain", buffer: Buffer.from(wld) },
  ]);
  await expect(page.locator("#tool-status")).toContainText("Placed by quarters.pgw");
  const b = (await bounds(page))!;
  [-170, 69, -160, 71].forEach((v, i) => expect(b[i]).toBeCloseTo(v, 9));
});

test("at a low zoom a tall raster is drawn in web Mercator bands with no seam between them, rows where their latitudes belong", async ({
  page,
}) => {
  // 10 x 80, each row a grey of its own (row r = 40 + 2r): rows 0.5 degree apart, 80N down to 40N.
  const rows = png(10, 80, (_c, r) => [40 + 2 * r, 40 + 2 * r, 40 + 2 * r]);
  await page.route("**/samples/tall.png", (route) =>
    route.fulfill({ status: 200, contentType: "image/png", body: rows }),
  );
  await geographic(page, {
    name: "tall.png",
    width: 10,
    height: 80,
    src: "samples/tall.png",
    bounds: [-140, 40, -120, 80],
  });
  await view(page, 62, -130, 2);
  // Every screen row down the middle column is opaque (no gap where two bands meet)...
  await expect
    .poll(() =>
      page.evaluate(() => {
        const map = (window as unknown as AppWindow).unbend.mapPane.map;
        const top = map.latLngToContainerPoint([79.5, -130]).y,
          bottom = map.latLngToContainerPoint([40.5, -130]).y;
        const x = map.latLngToContainerPoint([60, -130]).x,
          box = map.getContainer().getBoundingClientRect();
        const tiles = [
          ...map.getContainer().querySelectorAll<HTMLCanvasElement>(".unbend-image-layer canvas.leaflet-tile-loaded"),
        ];
        if (!tiles.length) return -1;
        let gaps = 0;
        for (let y = Math.ceil(top); y <= bottom; y++) {
          const X = box.left + x,
            Y = box.top + y;
          const c = tiles.find((t) => {
            const r = t.getBoundingClientRect();
            return X >= r.left && X < r.right && Y >= r.top && Y < r.bottom;
          });
          if (!c) return -1;
          const r = c.getBoundingClientRect();
          const a = c
            .getContext("2d")!
            .getImageData(
              Math.floor(((X - r.left) * c.width) / r.width),
              Math.floor(((Y - r.top) * c.height) / r.height),
              1,
              1,
            ).data[3]!;
          if (a !== 255) gaps++;
        }
        return gaps;
      }),
    )
    .toBe(0);
  // ...and each sampled row's grey is the row of its latitude (the middle of a half-degree row).
  for (const r of [3, 20, 41, 77]) {
    const lat = 80 - 0.5 * (r + 0.5),
      grey = 40 + 2 * r;
    await expect.poll(async () => (await rasterAt(page, lat, -130))?.slice(0, 3)).toEqual([grey, grey, grey]);
  }
});
