/** The person's steps with the keyboard only: a pane's cursor places pairs and targets, rows delete, positions are typed. */
import type { Locator, Page } from "@playwright/test";
import { expect, openLing, rows, test } from "./fixtures";

interface PageProject {
  controls: { id: string; strip: [number, number]; map: [number, number] }[];
  targets: { id: string; strip: [number, number] }[];
}
const project = (page: Page) =>
  page.evaluate(() =>
    JSON.parse(
      JSON.stringify((window as unknown as { unbend: { history: { current: PageProject } } }).unbend.history.current),
    ),
  ) as Promise<PageProject>;

/** Press Tab until the focus is on what `selector` finds (as a person tabbing through the page would). */
async function tabTo(page: Page, selector: string, most = 200): Promise<void> {
  for (let i = 0; i < most; i++) {
    await page.keyboard.press("Tab");
    if (await page.evaluate((s) => document.activeElement?.matches(s) ?? false, selector)) return;
  }
  throw new Error(`${most} presses of Tab never reached ${selector}`);
}

/** The centre of what a locator finds, in page pixels. */
async function centre(l: Locator): Promise<{ x: number; y: number }> {
  const b = (await l.boundingBox())!;
  return { x: b.x + b.width / 2, y: b.y + b.height / 2 };
}

/** The centre of what a locator finds, from the top left of a pane. */
async function inPane(l: Locator, pane: "strip" | "map"): Promise<{ x: number; y: number }> {
  const [c, b] = await Promise.all([centre(l), l.page().locator(`#${pane}-pane`).boundingBox()]);
  return { x: c.x - b!.x, y: c.y - b!.y };
}

/** Two screen points within a pixel and a half of each other (markers sit on whole pixels). */
function expectNear(a: { x: number; y: number }, b: { x: number; y: number }): void {
  expect(Math.abs(a.x - b.x), `x ${a.x} vs ${b.x}`).toBeLessThanOrEqual(1.5);
  expect(Math.abs(a.y - b.y), `y ${a.y} vs ${b.y}`).toBeLessThanOrEqual(1.5);
}

test.beforeEach(({ page }) => openLing(page));

test("a control pair from the keyboard: Tab to the strip, arrows, Enter; O to the map, arrows, Enter", async ({
  page,
}) => {
  await page.keyboard.press("p");
  await tabTo(page, "#strip-pane");
  const stripCursor = page.locator("#strip-pane .unbend-key-cursor");
  await expect(stripCursor).toBeVisible();
  await expect(page.locator("#tool-status")).toContainText("Strip cursor at col");
  const start = await inPane(stripCursor, "strip");
  for (let i = 0; i < 5; i++) await page.keyboard.press("ArrowRight");
  for (let i = 0; i < 3; i++) await page.keyboard.press("ArrowDown");
  // 4 screen pixels a press; the status line says where the cursor is, and what Enter does there.
  expectNear(await inPane(stripCursor, "strip"), { x: start.x + 20, y: start.y + 12 });
  await expect(page.locator("#tool-status")).toContainText("Enter places a new control's strip end");
  const stripAt = await centre(stripCursor);
  await page.keyboard.press("Enter");
  await expect(page.locator("#strip-pane .unbend-pending")).toHaveCount(1);
  await expect(page.locator("#map-pane .unbend-predicted")).toHaveCount(1);
  await expect(page.locator("#tool-status")).toContainText("O takes the keyboard to the map");
  // O: the map pane has the keyboard, its cursor on the predicted counterpart.
  await page.keyboard.press("o");
  await expect(page.locator("#map-pane")).toBeFocused();
  const mapCursor = page.locator("#map-pane .unbend-key-cursor");
  await expect(mapCursor).toBeVisible();
  expectNear(await centre(mapCursor), await centre(page.locator("#map-pane .unbend-predicted")));
  await page.keyboard.press("Shift+ArrowLeft");
  const mapAt = await centre(mapCursor);
  await page.keyboard.press("Enter");
  await expect(rows(page, "controls")).toHaveCount(6);
  const added = (await project(page)).controls.at(-1)!;
  expect(added.id).toBe("C1");
  // The new control's markers are where the cursors were.
  expectNear(await centre(page.getByRole("button", { name: "control C1 on the strip" })), stripAt);
  expectNear(await centre(page.getByRole("button", { name: "control C1 on the map" })), mapAt);
  await expect(page.locator("#tool-status")).toContainText("Added control C1");
});

test("a target added at the strip's cursor with Space, then deleted from its row, and back with Ctrl+Z", async ({
  page,
}) => {
  const before = await project(page);
  await page.keyboard.press("t");
  await tabTo(page, "#strip-pane");
  for (let i = 0; i < 3; i++) await page.keyboard.press("Shift+ArrowUp");
  await page.keyboard.press(" ");
  await expect(rows(page, "targets")).toHaveCount(6);
  await expect(page.locator("#tool-status")).toContainText("Enter again for another");
  expect((await project(page)).targets.map((t) => t.id)).toEqual([...before.targets.map((t) => t.id), "T1"]);
  await page.keyboard.press("Escape");
  await tabTo(page, '#targets-table tbody tr[data-id="T1"]');
  await page.keyboard.press("Delete");
  await expect(rows(page, "targets")).toHaveCount(5);
  expect((await project(page)).targets).toEqual(before.targets);
  await expect(page.locator("#tool-status")).toContainText("Deleted T1");
  // The focus stays in the table, on the row that took the deleted one's place.
  await expect(page.locator('#targets-table tbody tr[data-id="5"]')).toBeFocused();
  await page.keyboard.press("Control+z");
  await expect(rows(page, "targets")).toHaveCount(6);
  expect((await project(page)).targets.at(-1)!.id).toBe("T1");
});

