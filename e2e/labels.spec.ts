import type { Page } from "@playwright/test";
import type L from "leaflet";
import { expect, openLing, settled, test } from "./fixtures";

// Labels and layout: the panes' labels readable and apart, the setup under the panes at 1280 px.

/** WCAG 2 contrast ratio of two CSS rgb() colours. */
function contrast(a: string, b: string): number {
  const lum = (c: string) => {
    const [r, g, bl] = (c.match(/[\d.]+/g) ?? []).slice(0, 3).map((v) => {
      const x = Number(v) / 255;
      return x <= 0.04045 ? x / 12.92 : ((x + 0.055) / 1.055) ** 2.4;
    });
    return 0.2126 * r! + 0.7152 * g! + 0.0722 * bl!;
  };
  const [hi, lo] = [lum(a), lum(b)].sort((x, y) => y - x);
  return (hi! + 0.05) / (lo! + 0.05);
}

/** The boxes of the visible spans matching `selector`, and whether any two of them overlap. */
const overlaps = (page: Page, selector: string) =>
  page.locator(selector).evaluateAll((spans) => {
    const boxes = spans
      .filter((s) => getComputedStyle(s).visibility !== "hidden")
      .map((s) => s.getBoundingClientRect())
      .filter((b) => b.width > 0);
    const pairs: string[] = [];
    boxes.forEach((a, i) =>
      boxes.slice(i + 1).forEach((b) => {
        if (a.left < b.right && b.left < a.right && a.top < b.bottom && b.top < a.bottom) pairs.push(`${i}`);
      }),
    );
    return { shown: boxes.length, overlapping: pairs.length };
  });

test.describe("labels on the panes", () => {
  test("every label over the imagery has a halo it contrasts with at 4.5:1 or more, on dark and light images alike", async ({
    page,
  }) => {
    await page.goto("/?sample=chukchi");
    await expect(page.locator("#targets-table tbody tr")).toHaveCount(36);
    await page.getByLabel("envelope of circles").check();
    await expect(page.locator("#map-pane .unbend-tangency-label").first()).toBeAttached();
    await settled(page);
    // A redraw between finding the labels and reading their style leaves a span without one (NaN):
    // read again until every span has its style (a label without a halo reads 0, and fails below).
    const read = () =>
      page
        .locator(
          ".unbend-pane .unbend-grid-label span, .unbend-pane .unbend-target-label span, .unbend-pane .unbend-line-label span, .unbend-pane .unbend-scale-label span, .unbend-pane .unbend-tangency-label span",
        )
        .evaluateAll((spans) =>
          spans.map((s) => {
            const c = getComputedStyle(s);
            return {
              cls: s.parentElement?.className ?? "",
              color: c.color,
              halo: c.getPropertyValue("-webkit-text-stroke-color"),
              width: parseFloat(c.getPropertyValue("-webkit-text-stroke-width")),
              order: c.getPropertyValue("paint-order"),
            };
          }),
        );
    let styles = await read();
    await expect
      .poll(async () => (styles = await read()).every((s) => Number.isFinite(s.width)), { timeout: 10_000 })
      .toBe(true);
    const kinds = new Set(styles.map((s) => s.cls.split(" ").find((c) => c.endsWith("-label"))));
    expect([...kinds].sort()).toEqual(
      [
        "unbend-grid-label",
        "unbend-line-label",
        "unbend-scale-label",
        "unbend-tangency-label",
        "unbend-target-label",
      ].sort(),
    );
    for (const s of styles) {
      expect(s.width, s.cls).toBeGreaterThanOrEqual(2);
      expect(s.order, s.cls).toMatch(/^stroke/);
      // The halo is under every letter: the text's contrast is with it, whatever the image below.
      expect(contrast(s.color, s.halo), `${s.cls} ${s.color} on ${s.halo}`).toBeGreaterThanOrEqual(4.5);
      expect(contrast(s.halo, "rgb(0, 0, 0)")).toBeGreaterThanOrEqual(4.5);
    }
  });

  test("zoomed out, the envelope's labels and the map's axis labels do not run together", async ({ page }) => {
    await openLing(page);
    await page.getByLabel("envelope of circles").check();
    await expect(page.locator("#map-pane .unbend-tangency-label")).toHaveCount(5);
    const zoomOut = page.locator("#map-pane .leaflet-control-zoom-out");
    for (let i = 0; i < 3; i++) await zoomOut.click();
    await expect
      .poll(() => overlaps(page, "#map-pane .unbend-tangency-label span"))
      .toEqual({ shown: 5, overlapping: 0 });
    // The grid is redrawn and decluttered after the zoom settles: polled, as the labels above (on a
    // loaded machine the first look could come before the last zoom's declutter).
    for (const axis of ["x", "y"]) {
      await expect
        .poll(
          async () => {
            const o = await overlaps(page, `#map-pane .unbend-grid-label-${axis} span`);
            return { overlapping: o.overlapping, enough: o.shown >= 2 };
          },
          { message: axis },
        )
        .toEqual({ overlapping: 0, enough: true });
    }
  });

  test("the residual scale is written in words a person reads, however far the map is zoomed in", async ({ page }) => {
    await page.goto("/?sample=chukchi");
    await expect(page.locator("#targets-table tbody tr")).toHaveCount(36);
    await page.locator("#model").selectOption("affine");
    await expect(page.locator("#fit-status")).toContainText("Model affine");
    // Zoomed in as far as the pane goes (the + button, pressed until it stops).
    await page.evaluate(() => {
      const map = (window as unknown as { unbend: { mapPane: { map: L.Map } } }).unbend.mapPane.map;
      map.setZoom(map.getMaxZoom(), { animate: false });
    });
    // The scale follows the view when the residuals are drawn again.
    await page.getByLabel("residual vectors").uncheck();
    await page.getByLabel("residual vectors").check();
    const text = await page.locator("#map-pane .unbend-residual-scale").textContent();
    expect(text).toMatch(/^residuals drawn at 1\/[\d,]+ of their length \(largest \d+(\.\d+)? km\)$/);
  });

  test("residuals of rounding's size are said to be, and not drawn a trillion times their length", async ({ page }) => {
    await page.goto("/");
    await expect(page.locator("#map-pane .unbend-residual-scale")).toContainText("residuals drawn 1,000,000×");
    await expect(page.locator("#map-pane path.unbend-residual")).toHaveCount(5);
    // ling1978 passes through the paper's five controls: what is left is rounding (1.4e-13 quarter inches).
    await page.locator("#model").selectOption("ling1978");
    await expect(page.locator("#map-pane .unbend-residual-scale")).toHaveText(
      "residuals zero to rounding, not drawn (largest 1.4e-13 units of 1/4 inch)",
    );
    await expect(page.locator("#map-pane path.unbend-residual")).toHaveCount(0);
    await expect(page.locator("#tangency")).toContainText("tangent to every control's circle to rounding (worst: C,");
  });
});

