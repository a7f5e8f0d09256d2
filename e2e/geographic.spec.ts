import type { Page } from "@playwright/test";
import { expect, openLing, test } from "./fixtures";

/** A 1x1 grey PNG, served for every tile: tiles come from this test, never the network. */
const TILE_PNG = Buffer.from(
  "iVBORw0KGgoAAAANSUhEUgAAAAEAAAABCAAAAAA6fptVAAAACklEQVR4nGNoAAAAggCBd81ytgAAAABJRU5ErkJggg==",
  "base64",
);

/** Tiles at the page's own origin (the CSP allows 'self'), answered by the route below. */
async function localTiles(page: Page): Promise<{ url: string; served: string[] }> {
  const served: string[] = [];
  await page.route("**/tiles/**", (route) => {
    served.push(route.request().url());
    return route.fulfill({ status: 200, contentType: "image/png", body: TILE_PNG });
  });
  return { url: `${new URL(page.url()).origin}/tiles/{z}/{x}/{y}.png`, served };
}

/** The controls table as text, one array of cells per row, and its header. */
const controlRows = (page: Page) =>
  page
    .locator("#controls-table tbody tr")
    .evaluateAll((rows) => rows.map((r) => Array.from(r.querySelectorAll("td"), (td) => td.textContent ?? "")));
const controlHeader = (page: Page) => page.locator("#controls-table thead th").allTextContents();

interface AppWindow {
  unbend: {
    history: {
      current: { controls: { map: [number, number] }[] };
      run(label: string, f: (p: unknown) => unknown): void;
    };
  };
}

test.beforeEach(({ page }) => openLing(page));

test("a planar map with controls is not switched to geographic silently; 'switch and remove them' does it, undoably", async ({
  page,
}) => {
  const tiles = await localTiles(page);
  // The radio goes back to planar at once: click, not check.
  await page.locator("#map-kind-geographic").click();
  await expect(page.locator("#map-setup-problem")).toContainText("5 controls and 5 true positions in 1/4 inch");
  await expect(page.locator("#map-kind-planar")).toBeChecked();
  await expect(page.locator("#controls-table tbody tr")).toHaveCount(5);
  await expect(page.locator("#map-pane")).toHaveAttribute("aria-label", "map (X east, Y north)");
  // Bad tile URLs are refused next to the field.
  await page.locator("#tile-url").fill("javascript:alert(1)/{z}/{x}/{y}");
  await page.locator("#tile-url").press("Tab");
  await expect(page.locator("#tile-url-problem")).toContainText("should start with http:// or https://");
  await page.locator("#tile-url").fill(tiles.url);
  await page.locator("#tile-url").press("Tab");
  await expect(page.locator("#tile-url-problem")).toHaveText("");
  await page.locator("#map-switch-clearing").click();
  await expect(page.locator("#map-pane")).toHaveAttribute("aria-label", "map (lon/lat)");
  await expect(page.locator("#controls-table tbody tr")).toHaveCount(0);
  await expect(page.locator("#map-pane .leaflet-control-attribution")).toContainText("© OpenStreetMap contributors");
  await expect.poll(() => tiles.served.length).toBeGreaterThan(0);
  await expect(page.locator("#map-projection")).toContainText("local azimuthal equidistant");
  // Undo puts the planar map and its controls back.
  await page.keyboard.press("Control+z");
  await expect(page.locator("#map-pane")).toHaveAttribute("aria-label", "map (X east, Y north)");
  await expect(page.locator("#controls-table tbody tr")).toHaveCount(5);
  await expect(page.locator("#map-kind-planar")).toBeChecked();
});

