import type { Page } from "@playwright/test";
import { expect, openLing, test } from "./fixtures";

/** A 1x1 grey PNG, served for every tile: tiles come from this test, never the network. */
const TILE_PNG = Buffer.from(
  "iVBORw0KGgoAAAANSUhEUgAAAAEAAAABCAAAAAA6fptVAAAACklEQVR4nGNoAAAAggCBd81ytgAAAABJRU5ErkJggg==",
  "base64",
);

interface AppWindow {
  unbend: { history: { run(label: string, f: (p: unknown) => unknown): void } };
}

/** Answer every request under /tiles/ (at any host) with the PNG; the URLs asked for. */
async function serveTiles(page: Page): Promise<string[]> {
  const served: string[] = [];
  await page.route("**/tiles/**", (route) => {
    served.push(route.request().url());
    return route.fulfill({ status: 200, contentType: "image/png", body: TILE_PNG });
  });
  return served;
}

/** An empty geographic project with these tiles, as a project file or the console would set it. */
const geographicWith = (page: Page, url: string) =>
  page.evaluate((url) => {
    (window as unknown as AppWindow).unbend.history.run("geographic", (p) => ({
      ...(p as object),
      controls: [],
      targets: [],
      map: { kind: "geographic", crs: "", tiles: { url, attribution: "local tiles" } },
    }));
  }, url);

/** Tile images that loaded (the tile layer's container has the class; Leaflet marks each loaded tile). */
const loadedTiles = (page: Page) =>
  page
    .locator("#map-pane .unbend-tiles img.leaflet-tile-loaded")
    .evaluateAll((imgs) => imgs.filter((i) => (i as HTMLImageElement).naturalWidth > 0).length);

test.beforeEach(({ page }) => openLing(page));

for (const host of ["localhost", "127.0.0.1"]) {
  test(`tiles from an http:// server on ${host} at another port show (the CSP allows them)`, async ({ page }) => {
    const served = await serveTiles(page);
    // Another origin than the page's own ('self'): a different host name or port.
    const port = Number(new URL(page.url()).port) + 1;
    await geographicWith(page, `http://${host}:${port}/tiles/{z}/{x}/{y}.png`);
    await expect(page.locator("#map-pane")).toHaveAttribute("aria-label", "map (lon/lat)");
    await expect.poll(() => served.length).toBeGreaterThan(0);
    expect(served.every((u) => u.startsWith(`http://${host}:${port}/tiles/`))).toBe(true);
    await expect.poll(() => loadedTiles(page)).toBeGreaterThan(0);
    await expect(page.locator("#map-pane .unbend-tile-notice")).toHaveCount(0);
    await expect(page.locator("#tile-url-problem")).toHaveText("");
  });
}

test("an http:// tile server elsewhere is refused as typed, saying https is needed except on localhost", async ({
  page,
}) => {
  const served = await serveTiles(page);
  const local = `http://localhost:${new URL(page.url()).port}/tiles/{z}/{x}/{y}.png`;
  await geographicWith(page, local);
  await expect(page.locator("#map-pane")).toHaveAttribute("aria-label", "map (lon/lat)");
  await expect.poll(() => served.length).toBeGreaterThan(0);
  const field = page.locator("#tile-url");
  await expect(field).toHaveValue(local);
  await field.fill("http://tiles.example.org/tiles/{z}/{x}/{y}.png");
  await field.press("Tab");
  const problem = page.locator("#tile-url-problem");
  await expect(problem).toContainText(
    "tiles over http:// are shown only from this computer (http://localhost or http://127.0.0.1, any port)",
  );
  await expect(problem).toContainText(
    "blocks images from tiles.example.org over http://, so use its https:// address; nothing changed.",
  );
  // Text, not markup.
  expect(await problem.evaluate((e) => e.children.length)).toBe(0);
  // Nothing changed: the project keeps its local tiles.
  const url = await page.evaluate(
    () =>
      (window as unknown as { unbend: { history: { current: { map: { tiles?: { url: string } } } } } }).unbend.history
        .current.map.tiles?.url,
  );
  expect(url).toBe(local);
  expect(served.some((u) => u.includes("example.org"))).toBe(false);
  // Back to a server on this computer: taken.
  await field.fill(local.replace("localhost", "127.0.0.1"));
  await field.press("Tab");
  await expect(problem).toHaveText("");
});

test("a project whose tiles are http:// from elsewhere opens, and the map says why they are not shown", async ({
  page,
}) => {
  const served = await serveTiles(page);
  await geographicWith(page, "http://tiles.example.org/tiles/{z}/{x}/{y}.png");
  await expect(page.locator("#map-pane")).toHaveAttribute("aria-label", "map (lon/lat)");
  const notice = page.locator("#map-pane .unbend-tile-notice");
  await expect(notice).toContainText("No tiles: tiles over http:// are shown only from this computer");
  await expect(notice).toContainText("blocks images from tiles.example.org over http://");
  await expect(page.locator("#map-pane .unbend-tiles")).toHaveCount(0);
  // The graticule stands in for the tiles, as with no tiles at all.
  await expect(page.locator("#map-pane .unbend-grid-label").first()).toContainText(/lon|lat/);
  expect(served).toEqual([]);
});
