/**
 * Ids on the page: each is used once, and each label names its own control, on the bundled
 * samples and with each dialog and menu open (a label whose `for` meets a second element of the
 * same id names the first, so clicking it picks the wrong control).
 */
import type { Page } from "@playwright/test";
import { expect, openLing, settled, test } from "./fixtures";

/** What is wrong with the page's ids: an id used twice, a label naming no control or another than it holds, a reference to no element. */
const idProblems = (page: Page) =>
  page.evaluate(() => {
    const count = new Map<string, number>();
    for (const e of document.querySelectorAll("[id]")) count.set(e.id, (count.get(e.id) ?? 0) + 1);
    const twice = [...count].filter(([, n]) => n > 1).map(([id, n]) => `#${id} is used ${n} times`);
    const labels = Array.from(document.querySelectorAll<HTMLLabelElement>("label[for]")).flatMap((l) => {
      const named = l.htmlFor,
        text = (l.textContent ?? "").trim();
      const held = l.querySelector("input, select, textarea, button, meter, output, progress");
      if (!l.control) return [`label "${text}" names #${named}, which is no control`];
      if (held && held !== l.control) return [`label "${text}" holds #${held.id} but names #${named}`];
      return [];
    });
    const refs = Array.from(
      document.querySelectorAll("[aria-labelledby], [aria-describedby], [aria-controls]"),
    ).flatMap((e) =>
      ["aria-labelledby", "aria-describedby", "aria-controls"].flatMap((a) =>
        (e.getAttribute(a) ?? "")
          .split(/\s+/)
          .filter((id) => id !== "" && !document.getElementById(id))
          .map((id) => `${a}="${id}" on #${e.id || e.tagName.toLowerCase()} names no element`),
      ),
    );
    return [...twice, ...labels, ...refs];
  });

/** Open the Data menu. */
async function openData(page: Page): Promise<void> {
  const menu = page.locator("#data-menu");
  if ((await menu.getAttribute("open")) === null) await menu.locator("summary").click();
  await expect(menu).toHaveAttribute("open");
}

test("the Ling sample: ids once each, labels naming their controls, with the help, the Data menu and the dialogs open", async ({
  page,
}) => {
  await openLing(page);
  expect(await idProblems(page)).toEqual([]);
  await page.keyboard.press("?");
  await expect(page.locator("#shortcuts")).toBeVisible();
  expect(await idProblems(page)).toEqual([]);
  await page.keyboard.press("Escape");
  await expect(page.locator("#shortcuts")).toBeHidden();
  await openData(page);
  expect(await idProblems(page)).toEqual([]);
  // A CSV whose columns are not recognised: the column-mapping dialog.
  await page.locator("#import-controls").setInputFiles({
    name: "odd.csv",
    mimeType: "text/csv",
    buffer: Buffer.from("pt,u,v,east,north\nQ1,12,-0.4,18,0.9\n", "utf8"),
  });
  await expect(page.locator("dialog#map-columns")).toBeVisible();
  expect(await idProblems(page)).toEqual([]);
  await page.keyboard.press("Escape");
  await expect(page.locator("dialog#map-columns")).toHaveCount(0);
  // Projects, then New project over it.
  await page.locator("#projects-button").click();
  await expect(page.locator("#project-new")).toBeVisible();
  expect(await idProblems(page)).toEqual([]);
  await page.locator("#project-new").click();
  await expect(page.locator("#new-project-ok")).toBeVisible();
  expect(await idProblems(page)).toEqual([]);
});

for (const sample of ["chukchi", "chukchi-two-pass"]) {
  test(`the ${sample} sample: ids once each, labels naming their controls, the map placement open too`, async ({
    page,
  }) => {
    await page.goto(`/?sample=${sample}`);
    await expect(page.locator("#targets-table tbody tr").first()).toBeVisible();
    await settled(page);
    expect(await idProblems(page)).toEqual([]);
    // The map image's placement fields, open.
    await page.locator("#map-placement summary").click();
    await expect(page.locator("#open-world-file-label")).toBeVisible();
    expect(await idProblems(page)).toEqual([]);
  });
}

test("the GeoTIFF export dialog: ids once each, labels naming their controls", async ({ page }) => {
  await page.goto("/?sample=chukchi");
  await expect(page.locator("#targets-table tbody tr").first()).toBeVisible();
  await settled(page);
  await openData(page);
  await expect(page.locator("#export-geotiff")).toBeEnabled({ timeout: 30_000 });
  await page.locator("#export-geotiff").click();
  await expect(page.locator("dialog[open]")).toBeVisible();
  expect(await idProblems(page)).toEqual([]);
});