test("on a geographic map: the CRS field takes EPSG:3413 and refuses EPSG:4326; control pairs get lon/lat", async ({
  page,
}) => {
  const tiles = await localTiles(page);
  // An empty project on a geographic map centred near the paper's site, then through the panel.
  await page.evaluate((url) => {
    const app = (window as unknown as AppWindow).unbend;
    app.history.run("geographic", (p) => ({
      ...(p as object),
      controls: [],
      targets: [],
      map: {
        kind: "geographic",
        crs: "",
        tiles: { url, attribution: "© OpenStreetMap contributors" },
        raster: undefined,
      },
    }));
  }, tiles.url);
  await expect(page.locator("#map-pane")).toHaveAttribute("aria-label", "map (lon/lat)");
  await expect(page.locator("#map-kind-geographic")).toBeChecked();
  const crs = page.locator("#map-crs");
  await crs.fill("EPSG:4326");
  await crs.press("Tab");
  await expect(page.locator("#map-crs-problem")).toContainText("EPSG:4326 is lon/lat, not a projected CRS");
  await expect(page.locator("#map-projection")).toContainText("local azimuthal equidistant");
  await crs.fill("EPSG:3413");
  await crs.press("Tab");
  await expect(page.locator("#map-crs-problem")).toHaveText("");
  await expect(page.locator("#map-projection")).toContainText("EPSG:3413 (+proj=stere");
  await expect(page.locator("#map-pane .leaflet-control-attribution")).toContainText("© OpenStreetMap contributors");
  await expect(page.locator("#map-pane .leaflet-control-scale")).toBeVisible();
  // Zoom the map to the Chukchi coast, then add three control pairs: strip first, then map.
  await page.evaluate(() =>
    (
      window as unknown as {
        unbend: { mapPane: { map: { setView(c: [number, number], z: number, o: object): void } } };
      }
    ).unbend.mapPane.map.setView([70.5, -163], 7, { animate: false }),
  );
  await page.keyboard.press("p");
  const strip = (await page.locator("#strip-pane").boundingBox())!,
    map = (await page.locator("#map-pane").boundingBox())!;
  for (let i = 0; i < 3; i++) {
    await page.mouse.click(strip.x + strip.width * (0.25 + 0.25 * i), strip.y + strip.height * 0.5);
    await page.mouse.click(map.x + map.width * (0.25 + 0.25 * i), map.y + map.height * (0.5 - 0.05 * i));
    await expect(page.locator("#controls-table tbody tr")).toHaveCount(i + 1);
  }
  expect(await controlHeader(page)).toEqual(expect.arrayContaining(["lon", "lat", "X", "Y"]));
  const header = await controlHeader(page);
  const rows = await controlRows(page);
  const given = await page.evaluate(() =>
    (window as unknown as AppWindow).unbend.history.current.controls.map((c) => c.map),
  );
  rows.forEach((cells, i) => {
    const lon = Number(cells[header.indexOf("lon")]),
      lat = Number(cells[header.indexOf("lat")]);
    expect(Math.abs(lon - given[i]![0])).toBeLessThan(1e-5);
    expect(Math.abs(lat - given[i]![1])).toBeLessThan(1e-5);
    // Near the view's centre (70.5 N, 163 W) at zoom 7: within a few degrees.
    expect(Math.abs(lon + 163)).toBeLessThan(4);
    expect(Math.abs(lat - 70.5)).toBeLessThan(2);
    // EPSG:3413 puts the Chukchi coast at about X -1.9e6, Y 0.9e6 metres.
    expect(Number(cells[header.indexOf("X")])).toBeLessThan(-1.5e6);
    expect(Number(cells[header.indexOf("Y")])).toBeGreaterThan(0.5e6);
  });
  // The fitted layers draw on the geographic map: the envelope circles as SVG rings.
  await page.locator("#show-envelope").check();
  await expect(page.locator("#map-pane path.unbend-envelope").first()).toBeAttached();
  await page.screenshot({ path: "test-results/geographic-1280x800.png", fullPage: true });
});

test("a geographic project in EPSG:3413 without tiles: PROJ's X, Y in the table, a graticule, no tile requests", async ({
  page,
}) => {
  const tiles = await localTiles(page);
  // cs2cs (PROJ 9.1.1): printf -- "70.2 -163.5\n71.1 -160.25\n70.6 -157\n" | cs2cs -f %.4f EPSG:4326 EPSG:3413
  const reference = [
    [-163.5, 70.2, -1903185.5226, 1033345.427],
    [-160.25, 71.1, -1868066.5045, 881037.3614],
    [-157, 70.6, -1966602.6332, 794559.0396],
  ] as const;
  await page.evaluate((ref) => {
    const app = (window as unknown as AppWindow).unbend;
    app.history.run("geographic", (p) => ({
      ...(p as object),
      targets: [],
      controls: ref.map(([lon, lat], i) => ({
        id: `G${i + 1}`,
        strip: [10 + 20 * i, 0],
        map: [lon, lat],
        enabled: true,
      })),
      map: { kind: "geographic", crs: "EPSG:3413", tiles: { url: "", attribution: "" } },
    }));
  }, reference);
  await expect(page.locator("#controls-table tbody tr")).toHaveCount(3);
  await expect(page.locator("#map-no-tiles")).toBeChecked();
  const header = await controlHeader(page);
  const rows = await controlRows(page);
  rows.forEach((cells, i) => {
    expect(Math.abs(Number(cells[header.indexOf("X")]) - reference[i]![2])).toBeLessThanOrEqual(0.001);
    expect(Math.abs(Number(cells[header.indexOf("Y")]) - reference[i]![3])).toBeLessThanOrEqual(0.001);
  });
  await expect(page.getByRole("button", { name: "control G2 on the map" })).toBeVisible();
  await expect(page.locator("#map-pane .unbend-grid-label").first()).toContainText(/lon|lat/);
  expect(tiles.served).toEqual([]);
});