test("a control's typed map X moves it, one undoable step; a bad Y is refused next to its field, nothing moved", async ({
  page,
}) => {
  const before = await project(page);
  const a = before.controls.find((c) => c.id === "A")!;
  await tabTo(page, '#controls-table tbody tr[data-id="A"]');
  await page.keyboard.press("e");
  await expect(page.getByLabel("col of control A on the strip")).toBeFocused();
  await page.keyboard.press("Tab");
  await page.keyboard.press("Tab");
  const x = page.getByLabel("X of control A on the map");
  await expect(x).toBeFocused();
  await page.keyboard.press("Control+a");
  await page.keyboard.type("12.5");
  await page.keyboard.press("Enter");
  await expect
    .poll(async () => (await project(page)).controls.find((c) => c.id === "A")!.map)
    .toEqual([12.5, a.map[1]]);
  expect((await project(page)).controls.find((c) => c.id === "A")!.strip).toEqual(a.strip);
  await expect(page.locator('#controls-table tbody tr[data-id="A"]')).toBeFocused();
  await expect(page.locator('#controls-table tbody tr[data-id="A"] td').nth(5)).toHaveText("12.500");
  await page.keyboard.press("Control+z");
  await expect.poll(async () => (await project(page)).controls).toEqual(before.controls);

  // A bad value: the field says what is wrong, the status line says which control, and nothing moves.
  const undone = await project(page);
  await page.keyboard.press("e");
  await page.keyboard.press("Tab");
  await page.keyboard.press("Tab");
  await page.keyboard.press("Tab");
  const y = page.getByLabel("Y of control A on the map");
  await page.keyboard.press("Control+a");
  await page.keyboard.type("12,5x");
  await page.keyboard.press("Enter");
  await expect(y).toHaveAttribute("aria-invalid", "true");
  await expect(y).toBeFocused();
  await expect(page.locator('#controls-table tbody tr[data-id="A"] td').nth(6)).toContainText(
    'Y: "12,5x" is not a number',
  );
  await expect(page.locator("#tool-status")).toContainText('Control A not moved: Y: "12,5x" is not a number');
  expect(await project(page)).toEqual(undone);
  await page.keyboard.press("Escape");
  await expect(page.locator('#controls-table tbody tr[data-id="A"]')).toBeFocused();
  await expect(y).toHaveCount(0);
  expect(await project(page)).toEqual(undone);
});

test("the flight line from the keyboard: L, Enter at its start, Shift+arrows along, Enter; the view follows the cursor", async ({
  page,
}) => {
  await page.keyboard.press("l");
  await tabTo(page, "#strip-pane");
  const cursor = page.locator("#strip-pane .unbend-key-cursor");
  await page.keyboard.press("Enter");
  await expect(page.locator("#strip-pane .unbend-pending")).toHaveCount(1);
  const centreBefore = await page.evaluate(() =>
    (window as unknown as { unbend: { strip: { map: { getCenter(): { lng: number } } } } }).unbend.strip.map
      .getCenter()
      .toString(),
  );
  // Far past the pane's right edge: the cursor stays in the pane, and the view moves with it.
  const width = (await page.locator("#strip-pane").boundingBox())!.width;
  for (let i = 0; i < Math.ceil(width / 40) + 5; i++) await page.keyboard.press("Shift+ArrowRight");
  const at = await inPane(cursor, "strip");
  expect(at.x).toBeGreaterThan(0);
  expect(at.x).toBeLessThan(width);
  const centreAfter = await page.evaluate(() =>
    (window as unknown as { unbend: { strip: { map: { getCenter(): { lng: number } } } } }).unbend.strip.map
      .getCenter()
      .toString(),
  );
  expect(centreAfter).not.toBe(centreBefore);
  await page.keyboard.press("Enter");
  await expect(page.locator("#tool-status")).toContainText("Flight line drawn");
  const line = await page.evaluate(
    () =>
      (
        window as unknown as {
          unbend: { history: { current: { strip: { line: { p0: [number, number]; p1: [number, number] } } } } };
        }
      ).unbend.history.current.strip.line,
  );
  // Along the row the cursor stayed on, to the right.
  expect(line.p1[1]).toBeCloseTo(line.p0[1], 6);
  expect(line.p1[0]).toBeGreaterThan(line.p0[0]);
  await expect(page.locator("#tool-select")).toHaveAttribute("aria-pressed", "true");
});

test("after a click the pointer is the cursor: Enter adds nothing at the keyboard cursor's old place", async ({
  page,
}) => {
  const strip = page.locator("#strip-pane");
  // The keyboard cursor placed somewhere, then the pane left; the target tool on.
  await tabTo(page, "#strip-pane");
  for (let i = 0; i < 3; i++) await page.keyboard.press("Shift+ArrowUp");
  await page.locator("#tool-status").click();
  await page.keyboard.press("t");
  const before = (await project(page)).targets.length;
  // A click on the pane, Enter, a click elsewhere on it (a target there), Enter.
  const box = (await strip.boundingBox())!;
  await page.mouse.click(box.x + 0.3 * box.width, box.y + 0.5 * box.height);
  await page.keyboard.press("Enter");
  await page.mouse.click(box.x + 0.6 * box.width, box.y + 0.6 * box.height);
  await expect(page.locator("#tool-status")).not.toContainText("cursor at");
  await page.keyboard.press("Enter");
  await page.waitForTimeout(300);
  const after = (await project(page)).targets;
  // Each click added a target where it was; neither Enter added one.
  expect(after.length - before).toBe(2);
});
