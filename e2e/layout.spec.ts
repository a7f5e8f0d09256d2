/** The page's layout at 1280x800 and 1024x640: no sideways page scroll, the targets' key columns in sight, the header and splitter above the fold. */
import type { Page } from "@playwright/test";
import { expect, settled, test } from "./fixtures";

/** The samples a new person opens, each with its targets' count. */
const SAMPLES = [
  ["Ling", "/", 5],
  ["Chukchi", "/?sample=chukchi", 36],
  ["two-pass", "/?sample=chukchi-two-pass", 35],
] as const;
/** The windows measured: a common laptop's, and a small one. */
const WIDE = { width: 1280, height: 800 };
const SMALL = { width: 1024, height: 640 };

async function open(page: Page, url: string, rows: number): Promise<void> {
  await page.goto(url);
  await expect(page.locator("#targets-table tbody tr")).toHaveCount(rows);
  await settled(page);
}

/**
 * The targets table's header cells named `names` that are not in sight with the table scrolled to
 * its start: beyond the window, or clipped by a box the table scrolls in (sideways or down).
 */
async function hiddenColumns(page: Page, names: readonly string[]): Promise<string[]> {
  await page.locator("#targets-table").scrollIntoViewIfNeeded();
  return page.locator("#targets-table").evaluate((table, names) => {
    let left = 0,
      right = window.innerWidth;
    for (let p = table.parentElement; p; p = p.parentElement) {
      if (getComputedStyle(p).overflowX === "visible") continue;
      const box = p.getBoundingClientRect();
      left = Math.max(left, box.left);
      right = Math.min(right, box.right);
    }
    const heads = Array.from(table.querySelectorAll("thead th"));
    return names.filter((name) => {
      const th = heads.find((h) => h.textContent === name);
      if (!th) return true;
      const box = th.getBoundingClientRect();
      return box.left < left - 0.5 || box.right > right + 0.5;
    });
  }, names);
}

for (const [name, url, rows] of SAMPLES) {
  test(`${name} sample: the page never scrolls sideways, at 1280x800 and at 1024x640`, async ({ page }) => {
    for (const size of [WIDE, SMALL]) {
      await page.setViewportSize(size);
      await open(page, url, rows);
      const { scroll, inner } = await page.evaluate(() => ({
        scroll: document.documentElement.scrollWidth,
        inner: window.innerWidth,
      }));
      expect(scroll, `page width at ${size.width}x${size.height}`).toBeLessThanOrEqual(inner);
    }
  });

  test(`${name} sample: the targets' id, map position and error estimate in sight without scrolling sideways`, async ({
    page,
  }) => {
    await page.setViewportSize(WIDE);
    await open(page, url, rows);
    expect(await hiddenColumns(page, ["id", "X", "Y", "error estimate (km)"])).toEqual([]);
    await page.setViewportSize(SMALL);
    await open(page, url, rows);
    expect(await hiddenColumns(page, ["id", "X", "Y"])).toEqual([]);
  });
}

test("the targets table scrolls in a box no taller than the window: its sideways scrollbar is on screen with it", async ({
  page,
}) => {
  for (const size of [WIDE, SMALL]) {
    await page.setViewportSize(size);
    await open(page, "/?sample=chukchi", 36);
    const box = page.locator(".unbend-targets-box");
    await box.scrollIntoViewIfNeeded();
    const b = (await box.boundingBox())!;
    expect(b.height).toBeLessThanOrEqual(size.height);
    // Scrolled down in its box, the header stays in sight above the rows.
    await box.evaluate((e) => (e.scrollTop = e.scrollHeight));
    await expect(page.locator("#targets-table thead th").first()).toBeInViewport();
    await expect(page.locator('#targets-table tbody tr[data-id="F36"]')).toBeInViewport();
  }
});

test("two-pass sample: a target's time is shown whole in its field", async ({ page }) => {
  await open(page, "/?sample=chukchi-two-pass", 35);
  const time = page.locator('#targets-table tr[data-id="F1"] input.unbend-target-time-field');
  await expect(time).toHaveValue(/^2024-04-16T\d\d:\d\d:\d\d\.\d{3}-08:00$/);
  const { scroll, client } = await time.evaluate((e) => ({ scroll: e.scrollWidth, client: e.clientWidth }));
  expect(scroll).toBeLessThanOrEqual(client);
});

test("two-pass sample: the drift legs' table scrolls sideways in its own box", async ({ page }) => {
  await page.setViewportSize(SMALL);
  await open(page, "/?sample=chukchi-two-pass", 35);
  const table = page.locator("#tracks-table");
  await expect(table).toBeVisible();
  const box = page.locator(".unbend-tracks");
  const { scroll, client } = await box.evaluate((e) => ({ scroll: e.scrollWidth, client: e.clientWidth }));
  expect(scroll).toBeGreaterThan(client);
  expect((await box.boundingBox())!.width).toBeLessThanOrEqual(SMALL.width);
});

test("at 1024x640 the header takes two rows and the splitter is on screen", async ({ page }) => {
  await page.setViewportSize(SMALL);
  for (const [, url, rows] of SAMPLES) {
    await open(page, url, rows);
    const header = (await page.locator("header").boundingBox())!;
    // Two rows of 24 px targets and their gap: more is a third row.
    expect(header.height, url).toBeLessThan(75);
    const splitter = (await page.locator(".unbend-splitter").boundingBox())!;
    expect(splitter.y + splitter.height, url).toBeLessThanOrEqual(SMALL.height);
  }
});
