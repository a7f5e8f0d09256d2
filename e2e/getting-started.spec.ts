/** Getting started: ? opens it (the five steps) with the shortcuts; the paper's tables only on the Ling sample. */
import { expect, newProject, rows, test } from "./fixtures";

test("? gives getting started (the five steps) with the shortcuts; the paper's tables only on the Ling sample", async ({
  page,
}) => {
  await page.goto("/");
  await expect(rows(page, "targets")).toHaveCount(5);
  await expect(page.locator("#paper")).toBeVisible();
  await page.keyboard.press("?");
  const help = page.getByRole("dialog");
  await expect(help.locator("#getting-started-title")).toHaveText("Getting started");
  await expect(help.locator("#getting-started")).toContainText("Projects, New project");
  const steps = help.locator("#getting-started ol > li");
  await expect(steps).toHaveCount(5);
  expect(await steps.locator("strong").allTextContents()).toEqual([
    "Strip",
    "Flight line",
    "Map",
    "Controls",
    "Targets",
  ]);
  await expect(steps.nth(1)).toContainText("press L");
  await expect(help.locator("#shortcuts-title")).toHaveText("Keyboard shortcuts");
  // It opens at its top, on a small laptop's screen too: the focus it takes is its Close button, first in it.
  await expect(help.getByRole("button", { name: "Close" })).toBeFocused();
  await expect(help.locator("#getting-started-title")).toBeInViewport();
  await page.keyboard.press("Escape");
  await page.setViewportSize({ width: 1024, height: 640 });
  await page.keyboard.press("?");
  await expect(help.locator("#getting-started-title")).toBeInViewport();
  await expect(steps.first()).toBeInViewport();
  await page.keyboard.press("Escape");
  await page.setViewportSize({ width: 1280, height: 800 });
  await expect(help).toBeHidden();
  await page.goto("/?sample=chukchi");
  await expect(rows(page, "targets")).toHaveCount(36);
  await expect(page.locator("#paper")).toHaveCount(0);
  await newProject(page, "No tables here");
  await expect(page.locator("#paper")).toHaveCount(0);
  // An empty map's grid reads in plain numbers, its line at 0 as 0 (it read "X -5.55112e-17").
  const gridLabels = page.locator("#map-pane .unbend-grid-label");
  await expect.poll(async () => (await gridLabels.allTextContents()).length).toBeGreaterThan(0);
  const texts = await gridLabels.allTextContents();
  expect(texts.filter((t) => /e-?\d/.test(t))).toEqual([]);
  expect(texts).toContain("X 0");
});
