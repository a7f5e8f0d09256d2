import type { Page } from "@playwright/test";
import { expect, openLing, test } from "./fixtures";
import { greyPng, png } from "./image-files";

/** A person's own scan and map, at the sizes of issue 12 item 9: a 20,000 x 4,000 strip, a 2,000 x 1,500 map. */
const STRIP = { width: 20_000, height: 4_000 },
  MAP = { width: 2_000, height: 1_500 };
/** The map image's world file: 0.05 units a pixel, north up, covering the sample's controls (X 0..83, Y -6..10). */
const MAP_WORLD = [0.05, 0, 0, -0.05, -10, 30];
/** Decoding and building the pyramid of an 80-megapixel strip on a loaded 2-core machine. */
const OPEN_TIMEOUT = 60_000;
/** Pointer moves in the drag, and the first ones left out of the figures (JIT warm-up). */
const MOVES = 60,
  WARM_UP = 5;

type App = {
  unbend: {
    drawTimes: number[];
    history: { run(label: string, f: (p: unknown) => unknown): void; current: { controls: unknown } };
  };
};

const file = (name: string, mimeType: string, buffer: Buffer) => ({ name, mimeType, buffer });

/** The targets table as text, one array of cells per row. */
const targetRows = (page: Page) =>
  page
    .locator("#targets-table tbody tr")
    .evaluateAll((rows) => rows.map((r) => Array.from(r.querySelectorAll("td"), (td) => td.textContent ?? "")));

const mapControlC = (page: Page) =>
  page.evaluate(() => {
    const p = (window as unknown as App).unbend.history.current as unknown as {
      controls: { id: string; map: [number, number] }[];
    };
    return p.controls.find((c) => c.id === "C")!.map;
  });

test("dragging a control over the person's own strip and map images with 10,000 targets (timings logged, not asserted)", async ({
  page,
}) => {
  test.setTimeout(180_000);
  await openLing(page);
  // Cheap to make: stripes by row and column, deflate level 1 (a few MB).
  const strip = greyPng(STRIP.width, STRIP.height, (y, out) => {
    for (let x = 0; x < out.length; x++) out[x] = ((x >> 6) + (y >> 6)) & 1 ? 90 : 170;
  });
  await page.locator("#open-strip-image").setInputFiles(file("own-strip.png", "image/png", strip));
  await expect(page.locator("#tool-status")).toContainText(`Opened own-strip.png (20000 x 4000 pixels)`, {
    timeout: OPEN_TIMEOUT,
  });
  const map = png(MAP.width, MAP.height, (c, r) => (((c >> 5) + (r >> 5)) & 1 ? [200, 190, 150] : [90, 140, 200]));
  await page
    .locator("#open-map-image")
    .setInputFiles([
      file("own-map.png", "image/png", map),
      file("own-map.pgw", "text/plain", Buffer.from(MAP_WORLD.join("\n"))),
    ]);
  await expect(page.locator("#tool-status")).toContainText("Placed by own-map.pgw", { timeout: OPEN_TIMEOUT });
  await expect(page.locator("#strip-pane .unbend-image-layer canvas").first()).toBeAttached({ timeout: OPEN_TIMEOUT });
  await expect(page.locator("#map-pane .unbend-image-layer canvas").first()).toBeAttached({ timeout: OPEN_TIMEOUT });

  await page.evaluate(() => {
    let seed = 12345;
    const rand = () => (seed = (seed * 1103515245 + 12345) % 2147483648) / 2147483648;
    const targets = Array.from({ length: 10_000 }, (_, i) => ({
      id: `p${i}`,
      strip: [60 * rand(), 8 - 16 * rand()] as [number, number],
    }));
    (window as unknown as App).unbend.history.run("10,000 targets", (p) => ({ ...(p as object), targets }));
  });
  await expect(page.locator("#targets-table caption")).toContainText("the first 100 of 10000");
  const before = await targetRows(page),
    controlBefore = await mapControlC(page);
  const start = await page.evaluate(() => (window as unknown as App).unbend.drawTimes.length);
  const box = (await page.getByRole("button", { name: "control C on the map" }).boundingBox())!;
  const x = box.x + box.width / 2,
    y = box.y + box.height / 2;
  const frames: number[] = [],
    overlay: { triangles: number; ms: number; renderer: string }[] = [];
  // The frames in which the targets table was rewritten (text or attributes under its body).
  await page.evaluate(() => {
    const w = window as unknown as { tableFrames: number };
    w.tableFrames = 0;
    let seen = false;
    new MutationObserver(() => {
      if (seen) return;
      seen = true;
      w.tableFrames++;
      requestAnimationFrame(() => (seen = false));
    }).observe(document.querySelector("#targets-table tbody")!, {
      childList: true,
      subtree: true,
      characterData: true,
      attributes: true,
    });
  });
  await page.mouse.move(x, y);
  await page.mouse.down();
  for (let i = 1; i <= MOVES; i++) {
    const t0 = Date.now();
    await page.mouse.move(x + i, y - i);
    await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => r(undefined))));
    frames.push(Date.now() - t0);
    overlay.push(
      await page.evaluate(
        () =>
          (
            window as unknown as {
              unbend: { mapPane: { rectified: { stats: { triangles: number; ms: number; renderer: string } } } };
            }
          ).unbend.mapPane.rectified.stats,
      ),
    );
  }
  const tableFrames = await page.evaluate(() => (window as unknown as { tableFrames: number }).tableFrames);
  await page.mouse.up();
  const times = await page.evaluate(() => (window as unknown as App).unbend.drawTimes);
  const drag = times.slice(start + WARM_UP, start + MOVES).sort((a, b) => a - b);
  expect(drag.length).toBeGreaterThanOrEqual(40);
  const q = (xs: number[], f: number) => xs[Math.floor(f * (xs.length - 1))]!;
  const round = frames.slice(WARM_UP).sort((a, b) => a - b);
  console.log(
    `images 20000x4000 + 2000x1500, 10,000 targets: ${drag.length} redraws, median ${q(drag, 0.5).toFixed(1)} ms, ` +
      `p95 ${q(drag, 0.95).toFixed(1)} ms; pointer move to next frame median ${q(round, 0.5)} ms, p95 ${q(round, 0.95)} ms`,
  );
  // The table follows the drag live, but not every frame: rewriting its 100 rows each frame was the
  // page's largest layout cost (docs/performance.md, "Dragging over images"); about one frame in six.
  // The rectified strip is on (its default) and follows the drag: its share of each frame.
  const overlayMs = overlay
    .slice(WARM_UP)
    .map((o) => o.ms)
    .sort((a, b) => a - b);
  console.log(
    `rectified strip on (${overlay.at(-1)!.renderer}): ${q(overlayMs, 0.5).toFixed(1)} ms median, p95 ${q(overlayMs, 0.95).toFixed(1)} ms of each drag frame, ` +
      `${overlay.at(-1)!.triangles} triangles in the last`,
  );
  const redraws = times.length - start;
  console.log(`targets table rewritten in ${tableFrames} of ${redraws} drawn frames`);
  expect(tableFrames).toBeGreaterThan(0);
  expect(tableFrames).toBeLessThanOrEqual(Math.ceil(redraws / 6) + 1);
  // What must hold: the control moved on the map, and the targets followed.
  expect(await mapControlC(page)).not.toEqual(controlBefore);
  await expect.poll(() => targetRows(page)).not.toEqual(before);
});
