/** The strips list on the two-pass sample: choose, rename, move, delete, add, each undone; kept over a reload; keyboard and axe. */
import AxeBuilder from "@axe-core/playwright";
import type { Page } from "@playwright/test";
import { expect, kept, ownCopy, settled, test } from "./fixtures";

const panel = (page: Page) => page.locator("#strips-panel");
const names = (page: Page) => panel(page).locator('li button[data-action="choose"]').allTextContents();
const currentName = (page: Page) => panel(page).locator('button[aria-current="true"]');
const action = (page: Page, strip: string, a: string) =>
  panel(page).locator(`button[data-strip="${strip}"][data-action="${a}"]`);
const undo = (page: Page) => page.locator("#undo").click();
const controls = (page: Page) => page.locator("#controls-table tbody tr");
const targets = (page: Page) => page.locator("#targets-table tbody tr");

test.beforeEach(async ({ page }) => {
  await page.goto("/?sample=chukchi-two-pass");
  await expect(targets(page).first()).toBeVisible();
  await settled(page);
});

test("the list names both strips, the first current; choosing shows that strip and clears the selection; undo", async ({
  page,
}) => {
  expect(await names(page)).toEqual(["Pass A, 16 April 2024", "Pass B, 17 April 2024"]);
  await expect(currentName(page)).toHaveText("Pass A, 16 April 2024");
  // Strip A: 9 controls, 35 floes (docs/two-pass.md); B: 9 and 33.
  await expect(controls(page)).toHaveCount(9);
  await expect(targets(page)).toHaveCount(35);
  await controls(page).first().click();
  await expect(controls(page).first()).toHaveAttribute("aria-selected", "true");
  await action(page, "B", "choose").click();
  await expect(currentName(page)).toHaveText("Pass B, 17 April 2024");
  await expect(targets(page)).toHaveCount(33);
  await expect(page.locator('#controls-table tbody tr[aria-selected="true"]')).toHaveCount(0);
  await undo(page);
  await expect(currentName(page)).toHaveText("Pass A, 16 April 2024");
  await expect(targets(page)).toHaveCount(35);
});

test("rename: Enter renames, an overlong name is refused, Esc leaves it; undo puts the name back", async ({ page }) => {
  await action(page, "B", "rename").click();
  const field = panel(page).locator('input[data-strip="B"]');
  await expect(field).toBeFocused();
  await field.fill("x".repeat(201));
  await field.press("Enter");
  await expect(page.locator("#tool-status")).toContainText("Not renamed: a strip's name is at most 200 characters");
  await field.fill("<b>second</b> pass");
  await field.press("Enter");
  expect(await names(page)).toEqual(["Pass A, 16 April 2024", "<b>second</b> pass"]);
  await expect(panel(page).locator("b")).toHaveCount(0);
  await expect(action(page, "B", "rename")).toBeFocused();
  await action(page, "A", "rename").click();
  await panel(page).locator('input[data-strip="A"]').press("Escape");
  expect(await names(page)).toEqual(["Pass A, 16 April 2024", "<b>second</b> pass"]);
  await undo(page);
  expect(await names(page)).toEqual(["Pass A, 16 April 2024", "Pass B, 17 April 2024"]);
});

test("move down and up, the current strip staying current, each strip its colour; undo", async ({ page }) => {
  await expect(action(page, "A", "up")).toBeDisabled();
  const swatches = () =>
    Promise.all(
      ["A", "B"].map((id) =>
        action(page, id, "choose")
          .locator(".unbend-strip-swatch")
          .evaluate((e) => getComputedStyle(e).backgroundColor),
      ),
    );
  const colours = await swatches();
  expect(colours[0]).not.toBe(colours[1]);
  await action(page, "A", "down").click();
  expect(await names(page)).toEqual(["Pass B, 17 April 2024", "Pass A, 16 April 2024"]);
  await expect(currentName(page)).toHaveText("Pass A, 16 April 2024");
  expect(await swatches()).toEqual(colours);
  await expect(action(page, "A", "down")).toBeDisabled();
  await undo(page);
  expect(await names(page)).toEqual(["Pass A, 16 April 2024", "Pass B, 17 April 2024"]);
  await action(page, "B", "up").click();
  expect(await names(page)).toEqual(["Pass B, 17 April 2024", "Pass A, 16 April 2024"]);
});

test("delete a strip with its points, never the last; undo brings it back", async ({ page }) => {
  await action(page, "A", "delete").click();
  expect(await names(page)).toEqual(["Pass B, 17 April 2024"]);
  await expect(currentName(page)).toHaveText("Pass B, 17 April 2024");
  await expect(targets(page)).toHaveCount(33);
  await expect(page.locator("#tool-status")).toContainText("Deleted strip Pass A, 16 April 2024");
  await expect(action(page, "B", "delete")).toBeDisabled();
  // One strip: no legs, so no arrow and no row.
  await expect(page.locator("#map-pane .unbend-drift-head")).toHaveCount(0);
  await undo(page);
  expect(await names(page)).toEqual(["Pass A, 16 April 2024", "Pass B, 17 April 2024"]);
  await expect(currentName(page)).toHaveText("Pass A, 16 April 2024");
  await expect(page.locator("#map-pane .unbend-drift-head")).toHaveCount(33);
});

test("add an empty strip, current; undo takes it away", async ({ page }) => {
  await panel(page).locator('button[data-action="add"]').click();
  expect(await names(page)).toEqual(["Pass A, 16 April 2024", "Pass B, 17 April 2024", "S1"]);
  await expect(currentName(page)).toHaveText("S1");
  await expect(controls(page)).toHaveCount(0);
  await undo(page);
  expect(await names(page)).toEqual(["Pass A, 16 April 2024", "Pass B, 17 April 2024"]);
  await expect(currentName(page)).toHaveText("Pass A, 16 April 2024");
});

test("a reload keeps the strips, their order and names, and the current one", async ({ page }) => {
  await ownCopy(page);
  await action(page, "B", "up").click();
  await action(page, "B", "rename").click();
  await panel(page).locator('input[data-strip="B"]').fill("second pass");
  await panel(page).locator('input[data-strip="B"]').press("Enter");
  await action(page, "A", "choose").click();
  await action(page, "B", "choose").click();
  await expect(currentName(page)).toHaveText("second pass");
  await kept(page);
  await page.reload();
  await page.waitForFunction(() => "unbend" in window);
  await settled(page);
  expect(await names(page)).toEqual(["second pass", "Pass A, 16 April 2024"]);
  await expect(currentName(page)).toHaveText("second pass");
  await expect(targets(page)).toHaveCount(33);
});

test("the list from the keyboard: Tab reaches its buttons, Enter chooses; no serious WCAG 2.2 AA violation", async ({
  page,
}) => {
  await action(page, "A", "choose").focus();
  await page.keyboard.press("Tab"); // A's Rename
  await page.keyboard.press("Tab"); // A's down (up is disabled)
  await expect(action(page, "A", "down")).toBeFocused();
  await page.keyboard.press("Tab"); // A's delete
  await page.keyboard.press("Tab"); // B's name
  await expect(action(page, "B", "choose")).toBeFocused();
  await page.keyboard.press("Enter");
  await expect(currentName(page)).toHaveText("Pass B, 17 April 2024");
  await expect(action(page, "B", "choose")).toBeFocused();
  const result = await new AxeBuilder({ page })
    .include("#strips-panel")
    .withTags(["wcag2a", "wcag2aa", "wcag21a", "wcag21aa", "wcag22aa"])
    .analyze();
  expect(result.violations.filter((v) => v.impact === "serious" || v.impact === "critical")).toEqual([]);
});
