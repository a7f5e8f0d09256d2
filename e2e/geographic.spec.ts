import type { Page } from "@playwright/test";
import { expect, kept, newProject, openLing, test } from "./fixtures";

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
      current: { controls: { map: [number, number] }[]; map: object };
      run(label: string, f: (p: unknown) => unknown): void;
    };
  };
}

test.beforeEach(({ page }) => openLing(page));

/** Leaflet's OpenStreetMap tile requests, answered here with the grey tile: the switch below uses the default tiles. */
async function osmTiles(page: Page): Promise<string[]> {
  const served: string[] = [];
  await page.route("https://tile.openstreetmap.org/**", (route) => {
    served.push(route.request().url());
    return route.fulfill({ status: 200, contentType: "image/png", body: TILE_PNG });
  });
  return served;
}

test("a planar map with controls is not switched to geographic silently; 'switch and remove them' does it, undoably", async ({
  page,
  watched,
}) => {
  const served = await osmTiles(page);
  // The radio goes back to planar at once: click, not check.
  await page.locator("#map-kind-geographic").click();
  await expect(page.locator("#map-setup-problem")).toContainText("5 controls and 5 true positions in 1/4 inch");
  await expect(page.locator("#map-kind-planar")).toBeChecked();
  await expect(page.locator("#controls-table tbody tr")).toHaveCount(5);
  await expect(page.locator("#map-pane")).toHaveAttribute("aria-label", "map (X east, Y north)");
  await page.locator("#map-switch-clearing").click();
  await expect(page.locator("#map-pane")).toHaveAttribute("aria-label", "map (lon/lat)");
  await expect(page.locator("#map-kind-geographic")).toBeChecked();
  await expect(page.locator("#tile-url")).toHaveValue("https://tile.openstreetmap.org/{z}/{x}/{y}.png");
  await expect(page.locator("#controls-table tbody tr")).toHaveCount(0);
  await expect(page.locator("#map-pane .leaflet-control-attribution")).toContainText("© OpenStreetMap contributors");
  await expect.poll(() => served.length).toBeGreaterThan(0);
  await expect(page.locator("#map-projection")).toContainText("local azimuthal equidistant");
  // Undo puts the planar map and its controls back.
  await page.keyboard.press("Control+z");
  await expect(page.locator("#map-pane")).toHaveAttribute("aria-label", "map (X east, Y north)");
  await expect(page.locator("#controls-table tbody tr")).toHaveCount(5);
  await expect(page.locator("#map-kind-planar")).toBeChecked();
  await expect(page.locator("#map-units")).toBeVisible();
  // The only requests beyond localhost were the OpenStreetMap tiles, answered by the route above.
  expect(watched.external.length).toBeGreaterThan(0);
  expect(watched.external.every((u) => u.startsWith("https://tile.openstreetmap.org/"))).toBe(true);
  watched.external.length = 0;
});

/** The map setup as shown: which kind is ticked, whose fields are visible, the problem said. */
const shownSetup = (page: Page) =>
  page.locator("#map-setup").evaluate((setup) => {
    const seen = (id: string) => (document.getElementById(id)?.getClientRects().length ?? 0) > 0;
    const checked = setup.querySelector<HTMLInputElement>("input[name=map-kind]:checked");
    return {
      ticked: checked?.value,
      planarFields: seen("map-units") && seen("map-km"),
      geographicFields: seen("map-crs") && seen("tile-url"),
      clearing: seen("map-switch-clearing"),
    };
  });

test("a refused switch of kind leaves the panel showing the project's setup, each control of it working", async ({
  page,
}) => {
  const geographic = page.locator("#map-kind-geographic"),
    planar = page.locator("#map-kind-planar");
  for (let i = 0; i < 2; i++) {
    await geographic.click();
    await expect(page.locator("#map-setup-problem")).toContainText("5 controls");
    expect(await shownSetup(page)).toEqual({
      ticked: "planar",
      planarFields: true,
      geographicFields: false,
      clearing: true,
    });
  }
  // Clicking the ticked planar map changes nothing, and the planar fields still set the map.
  await planar.click();
  expect(await shownSetup(page)).toMatchObject({ ticked: "planar", planarFields: true, geographicFields: false });
  await page.locator("#map-km").fill("2");
  await page.locator("#map-km").press("Tab");
  await expect(page.locator("#map-projection")).toHaveText("planar: 1/4 inch, 1 unit = 2 km");
  await expect(page.locator("#map-setup-problem")).toHaveText("");
  await expect(page.locator("#map-switch-clearing")).toBeHidden();
  await page.locator("#map-units").fill("quarter inch");
  await page.locator("#map-units").press("Tab");
  await expect(page.locator("#map-projection")).toHaveText("planar: quarter inch, 1 unit = 2 km");
  await expect(page.locator("#controls-table tbody tr")).toHaveCount(5);
});

