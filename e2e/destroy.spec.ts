/** What the app leaves running: no worker or page-wide listener more after switching strips 50 times, and none at all after destroy. */
import type { Page, Worker } from "@playwright/test";
import { expect, settled, test } from "./fixtures";

/** The page's app, as far as these tests use it. */
type PageApp = { unbend: { destroy(): void; tools: { tool: string } } };

/** What the page holds that outlives its elements: listeners on window and document by type, and ResizeObservers not disconnected. */
interface Held {
  listeners: Record<string, number>;
  observers: number;
}

/**
 * Before any page script: count listeners added to window and document (less those removed, by
 * removeEventListener or their signal) and ResizeObservers (less those disconnected).
 */
function countHeld(): void {
  const held: Held = { listeners: {}, observers: 0 };
  (window as unknown as { held: Held }).held = held;
  // Each listener's keys (target, type, capture: as the DOM tells listeners apart).
  const live = new Map<unknown, Set<string>>();
  const keyOf = (target: EventTarget, type: string, o: unknown) => {
    const capture = typeof o === "boolean" ? o : Boolean((o as EventListenerOptions | undefined)?.capture);
    return `${target === window ? "window" : "document"} ${type}${capture ? " (capture)" : ""}`;
  };
  const change = (key: string, by: number) => {
    const n = (held.listeners[key] ?? 0) + by;
    if (n) held.listeners[key] = n;
    else delete held.listeners[key];
  };
  const gone = (l: unknown, key: string) => {
    if (live.get(l)?.delete(key)) change(key, -1);
  };
  const pageWide = (t: EventTarget) => t === window || t === document;
  const add = EventTarget.prototype.addEventListener,
    remove = EventTarget.prototype.removeEventListener;
  EventTarget.prototype.addEventListener = function (this: EventTarget, type: string, l: unknown, o?: unknown) {
    const signal = typeof o === "object" ? (o as AddEventListenerOptions | null)?.signal : undefined;
    if (pageWide(this) && l && !signal?.aborted) {
      const key = keyOf(this, type, o),
        keys = live.get(l) ?? new Set<string>();
      if (!keys.has(key)) {
        keys.add(key);
        live.set(l, keys);
        change(key, 1);
        signal?.addEventListener("abort", () => gone(l, key));
      }
    }
    return add.call(this, type, l as EventListener, o as boolean);
  };
  EventTarget.prototype.removeEventListener = function (this: EventTarget, type: string, l: unknown, o?: unknown) {
    if (pageWide(this) && l) gone(l, keyOf(this, type, o));
    return remove.call(this, type, l as EventListener, o as boolean);
  };
  const Observer = window.ResizeObserver;
  window.ResizeObserver = class extends Observer {
    private live = true;
    constructor(callback: ResizeObserverCallback) {
      super(callback);
      held.observers++;
    }
    override disconnect(): void {
      if (this.live) held.observers--;
      this.live = false;
      super.disconnect();
    }
  };
}

const heldNow = (page: Page) => page.evaluate(() => (window as unknown as { held: Held }).held);
const choose = (page: Page, strip: string) =>
  page.locator(`#strips-panel button[data-strip="${strip}"][data-action="choose"]`);

/** Open the two-pass sample with the counting on, and keep every worker the page starts. */
async function open(page: Page): Promise<Worker[]> {
  const started: Worker[] = [];
  page.on("worker", (w) => started.push(w));
  await page.addInitScript(countHeld);
  await page.goto("/?sample=chukchi-two-pass");
  await expect(page.locator("#targets-table tbody tr").first()).toBeVisible();
  await settled(page);
  return started;
}

/** The workers the app runs while nothing is exported: the full fit, the image decoder, the model comparison. */
const RUNNING_WORKERS = 3;
const SWITCHES = 50;

test(`switching strips ${SWITCHES} times starts no worker and adds no page-wide listener`, async ({ page }) => {
  test.setTimeout(120_000);
  const started = await open(page);
  await choose(page, "B").click();
  await settled(page);
  const before = await heldNow(page);
  for (let i = 1; i < SWITCHES; i++) {
    const strip = i % 2 ? "A" : "B";
    await choose(page, strip).click();
    await expect(page.locator('#strips-panel button[aria-current="true"]')).toHaveAttribute("data-strip", strip);
    await settled(page);
  }
  await expect(page.locator("#targets-table tbody tr")).toHaveCount(35);
  // Every worker started since the page opened, closed or not: one of each kind.
  expect(started.length).toBeLessThanOrEqual(RUNNING_WORKERS);
  expect(new Set(started.map((w) => w.url())).size).toBe(started.length);
  expect(page.workers().length).toBeLessThanOrEqual(RUNNING_WORKERS);
  expect(await heldNow(page)).toEqual(before);
});

test("destroy ends every worker (a GeoTIFF export's too) and every page-wide listener and observer", async ({
  page,
}) => {
  const started = await open(page);
  await choose(page, "B").click();
  await settled(page);
  // A GeoTIFF export under way: its worker runs too.
  await page.locator("#data-menu summary").click();
  await page.locator("#export-geotiff").click();
  const exporting = page.waitForEvent("worker");
  await page.locator("#geotiff-ok").click();
  await expect(page.locator("#geotiff-progress")).toBeVisible();
  await exporting;
  const running = page.workers();
  expect(running.map((w) => w.url().replace(/.*\/([a-z]+)-worker.*/, "$1")).sort()).toEqual([
    "compare",
    "decode",
    "fit",
    "geotiff",
  ]);
  // The page's keys and drops act before.
  await page.keyboard.press("t");
  expect(await page.evaluate(() => (window as unknown as PageApp).unbend.tools.tool)).toBe("target");
  const before = await heldNow(page);
  expect(before.observers).toBeGreaterThan(0);
  expect(Object.keys(before.listeners)).toEqual(expect.arrayContaining(["document keydown", "window drop"]));
  let closed = 0;
  for (const w of running) w.on("close", () => closed++);
  await page.evaluate(() => (window as unknown as PageApp).unbend.destroy());
  // Counted from here: an export that finished before destroy (a fast machine) downloads, one ended by it does not.
  let downloads = 0;
  page.on("download", () => downloads++);
  await expect.poll(() => closed, { message: "workers closed" }).toBe(running.length);
  expect(page.workers()).toEqual([]);
  expect(started.length).toBe(running.length);
  // Nothing on the window, the document or an observer is left, and the export's dialog is gone.
  expect(await heldNow(page)).toEqual({ listeners: {}, observers: 0 });
  await expect(page.locator("dialog")).toHaveCount(0);
  await expect(page.locator("#app")).toBeEmpty();
  // A key press no longer acts; a file dragged over the page is no longer taken.
  await page.keyboard.press("v");
  expect(await page.evaluate(() => (window as unknown as PageApp).unbend.tools.tool)).toBe("target");
  const taken = await page.evaluate(() => {
    const data = new DataTransfer();
    data.items.add(new File(["id,col,row"], "t.csv", { type: "text/csv" }));
    const e = new DragEvent("dragover", { dataTransfer: data, cancelable: true });
    window.dispatchEvent(e);
    return e.defaultPrevented;
  });
  expect(taken).toBe(false);
  await page.waitForTimeout(500);
  expect(downloads).toBe(0);
});
