import { expect, settled, test } from "./fixtures";

interface AppWindow { unbend: { history: { run(label: string, f: (p: unknown) => unknown): void } } }

test.beforeEach(async ({ page }) => {
  await page.goto("/");
  await expect(page.locator("#targets-table tbody tr")).toHaveCount(5);
  await settled(page);
});

test("the diagnostics and the residual scale name the planar map's unit", async ({ page, watched }) => {
  void watched;
  await expect(page.locator("#tangency")).toContainText(/within [0-9.e+-]+ units of 1\/4 inch \(worst: [A-E]\)/);
  await expect(page.locator("#map-pane .unbend-residual-scale")).toContainText(/largest [0-9.e+-]+ units of 1\/4 inch\)/);
  await expect(page.locator("#diagnostics")).not.toContainText("map units");
  await expect(page.locator("#controls-table thead")).toContainText("residual (1/4 inch)");
  await expect(page.locator("#controls-table thead")).toContainText("leave-one-out (1/4 inch)");
});

test("on a geographic map they say metres, the projected CRS's unit", async ({ page, watched }) => {
  void watched;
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
  await expect(page.locator("#tangency")).toContainText(/within [0-9.e+-]+ m \(worst: [A-E]\)/);
  await expect(page.locator("#map-pane .unbend-residual-scale")).toContainText(/largest [0-9.e+-]+ m\)/);
  await expect(page.locator("#diagnostics")).not.toContainText("map units");
  await expect(page.locator("#controls-table thead")).toContainText("residual (m)");
  await expect(page.locator("#controls-table thead")).toContainText("leave-one-out (m)");
});