test("a geographic map with controls refuses planar and stays shown as it is; a bad CRS left behind does not trap the panel", async ({
  page,
}) => {
  const geographic = page.locator("#map-kind-geographic"),
    planar = page.locator("#map-kind-planar");
  // Three controls in lon/lat, no tiles (nothing leaves localhost).
  await page.evaluate(() => {
    const app = (window as unknown as AppWindow).unbend;
    app.history.run("geographic", (p) => ({
      ...(p as object),
      targets: [],
      controls: [
        [-163.5, 70.2],
        [-160.25, 71.1],
        [-157, 70.6],
      ].map((map, i) => ({ id: `G${i + 1}`, strip: [10 + 20 * i, 0], map, enabled: true })),
      map: { kind: "geographic", crs: "EPSG:3413", tiles: { url: "", attribution: "" } },
    }));
  });
  await expect(geographic).toBeChecked();
  await planar.click();
  await expect(page.locator("#map-setup-problem")).toContainText("3 controls in lon/lat");
  expect(await shownSetup(page)).toEqual({
    ticked: "geographic",
    planarFields: false,
    geographicFields: true,
    clearing: true,
  });
  // The CRS field still sets the map.
  const crs = page.locator("#map-crs");
  await crs.fill("UTM 4N");
  await crs.press("Tab");
  await expect(page.locator("#map-projection")).toContainText("UTM 4N (+proj=utm +zone=4");
  await expect(page.locator("#map-setup-problem")).toHaveText("");
  // A CRS refused in its field, then planar (taken once the controls are gone): the bad CRS stays
  // in the hidden field, so geographic again shows it with its message, geographic ticked as what
  // is being set up; planar then goes back to the project's planar map.
  await crs.fill("EPSG:4326");
  await crs.press("Tab");
  await expect(page.locator("#map-crs-problem")).toContainText("EPSG:4326 is lon/lat");
  await page.evaluate(() =>
    (window as unknown as AppWindow).unbend.history.run("no controls", (p) => ({ ...(p as object), controls: [] })),
  );
  await planar.click();
  await expect(page.locator("#map-projection")).toHaveText(/^planar: /);
  await geographic.click();
  await expect(page.locator("#map-crs-problem")).toContainText("EPSG:4326 is lon/lat");
  expect(await shownSetup(page)).toMatchObject({ ticked: "geographic", geographicFields: true, planarFields: false });
  await expect(page.locator("#map-projection")).toHaveText(/^planar: /);
  await planar.click();
  expect(await shownSetup(page)).toMatchObject({ ticked: "planar", planarFields: true, geographicFields: false });
  await expect(page.locator("#map-projection")).toHaveText(/^planar: /);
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

test("a page that opens on a geographic map offers planar km 1 to switch to, not an empty field", async ({ page }) => {
  await newProject(page, "Opens in lon/lat");
  await page.evaluate(() => {
    const app = (window as unknown as AppWindow).unbend;
    app.history.run("geographic", (p) => ({
      ...(p as object),
      map: { kind: "geographic", crs: "EPSG:3413", tiles: { url: "", attribution: "" } },
    }));
  });
  await kept(page);
  await page.reload();
  await expect(page.locator("#map-kind-geographic")).toBeChecked();
  await page.locator("#map-kind-planar").click();
  await expect(page.locator("#map-kind-planar")).toBeChecked();
  await expect(page.locator("#map-km-problem")).toHaveText("");
  await expect(page.locator("#map-km")).toHaveValue("1");
  await expect
    .poll(() => page.evaluate(() => (window as unknown as AppWindow).unbend.history.current.map))
    .toMatchObject({ kind: "planar", units: "km", kmPerUnit: 1 });
});
