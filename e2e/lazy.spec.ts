/**
 * The parts of the page fetched on first use (docs/performance.md, "First load"): none is
 * fetched by the first view, each comes when it is used, and one that cannot be fetched (the
 * network gone) is said on the status line, never a crash, and the page goes on working.
 */
import type { Page } from "@playwright/test";
import { expect, openLing, settled, status, test, type Watched } from "./fixtures";

/** The lazy chunks, by the name the build gives them (`<name>-<8-character hash>.js`). */
const LAZY = [
  "data-actions",
  "import-dialog",
  "projects-dialog",
  "new-project-dialog",
  "shortcuts",
  "on-demand-models",
  "placement-panel",
  "two-pass-sample",
];

const chunk = (name: string) => new RegExp(`/assets/${name}-[\\w-]{8}\\.js$`);

/**
 * The JavaScript files the page itself has fetched, by name: its resource timing entries, which
 * leave out the workers' own fetches (a worker has a timeline of its own).
 */
const fetchedByPage = (page: Page) =>
  page.evaluate(() =>
    performance
      .getEntriesByType("resource")
      .map((e) => new URL(e.name).pathname.split("/").pop() ?? "")
      .filter((f) => f.endsWith(".js")),
  );

const named = (files: readonly string[], name: string) => files.filter((f) => chunk(name).test(`/assets/${f}`));

/** Every fetch of chunk `name` fails from now on, as with the network gone. */
async function unreachable(page: Page, name: string): Promise<void> {
  await page.route(chunk(name), (route) => route.abort("internetdisconnected"));
}

/** The console's errors were the failed fetch's own, and nothing else went wrong (no page error). */
function onlyTheFailedFetch(watched: Watched): void {
  expect(watched.errors.length).toBeGreaterThan(0);
  for (const e of watched.errors)
    expect(e).toMatch(/Failed to load resource|Failed to fetch dynamically imported module/);
  watched.errors.length = 0;
}

test("the first view fetches none of the lazy parts; the Data menu's actions come with the first export", async ({
  page,
}) => {
  await openLing(page);
  const first = await fetchedByPage(page);
  expect(named(first, "index")).toHaveLength(1);
  for (const name of LAZY) expect(named(first, name), name).toEqual([]);
  await page.locator("#data-menu summary").click();
  const download = page.waitForEvent("download");
  await page.locator("#export-csv").click();
  expect((await download).suggestedFilename()).toMatch(/-targets\.csv$/);
  expect(named(await fetchedByPage(page), "data-actions")).toHaveLength(1);
});

test("the Data menu's actions unreachable: the export says so, nothing is downloaded, and the page goes on", async ({
  page,
  watched,
}) => {
  await unreachable(page, "data-actions");
  await openLing(page);
  let downloads = 0;
  page.on("download", () => downloads++);
  await page.locator("#data-menu summary").click();
  await page.locator("#export-csv").click();
  await expect(status(page)).toHaveText(
    /^The Data menu's actions could not be loaded \(.+\): reload the page to try again\.$/,
  );
  await expect(status(page)).toHaveClass(/unbend-error/);
  expect(downloads).toBe(0);
  // The rest of the page works: a model switch refits.
  await page.locator("#model").selectOption("ling1978");
  await settled(page);
  await expect(page.locator("#diagnostics [role=alert]")).toHaveCount(0);
  onlyTheFailedFetch(watched);
});

test("the help and the projects list unreachable: each says so, and no dialog is left open", async ({
  page,
  watched,
}) => {
  await unreachable(page, "shortcuts");
  await unreachable(page, "projects-dialog");
  await openLing(page);
  await page.locator("#strip-pane").click();
  await page.keyboard.press("?");
  await expect(status(page)).toHaveText(/^The help could not be loaded \(.+\): reload the page to try again\.$/);
  await expect(page.locator("#shortcuts")).toHaveCount(0);
  await page.locator("#projects-button").click();
  await expect(status(page)).toHaveText(
    /^The projects list could not be loaded \(.+\): reload the page to try again\.$/,
  );
  await expect(page.locator("dialog[open]")).toHaveCount(0);
  onlyTheFailedFetch(watched);
});

test("the models but the default unreachable: choosing one says so and refuses its fit; the default fits on", async ({
  page,
  watched,
}) => {
  await unreachable(page, "on-demand-models");
  await openLing(page);
  await page.locator("#model").selectOption("helmert");
  await expect(status(page)).toHaveText(/^The models could not be loaded \(.+\): reload the page to try again\.$/);
  await expect(page.locator("#diagnostics [role=alert]")).toContainText(
    "helmert's code could not be fetched: reload the page to try again, or choose flightpath",
  );
  await expect(page.locator("#diagnostics")).not.toContainText("loadModels");
  await page.locator("#model").selectOption("flightpath");
  await settled(page);
  await expect(page.locator("#diagnostics [role=alert]")).toHaveCount(0);
  onlyTheFailedFetch(watched);
});

test("a model other than the default chosen fetches the models once, and fits; the paper's tables come with the Ling sample", async ({
  page,
}) => {
  await openLing(page);
  await expect(page.locator("#paper")).toContainText("Table 1");
  expect(named(await fetchedByPage(page), "on-demand-models")).toEqual([]);
  await page.locator("#model").selectOption("ling1978");
  await settled(page);
  await expect(page.locator("#diagnostics [role=alert]")).toHaveCount(0);
  await page.locator("#model").selectOption("tps");
  await expect(page.locator("#diagnostics [role=alert]")).toContainText("tps: the system is singular");
  expect(named(await fetchedByPage(page), "on-demand-models")).toHaveLength(1);
});
