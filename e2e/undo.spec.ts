/** Undo's label: it names what it undid (and redo what it redid), and switching the model several times in a row is one step. */
import { clickPane, expect, rows, settled, status, test } from "./fixtures";

test("undo names what it undid; switching the model several times in a row is one step", async ({ page }) => {
  await page.goto("/");
  await expect(rows(page, "targets")).toHaveCount(5);
  await settled(page);
  await page.keyboard.press("t");
  await clickPane(page, "strip", 0.4, 0.3);
  await expect(rows(page, "targets")).toHaveCount(6);
  await page.keyboard.press("Escape");
  await page.keyboard.press("Control+z");
  await expect(status(page)).toHaveText("Undid: added target T1.");
  await expect(rows(page, "targets")).toHaveCount(5);
  await page.keyboard.press("Control+Shift+z");
  await expect(status(page)).toHaveText("Redid: added target T1.");
  await expect(rows(page, "targets")).toHaveCount(6);
  for (const m of ["ling1978", "affine", "tps", "helmert"]) await page.locator("#model").selectOption(m);
  await expect(page.locator("#undo")).toHaveAttribute("title", "undo switch the model to helmert (Ctrl+Z)");
  await page.locator("#undo").click();
  await expect(status(page)).toHaveText("Undid: switched the model to helmert.");
  await expect(page.locator("#model")).toHaveValue("flightpath");
  await expect(rows(page, "targets")).toHaveCount(6);
  await page.locator("#undo").click();
  await expect(status(page)).toHaveText("Undid: added target T1.");
  await expect(rows(page, "targets")).toHaveCount(5);
});
