import { readFileSync } from "node:fs";
import type { Page } from "@playwright/test";
import { readProject, stripsOf, type Project } from "../src/state";
import { expect, kept, openLing, test } from "./fixtures";

/** A project file of several strips (version 2) through the app: opened, shown, exported and autosaved with nothing lost. */

const example = readFileSync("tests/fixtures/projects-v2/two-strips.json", "utf8");
const status = (page: Page) => page.locator("#tool-status");
const current = (page: Page) =>
  page.evaluate(
    () =>
      JSON.parse(
        JSON.stringify((window as unknown as { unbend: { history: { current: unknown } } }).unbend.history.current),
      ) as Project,
  );

async function openData(page: Page): Promise<void> {
  const menu = page.locator("#data-menu");
  if ((await menu.getAttribute("open")) === null) await menu.locator("summary").click();
}

async function open(page: Page, name: string, text: string): Promise<void> {
  await openData(page);
  await page
    .locator("#import-project")
    .setInputFiles({ name, mimeType: "application/json", buffer: Buffer.from(text) });
}

test.beforeEach(({ page }) => openLing(page));

test("a project of two strips opens on its current strip, exports and reloads with every strip", async ({ page }) => {
  await open(page, "two-strips.json", example);
  await expect(status(page)).toContainText(
    "Opened two-strips.json (2 strips, 17 points in all; the strip shown: 5 controls, 2 targets)",
  );
  await expect(page.locator("#controls-table tbody tr")).toHaveCount(5);
  await expect(page.locator("#targets-table tbody tr")).toHaveCount(2);
  await expect(page.locator("#model")).toHaveValue("flightpath");
  const want = readProject(example);
  expect(await current(page)).toEqual(want);
  // The project file the Data menu writes holds both strips.
  await openData(page);
  const [d] = await Promise.all([page.waitForEvent("download"), page.locator("#export-project").click()]);
  const written = readFileSync((await d.path())!, "utf8");
  expect(JSON.parse(written).version).toBe(2);
  expect(readProject(written)).toEqual(want);
  // The autosave keeps them: a reload reopens both, the second current.
  await kept(page);
  await page.reload();
  await page.waitForFunction(() => "unbend" in window);
  await expect(page.locator("#controls-table tbody tr")).toHaveCount(5);
  const back = await current(page);
  expect(stripsOf(back).map((s) => s.strip.id)).toEqual(["pass-1", "pass-2"]);
  expect(back).toEqual(want);
});

test("a file whose ids were repaired on opening says so", async ({ page }) => {
  const d = JSON.parse(example);
  d.project.strips[1].targets[0].id = "C1";
  await open(page, "repaired.json", JSON.stringify(d, null, 1));
  await expect(status(page)).toContainText(
    "Repaired on opening: on strip pass-2, target C1 was renamed C1_1, as a control has the id C1 (one id, one point).",
  );
  expect((await current(page)).targets.map((t) => t.id)).toEqual(["C1_1", "T2"]);
});
