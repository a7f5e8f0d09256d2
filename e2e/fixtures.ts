import { test as base, expect } from "@playwright/test";

/** What the page said wrong: console errors and page errors, and requests that left localhost. */
export interface Watched {
  readonly errors: string[];
  readonly external: string[];
}

/**
 * Every test's page records console errors, page errors and any request that leaves localhost,
 * and the test fails if there were any (an automatic fixture: no test needs to ask for it). A
 * test that provokes an error on purpose takes `watched`, checks it, and empties `errors`.
 */
export const test = base.extend<{ watched: Watched }>({
  watched: [
    async ({ page }, use) => {
      const errors: string[] = [];
      const external: string[] = [];
      page.on("console", (m) => {
        if (m.type() === "error") errors.push(m.text());
      });
      page.on("pageerror", (e) => errors.push(e.message));
      page.on("request", (r) => {
        const url = new URL(r.url());
        if (!["127.0.0.1", "localhost", "[::1]"].includes(url.hostname) && !["data:", "blob:"].includes(url.protocol)) {
          external.push(r.url());
        }
      });
      const watched = { errors, external };
      await use(watched);
      expect(errors, "console errors").toEqual([]);
      expect(external, "requests beyond localhost").toEqual([]);
    },
    { auto: true },
  ],
});

export { expect };

/** Wait until the full fit (leave-one-out, in the fit worker) has answered for the current project. */
export async function settled(page: import("@playwright/test").Page): Promise<void> {
  await expect(page.locator("#fit-status")).not.toHaveAttribute("aria-busy", "true");
}

/** Wait until every autosave write asked for so far (project, session, images) has reached the browser's storage. */
export async function kept(page: import("@playwright/test").Page): Promise<void> {
  await page.evaluate(() =>
    (window as unknown as { unbend: { autosave?: { flushed(): Promise<void> } } }).unbend.autosave?.flushed(),
  );
}

/**
 * Make the browser's storage refuse writes from the next page load on, as a full disk does:
 * IndexedDB puts of `what` ("all", or only Blobs: "images"), and with "all" localStorage too.
 */
export async function refuseStorage(page: import("@playwright/test").Page, what: "all" | "images"): Promise<void> {
  await page.addInitScript((what) => {
    const full = () => new DOMException("The quota has been exceeded.", "QuotaExceededError");
    const put = IDBObjectStore.prototype.put;
    IDBObjectStore.prototype.put = function (this: IDBObjectStore, value: unknown, key?: IDBValidKey) {
      if (what === "all" || value instanceof Blob) throw full();
      return put.call(this, value, key);
    };
    if (what === "all") {
      Storage.prototype.setItem = function () {
        throw full();
      };
    }
  }, what);
}

/** Open the Ling 1978 sample and wait until its five test points are projected and the full fit has answered. */
export async function openLing(page: import("@playwright/test").Page): Promise<void> {
  await page.goto("/");
  await expect(page.locator("#targets-table tbody tr")).toHaveCount(5);
  await settled(page);
}

/**
 * Make the sample open in the page one's own copy (Save as my own project), as its first edit
 * would: from then on undo goes back to the copy, never to the sample as shipped.
 */
export async function ownCopy(page: import("@playwright/test").Page): Promise<void> {
  await page.locator("#project-save-own").click();
  await expect(page.locator("#project-name")).toHaveValue(/\(copy( \d+)?\)$/);
}

/** Wait until the page's app is up (`window.unbend`, which the app exposes for tests). */
export const ready = (page: import("@playwright/test").Page) => page.waitForFunction(() => "unbend" in window);

/** Click a pane at a fraction of its width and height. */
export async function clickPane(
  page: import("@playwright/test").Page,
  pane: "strip" | "map",
  fx: number,
  fy: number,
): Promise<void> {
  const box = (await page.locator(`#${pane}-pane`).boundingBox())!;
  await page.mouse.click(box.x + fx * box.width, box.y + fy * box.height);
}

/** The status line under the header, where the app says what it did or refused. */
export const status = (page: import("@playwright/test").Page) => page.locator("#tool-status");

/** The body rows of a table by its name: "controls", "targets", ... */
export const rows = (page: import("@playwright/test").Page, table: string) => page.locator(`#${table}-table tbody tr`);

/** Projects, New project, a name, the map as offered (planar in km), Create: the new project's page. */
export async function newProject(page: import("@playwright/test").Page, name: string): Promise<void> {
  await page.locator("#projects-button").click();
  await page.locator("#project-new").click();
  await page.locator("#new-project-name").fill(name);
  await page.locator("#new-project-ok").click();
  await page.waitForURL(/[?&]project=p-/);
  await ready(page);
  await expect(page.locator("#project-name")).toHaveValue(name);
}

/**
 * Each body row of `#<table>-table` (targets, controls) as its cells' text keyed by its column's
 * header ("id", "X", "error estimate (km)"): tests read a cell by its column's name, not its place.
 */
export async function tableRows(
  page: import("@playwright/test").Page,
  table: string,
): Promise<Record<string, string>[]> {
  return page.locator(`#${table}-table`).evaluate((t) => {
    const head = Array.from(t.querySelectorAll("thead th"), (th) => th.textContent ?? "");
    return Array.from(t.querySelectorAll("tbody tr"), (tr) =>
      Object.fromEntries(Array.from(tr.querySelectorAll("td"), (td, i) => [head[i] ?? `#${i}`, td.textContent ?? ""])),
    );
  });
}

/** The value of the first column whose header starts with `prefix` ("leave-one-out (" whatever the unit). */
export function cellStarting(row: Record<string, string>, prefix: string): string | undefined {
  const key = Object.keys(row).find((k) => k.startsWith(prefix));
  return key === undefined ? undefined : row[key];
}

/** Hold back the page's requests for `url` until the function this returns lets them through. */
export async function holdBack(page: import("@playwright/test").Page, url: string | RegExp): Promise<() => void> {
  let release = () => {};
  const held = new Promise<void>((done) => (release = done));
  await page.route(url, async (route) => {
    await held;
    await route.continue();
  });
  return () => release();
}
