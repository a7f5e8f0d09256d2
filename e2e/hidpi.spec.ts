import type { Page } from "@playwright/test";
import { expect, test } from "./fixtures";
import { png } from "./image-files";

/** 512 x 64, columns alternating black and white: any resampling to fewer pixels turns it grey. */
const STRIPES = png(512, 64, (c) => (c % 2 ? [255, 255, 255] : [0, 0, 0]));

/**
 * The strip image at half a CSS pixel per image pixel, and the strip tiles' backing-store widths
 * and the largest number of adjacent device pixels along the image's middle row that jump by
 * more than 200 (black to white).
 */
async function stripesDrawn(page: Page): Promise<{ widths: number[]; jumps: number }> {
  await page.goto("/");
  await expect(page.locator("#targets-table tbody tr")).toHaveCount(5);
  await page
    .locator("#open-strip-image")
    .setInputFiles({ name: "stripes.png", mimeType: "image/png", buffer: STRIPES });
  await expect(page.locator("#tool-status")).toContainText("Opened stripes.png");
  await page.evaluate(() =>
    (window as unknown as { unbend: { strip: { map: L.Map } } }).unbend.strip.map.setView([-32, 256], -1, {
      animate: false,
    }),
  );
  const measure = () =>
    page.evaluate(() => {
      const map = (window as unknown as { unbend: { strip: { map: L.Map } } }).unbend.strip.map;
      const tiles = [
        ...map.getContainer().querySelectorAll<HTMLCanvasElement>(".unbend-image-layer canvas.leaflet-tile-loaded"),
      ];
      const mid = map.latLngToContainerPoint([-32, 256]),
        box = map.getContainer().getBoundingClientRect();
      const y = box.top + mid.y;
      let jumps = 0;
      let seen = 0;
      for (const c of tiles) {
        const r = c.getBoundingClientRect();
        // This zoom's tiles only (256 CSS pixels on screen), not the last zoom's, scaled, on their way out.
        if (y < r.top || y >= r.bottom || Math.abs(r.width - 256) > 0.5) continue;
        seen++;
        const row = Math.floor(((y - r.top) * c.height) / r.height);
        const d = c.getContext("2d")!.getImageData(0, row, c.width, 1).data;
        let n = 0;
        for (let i = 4; i < d.length; i += 4)
          if (d[i + 3]! > 0 && d[i - 1]! > 0 && Math.abs(d[i]! - d[i - 4]!) > 200) n++;
        jumps = Math.max(jumps, n);
      }
      return {
        widths: [
          ...new Set(tiles.filter((c) => Math.abs(c.getBoundingClientRect().width - 256) <= 0.5).map((c) => c.width)),
        ],
        jumps,
        seen,
      };
    });
  await expect.poll(async () => (await measure()).seen).toBeGreaterThan(0);
  const { widths, jumps } = await measure();
  return { widths, jumps };
}

test.describe("on a high-DPI screen (2 device pixels a CSS pixel)", () => {
  test.use({ deviceScaleFactor: 2 });
  test("image tiles are drawn at the device's resolution: single-pixel columns stay sharp at half a CSS pixel each", async ({
    page,
  }) => {
    const { widths, jumps } = await stripesDrawn(page);
    expect(widths).toEqual([512]);
    expect(jumps).toBeGreaterThan(100);
  });
});

test("on a 1x screen the same view shows the next pyramid level (grey: two columns a pixel)", async ({ page }) => {
  const { widths, jumps } = await stripesDrawn(page);
  expect(widths).toEqual([256]);
  expect(jumps).toBe(0);
});