/** Each label (with a `for`) under `root` whose box is not on its line: the label's middle outside the box's height. */
const partedLabels = (page: Page, root: string) =>
  page.locator(`${root} label[for]`).evaluateAll((labels) =>
    labels.flatMap((l) => {
      const box = document.getElementById(l.getAttribute("for") ?? "");
      if (!box || box.getClientRects().length === 0 || l.getClientRects().length === 0) return [];
      const a = l.getBoundingClientRect(),
        b = box.getBoundingClientRect();
      const mid = (a.top + a.bottom) / 2;
      const apart = mid < b.top || mid > b.bottom || Math.abs(a.right - b.left) > 40;
      return apart ? [`${l.textContent} / #${box.id}`] : [];
    }),
  );

test.describe("the setup under the panes at 1280 px", () => {
  test("the world-file picker is a button, the placement fields stay with their labels, pixel sizes and the strip heading name the unit", async ({
    page,
  }) => {
    await page.goto("/?sample=chukchi");
    await expect(page.locator("#targets-table tbody tr")).toHaveCount(36);
    await page.locator("#map-placement summary").click();
    const picker = page.locator("#open-world-file-label");
    await expect(picker).toHaveText("open world file…");
    const look = await picker.evaluate((l) => {
      const c = getComputedStyle(l);
      return { border: c.borderTopStyle, weight: c.fontWeight, size: c.fontSize };
    });
    // Drawn as the image pickers are (a bordered button at body size), not as a heading over the fields.
    expect(look.border).toBe("solid");
    expect(Number(look.weight)).toBeLessThan(600);
    await expect(page.locator("#map-placement")).toBeVisible();
    expect(await partedLabels(page, "#map-placement")).toEqual([]);
    expect(await partedLabels(page, "#strip-setup")).toEqual([]);
    expect(await partedLabels(page, "#map-setup")).toEqual([]);
    // Pixel sizes of 0.05 in the map's unit: the fields and the heading say so.
    await expect(page.locator("#pixel-unit")).toHaveText("km per pixel");
    await expect(page.locator("#strip-caption")).toContainText("in km (0.05 km per pixel along, 0.05 across)");
  });

  test("the tile URL and the CRS stay with their boxes; a strip in pixels is headed so", async ({ page }) => {
    await openLing(page);
    await expect(page.locator("#strip-caption")).toContainText("in image pixels");
    await expect(page.locator("#pixel-unit")).toHaveText("units of 1/4 inch per pixel");
    // A geographic map without tiles (nothing leaves localhost): its fields show, the tile URL's greyed.
    await page.evaluate(() =>
      (
        window as unknown as { unbend: { history: { run(label: string, f: (p: object) => object): void } } }
      ).unbend.history.run("geographic", (p) => ({
        ...p,
        controls: [],
        targets: [],
        map: { kind: "geographic", crs: "", tiles: { url: "", attribution: "" } },
      })),
    );
    await expect(page.locator("#map-kind-geographic")).toBeChecked();
    await expect(page.locator("#tile-url")).toBeVisible();
    await expect(page.locator("#map-crs")).toBeVisible();
    expect(await partedLabels(page, "#map-setup")).toEqual([]);
  });
});
