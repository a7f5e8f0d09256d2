import type { Page } from "@playwright/test";
import { expect, openLing, test } from "./fixtures";

interface AppWindow {
  unbend: { history: { run(label: string, f: (p: unknown) => unknown): void } };
}

test.beforeEach(({ page }) => openLing(page));

/**
 * The tangency line and the residual scale say `inText` (a regular expression's source) after a
 * length, the diagnostics never "map units", and the controls table's headings `heading`.
 */
async function expectUnitNamed(page: Page, inText: string, heading: string): Promise<void> {
  await expect(page.locator("#tangency")).toContainText(new RegExp(`within [0-9.e+-]+ ${inText} \\(worst: [A-E]\\)`));
  await expect(page.locator("#map-pane .unbend-residual-scale")).toContainText(
    new RegExp(`largest [0-9.e+-]+ ${inText}\\)`),
  );
  await expect(page.locator("#diagnostics")).not.toContainText("map units");
  await expect(page.locator("#controls-table thead")).toContainText(`residual (${heading})`);
  await expect(page.locator("#controls-table thead")).toContainText(`leave-one-out (${heading})`);
}

test("the diagnostics and the residual scale name the planar map's unit", async ({ page }) => {
  await expectUnitNamed(page, "units of 1\\/4 inch", "1/4 inch");
});

test("on a geographic map they say metres, the projected CRS's unit", async ({ page }) => {
  // The paper's controls placed near its site, on a geographic map without tiles (the default local projection, in metres).
  await page.evaluate(() => {
    (window as unknown as AppWindow).unbend.history.run("geographic", (p) => {
      const q = p as { controls: { map: [number, number] }[]; targets: { truth?: unknown }[] };
      return {
        ...q,
        map: { kind: "geographic", crs: "", tiles: { url: "", attribution: "" } },
        targets: q.targets.map(({ truth: _truth, ...t }) => t),
        controls: q.controls.map((c) => ({ ...c, map: [-163 + 0.045 * c.map[0], 70 + 0.014 * c.map[1]] })),
      };
    });
  });
  await expect(page.locator("#map-pane")).toHaveAttribute("aria-label", "map (lon/lat)");
  await expectUnitNamed(page, "m", "m");
});

test("a new unit or km per unit redraws the map in place: the same pane and view, the scale bar and readout in the new terms", async ({
  page,
}) => {
  // Mark the pane's Leaflet map, and move the view, to see that neither is replaced.
  await page.evaluate(() => {
    const app = (window as unknown as { unbend: { mapPane: { map: L.Map & { marked?: boolean } } } }).unbend;
    app.mapPane.map.marked = true;
    app.mapPane.map.setView([3.5, 41.25], 4, { animate: false });
  });
  await page.locator("#map-units").fill("mile");
  await page.locator("#map-units").press("Tab");
  await page.locator("#map-km").fill("1.609344");
  await page.locator("#map-km").press("Tab");
  await expect(page.locator("#map-pane .unbend-scale-label:not(.unbend-residual-scale)")).toHaveText(
    "20 km = 12.4 units",
  );
  await expect(page.locator("#map-pane").locator("..").locator("figcaption")).toContainText(
    "in mile (1 unit = 1.609 km)",
  );
  const after = await page.evaluate(() => {
    const m = (window as unknown as { unbend: { mapPane: { map: L.Map & { marked?: boolean } } } }).unbend.mapPane.map;
    return { marked: m.marked === true, centre: m.getCenter(), zoom: m.getZoom() };
  });
  expect(after).toEqual({ marked: true, centre: { lat: 3.5, lng: 41.25 }, zoom: 4 });
  // One grid, one scale bar: the old ones went.
  await expect(page.locator("#map-pane .unbend-scale-label:not(.unbend-residual-scale)")).toHaveCount(1);
  await expect(page.locator("#controls-table thead")).toContainText("residual (mile)");
  await page.locator("#map-pane").hover({ position: { x: 200, y: 150 } });
  await expect(page.locator("#map-pane")).toContainText("(mile)");
});

test("on a map in km the controls table gives the leave-one-out once, its rows one cell a column", async ({ page }) => {
  const heads = () => page.locator("#controls-table thead th").allTextContents();
  expect((await heads()).filter((h) => h.startsWith("leave-one-out"))).toEqual([
    "leave-one-out (1/4 inch)",
    "leave-one-out (km)",
  ]);
  await page.locator("#map-units").fill("km");
  await page.locator("#map-units").press("Tab");
  await page.locator("#map-km").fill("1");
  await page.locator("#map-km").press("Tab");
  await expect(page.locator("#controls-table thead")).toContainText("residual (km)");
  const cols = await heads();
  expect(cols.filter((h) => h.startsWith("leave-one-out"))).toEqual(["leave-one-out (km)"]);
  const row = page.locator("#controls-table tbody tr").first();
  await expect(row.locator("td")).toHaveCount(cols.length);
  await expect(row.locator("td").nth(cols.indexOf("leave-one-out (km)"))).toHaveText(/^[0-9]+\.[0-9]{3}$/);
});
