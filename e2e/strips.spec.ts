import { readFileSync } from "node:fs";
import type { Page } from "@playwright/test";
import { readProject, stripsOf, type Project } from "../src/state";
import { expect, kept, openLing, refuseStorage, status, test } from "./fixtures";

/** A project file of several strips (version 2) through the app: opened, shown, exported and autosaved with nothing lost. */

const example = readFileSync("tests/fixtures/projects-v2/two-strips.json", "utf8");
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

test("a project of two strips on a full disk: the status says so, and the file it offers holds both strips", async ({
  page,
}) => {
  await refuseStorage(page, "all");
  await page.reload();
  await expect(page.locator("#targets-table tbody tr")).toHaveCount(5);
  await open(page, "two-strips.json", example);
  // Nowhere to keep it as a project of its own: offered in place of the sample, asked first.
  await expect(page.locator("#replace-confirm")).toContainText("cannot be kept as a project of its own");
  await page.locator("#replace-confirm-ok").click();
  await expect(status(page)).toContainText("Opened two-strips.json (2 strips");
  await expect(status(page)).toContainText("in place of the project; Ctrl+Z puts the previous project back");
  // An edit on the first strip, through the strips list: it is the project's, not the page's.
  await page.getByRole("button", { name: "Show strip 1 March, morning" }).click();
  await page.locator("#model").selectOption("ling1978");
  await expect(page.locator("#autosave-status")).toContainText("storage is full");
  // The Data menu, open since the file was opened, lies over the notice: closed first.
  await page.locator("#data-menu summary").click();
  const [d] = await Promise.all([page.waitForEvent("download"), page.locator("#autosave-export").click()]);
  const back = readProject(readFileSync((await d.path())!, "utf8"));
  expect(stripsOf(back).map((s) => [s.strip.id, s.model])).toEqual([
    ["pass-1", "ling1978"],
    ["pass-2", "flightpath"],
  ]);
  expect(back).toEqual(await current(page));
});

test("a bad file is refused with its line and JSON path, and the project of two strips stays as it was", async ({
  page,
}) => {
  await open(page, "two-strips.json", example);
  await expect(status(page)).toContainText("Opened two-strips.json (2 strips");
  const before = await current(page);
  const bad = example.replace(
    '"map": [44.0, -14.2], "enabled": true },\n     { "id": "C5", "strip": [1110',
    '"map": [44.0, "x"], "enabled": true },\n     { "id": "C5", "strip": [1110',
  );
  expect(bad).not.toBe(example);
  await open(page, "bad.json", bad);
  const line = bad.split("\n").findIndex((l) => l.includes('"x"')) + 1;
  await expect(page.locator("#notice, #tool-status").filter({ hasText: "bad.json" }).first()).toContainText(
    `bad.json:${line}`,
  );
  await expect(page.locator("#notice, #tool-status").filter({ hasText: "bad.json" }).first()).toContainText(
    "strips[1].controls[2].map",
  );
  expect(await current(page)).toEqual(before);
});

test("a second tab's edit to a project of two strips is not overwritten by the first tab", async ({ page }) => {
  await open(page, "two-strips.json", example);
  await expect(status(page)).toContainText("Opened two-strips.json (2 strips");
  await kept(page);
  const tab = await page.context().newPage();
  await tab.goto(page.url());
  await expect(tab.locator("#controls-table tbody tr")).toHaveCount(5);
  await tab.getByRole("button", { name: "Rename 1 March, morning" }).click();
  await tab.getByRole("textbox", { name: "New name of strip 1 March, morning" }).fill("first pass");
  await tab.keyboard.press("Enter");
  await expect(tab.getByRole("button", { name: "Show strip first pass" })).toBeVisible();
  await kept(tab);
  await tab.close();
  await page.locator("#model").selectOption("affine");
  await expect(page.locator("#autosave-status")).toContainText("Another tab saved this project");
  await kept(page);
  await page.reload();
  await page.waitForFunction(() => "unbend" in window);
  const back = await current(page);
  expect(stripsOf(back).map((s) => [s.strip.id, s.strip.name ?? ""])).toEqual([
    ["pass-1", "first pass"],
    ["pass-2", "2 March, morning"],
  ]);
  expect(stripsOf(back)[1]!.model).toBe("flightpath");
});
