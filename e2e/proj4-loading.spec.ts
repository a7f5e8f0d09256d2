/** A CRS that is a proj string, typed or in a project file, while the projection library (proj4, fetched on demand) loads or fails to. */
import type { Page } from "@playwright/test";
import { expect, holdBack, newProject, openLing, test } from "./fixtures";

/** proj4's chunk (`lib-<hash>.js`), which the page fetches on demand. */
const PROJ4_CHUNK = /\/assets\/lib-[\w-]{8}\.js$/;

interface AppWindow {
  unbend: { history: { current: unknown } };
}

test.beforeEach(({ page }) => openLing(page));

test("a proj string typed while the projection library loads is not marked wrong: a plain note, then checked once it is here", async ({
  page,
}) => {
  // proj4's chunk (`lib-<hash>.js`, fetched on demand) held back until the test lets it through.
  const release = await holdBack(page, PROJ4_CHUNK);
  await newProject(page, "CRS while proj4 loads");
  await page.locator("#map-kind-geographic").click();
  // No tiles: nothing fetched beyond this page.
  await page.locator("#map-no-tiles").check();
  const crs = page.locator("#map-crs"),
    note = page.locator("#map-crs-note"),
    problem = page.locator("#map-crs-problem");
  await crs.fill("+proj=stere +lat_0=90 +lat_ts=70 +lon_0=-45 +datum=nonesuch");
  await crs.press("Enter");
  await crs.blur();
  await expect(note).toHaveText(" the projection library is loading; this CRS is checked once it is here.");
  await expect(note).toHaveClass("unbend-hint");
  await expect(problem).toHaveText("");
  await expect(page.locator("#map-setup-problem")).toHaveText("");
  await expect(page.locator("body")).not.toContainText("not loaded");
  expect(await page.evaluate(projectMap)).toMatchObject({ kind: "planar" });
  // The library arrives: the CRS is checked now, and this one is wrong.
  release();
  await expect(problem).toHaveText(
    " the proj string is not right: +datum=nonesuch is not a datum proj4 knows; nothing changed.",
  );
  await expect(note).toHaveText("");
  // A right one is taken.
  await crs.fill("+proj=stere +lat_0=90 +lat_ts=70 +lon_0=-45 +datum=WGS84 +units=m +no_defs");
  await crs.blur();
  await expect(problem).toHaveText("");
  await expect(page.locator("#map-projection")).toContainText("+proj=stere +lat_0=90");
  expect(await page.evaluate(projectMap)).toMatchObject({
    kind: "geographic",
    crs: expect.stringContaining("+proj=stere"),
  });
});

/** The page's project's map setup (window.unbend.history.current.map). */
function projectMap(): unknown {
  return (window as unknown as { unbend: { history: { current: { map: unknown } } } }).unbend.history.current.map;
}

/** A project file of the page's project on a geographic map in `crs`, with three controls in lon/lat and no tiles. */
async function geographicFile(page: Page, name: string, crs: string): Promise<string> {
  const here = await page.evaluate(
    () => JSON.parse(JSON.stringify((window as unknown as AppWindow).unbend.history.current)) as object,
  );
  const controls = [
    [-163.5, 70.2],
    [-160.25, 71.1],
    [-157, 70.6],
  ].map((map, i) => ({ id: `G${i + 1}`, strip: [10 + 20 * i, 0], map, enabled: true }));
  const project = {
    ...here,
    name,
    targets: [],
    controls,
    map: { kind: "geographic", crs, tiles: { url: "", attribution: "" } },
  };
  return JSON.stringify({ format: "unbend-project", version: 1, project });
}

/** Data, Open a project file…, with `text` as the file `name`. */
async function openProjectFile(page: Page, name: string, text: string): Promise<void> {
  await page.locator("#data-menu summary").click();
  await page
    .locator("#import-project")
    .setInputFiles({ name, mimeType: "application/json", buffer: Buffer.from(text, "utf8") });
}

const POLAR = "+proj=stere +lat_0=90 +lat_ts=70 +lon_0=-45 +datum=WGS84 +units=m +no_defs";

test("a project file whose CRS is a proj string, opened while the projection library loads, waits for it and opens", async ({
  page,
}) => {
  // proj4's chunk held back until the test lets it through, from the page's start (the app fetches it then).
  const release = await holdBack(page, PROJ4_CHUNK);
  await page.reload();
  await expect(page.locator("#targets-table tbody tr")).toHaveCount(5);
  const before = await page.locator("#project-name").inputValue();
  await openProjectFile(page, "polar.unbend.json", await geographicFile(page, "Polar", POLAR));
  await expect(page.locator("#tool-status")).toContainText("polar.unbend.json: waiting for the projection library");
  await expect(page.locator("#tool-status")).not.toHaveClass(/unbend-error/);
  await expect(page.locator("#project-name")).toHaveValue(before);
  release();
  // The page moves to the new project, whose saved file it reads before it has proj4 again.
  await expect(page.locator("#project-name")).toHaveValue("Polar");
  await expect(page.locator("#tool-status")).toContainText(
    'Opened polar.unbend.json (3 controls, 0 targets) as a project of its own, "Polar"',
  );
  await expect(page.locator("#controls-table tbody tr")).toHaveCount(3);
  await expect(page.locator("#map-crs")).toHaveValue(POLAR);
  await expect(page.locator("#map-projection")).toContainText("+proj=stere +lat_0=90");
});

test("a project file whose CRS is a proj string, when the projection library cannot be loaded: said so, the project as it was", async ({
  page,
  watched,
}) => {
  await page.route(/\/assets\/lib-[\w-]{8}\.js$/, (route) => route.abort("internetdisconnected"));
  await page.reload();
  await expect(page.locator("#targets-table tbody tr")).toHaveCount(5);
  const before = await page.evaluate(() => JSON.stringify((window as unknown as AppWindow).unbend.history.current));
  const name = await page.locator("#project-name").inputValue(),
    url = page.url();
  await openProjectFile(page, "polar.unbend.json", await geographicFile(page, "Polar", POLAR));
  const status = page.locator("#tool-status");
  await expect(status).toContainText(
    "polar.unbend.json: its map's CRS is a proj string, which is read through the projection library, and the library could not be loaded (",
  );
  await expect(status).toContainText("reload the page to try again (nothing changed)");
  await expect(status).toHaveClass(/unbend-error/);
  expect(await page.evaluate(() => JSON.stringify((window as unknown as AppWindow).unbend.history.current))).toBe(
    before,
  );
  await expect(page.locator("#project-name")).toHaveValue(name);
  await expect(page.locator("#undo")).toBeDisabled();
  expect(page.url()).toBe(url);
  // The chunk refused, as the route above meant it to be: the only console errors.
  expect(watched.errors.length).toBeGreaterThan(0);
  expect(watched.errors.every((e) => /ERR_INTERNET_DISCONNECTED|Failed to load resource/.test(e))).toBe(true);
  watched.errors.length = 0;
});
