import type { Page } from "@playwright/test";
import { expect, openLing, settled, test } from "./fixtures";

/** The app the page exposes for tests: its history and command runner. */
interface PageApp {
  history: { current: { controls: { id: string; map: [number, number]; enabled: boolean }[] } };
  run(label: string, command: (p: unknown) => unknown): void;
}

/**
 * Move control `id` on the map by dx map units, as a drop would: one command through the
 * history, so the page redraws at once and again when the fit worker answers.
 */
const nudge = (page: Page, id: string, dx: number) =>
  page.evaluate(
    ({ id, dx }) => {
      const app = (window as unknown as { unbend: PageApp }).unbend;
      app.run(`nudge ${id}`, (p) => {
        const q = p as PageApp["history"]["current"];
        return { ...q, controls: q.controls.map((c) => (c.id === id ? { ...c, map: [c.map[0] + dx, c.map[1]] } : c)) };
      });
    },
    { id, dx },
  );

const enabledOf = (page: Page, id: string) =>
  page.evaluate(
    (id) =>
      (window as unknown as { unbend: PageApp }).unbend.history.current.controls.find((c) => c.id === id)!.enabled,
    id,
  );

/** Keep a reference to the element a selector finds now, to compare with what it finds later. */
const remember = (page: Page, key: string, selector: string) =>
  page.evaluate(
    ({ key, selector }) => {
      (window as unknown as Record<string, Element | null>)[key] = document.querySelector(selector);
    },
    { key, selector },
  );
const stillSame = (page: Page, key: string, selector: string) =>
  page.evaluate(
    ({ key, selector }) => {
      const kept = (window as unknown as Record<string, Element | null>)[key];
      return kept !== null && kept !== undefined && kept.isConnected && kept === document.querySelector(selector);
    },
    { key, selector },
  );

const controlRow = (id: string) => `#controls-table tbody tr[data-id="${id}"]`;
const targetRow = (id: string) => `#targets-table tbody tr[data-id="${id}"]`;
const controlText = (page: Page, id: string) => page.locator(controlRow(id)).textContent();

test.beforeEach(({ page }) => openLing(page));

test("Space on a control's enable box is not lost to the redraws between its keydown and keyup", async ({ page }) => {
  const box = page.getByLabel("use control D in the fit");
  await expect(box).toBeChecked();
  await box.focus();
  const before = await controlText(page, "D");
  await page.keyboard.down(" ");
  // A drop of another control redraws the tables now, and again when the fit worker answers.
  await nudge(page, "C", 0.5);
  await expect.poll(() => controlText(page, "D")).not.toBe(before);
  await settled(page);
  await page.keyboard.up(" ");
  await expect(box).not.toBeChecked();
  expect(await enabledOf(page, "D")).toBe(false);
  await expect(box).toBeFocused();
});

test("a redraw keeps each row element, and the focus on a row or its box", async ({ page }) => {
  await remember(page, "rowD", controlRow("D"));
  await remember(page, "target3", targetRow("3"));
  await page.locator(controlRow("B")).focus();
  const before = await controlText(page, "D");
  await nudge(page, "D", 0.5);
  await expect.poll(() => controlText(page, "D")).not.toBe(before);
  await settled(page);
  expect(await stillSame(page, "rowD", controlRow("D"))).toBe(true);
  expect(await stillSame(page, "target3", targetRow("3"))).toBe(true);
  await expect(page.locator(controlRow("B"))).toBeFocused();
  // Enter on the focused row still selects its control.
  await page.keyboard.press("Enter");
  await expect(page.locator(controlRow("B"))).toHaveAttribute("aria-selected", "true");
  await expect(page.locator(controlRow("D"))).toHaveAttribute("aria-selected", "false");
});

test("deleting and undoing a control removes and restores only its row, in order", async ({ page }) => {
  await remember(page, "rowA", controlRow("A"));
  await remember(page, "rowE", controlRow("E"));
  await page.getByRole("button", { name: "control C on the strip" }).click();
  await page.keyboard.press("Delete");
  await expect(page.locator("#controls-table tbody tr")).toHaveCount(4);
  expect(await stillSame(page, "rowA", controlRow("A"))).toBe(true);
  await page.keyboard.press("Control+z");
  await expect(page.locator("#controls-table tbody tr")).toHaveCount(5);
  const ids = await page
    .locator("#controls-table tbody tr")
    .evaluateAll((rows) => rows.map((r) => r.getAttribute("data-id")));
  expect(ids).toEqual(["A", "B", "C", "D", "E"]);
  expect(await stillSame(page, "rowA", controlRow("A"))).toBe(true);
  expect(await stillSame(page, "rowE", controlRow("E"))).toBe(true);
});

test("a target's label being typed survives a redraw", async ({ page }) => {
  const label = page.getByLabel("label of target 2");
  await label.fill("floe");
  await expect(label).toBeFocused();
  await nudge(page, "D", 0.5);
  await settled(page);
  await expect(label).toBeFocused();
  await expect(label).toHaveValue("floe");
  await label.press("Enter");
  await expect
    .poll(() =>
      page.evaluate(
        () =>
          (
            window as unknown as { unbend: { history: { current: { targets: { id: string; label?: string }[] } } } }
          ).unbend.history.current.targets.find((t) => t.id === "2")?.label,
      ),
    )
    .toBe("floe");
});

test("a target's label reads as ordinary text, as its floe and time do, and a click puts the caret in it", async ({
  page,
}) => {
  const label = page.getByLabel("label of target 2");
  // The field shared its class with the panes' label markers: grey like a hint, and clicks went through it to the row.
  await label.fill("floe 1");
  await label.press("Enter");
  const colour = (name: string) => page.getByLabel(`${name} of target 2`).evaluate((e) => getComputedStyle(e).color);
  const hint = await page
    .locator(".unbend-hint")
    .first()
    .evaluate((e) => getComputedStyle(e).color);
  expect(await colour("label")).toBe(await colour("floe"));
  expect(await colour("label")).toBe(await colour("time"));
  expect(await colour("label")).not.toBe(hint);
  await label.click({ timeout: 5_000 });
  await expect(label).toBeFocused();
});

test("a control's name being edited survives a redraw, and Enter leaves the focus on the renamed row", async ({
  page,
}) => {
  await page.locator(controlRow("B")).focus();
  await page.keyboard.press("F2");
  const input = page.getByLabel("new name for control B");
  await input.fill("Barrow");
  await nudge(page, "D", 0.5);
  await settled(page);
  await expect(input).toBeFocused();
  await expect(input).toHaveValue("Barrow");
  await input.press("Enter");
  await expect(page.locator(controlRow("Barrow"))).toBeFocused();
  await expect(page.locator(`${controlRow("Barrow")} td.unbend-id`)).toHaveText("Barrow");
  await expect(page.locator(controlRow("B"))).toHaveCount(0);
});
