/**
 * A new project: New with its map's units, the strip and map opened into it, its exports named
 * after it, its advice while it is empty. The list and the rest of a person's projects:
 * projects.spec.ts.
 */
import { readFileSync } from "node:fs";
import type { Page } from "@playwright/test";
import { readProject } from "../src/state";
import { clickPane, expect, kept, newProject, ready, rows, settled, status, test } from "./fixtures";
import { current, MAP, names, STRIP } from "./projects-fixtures";

async function exported(page: Page, button: string): Promise<{ name: string; text: string }> {
  const menu = page.locator("#data-menu");
  if ((await menu.getAttribute("open")) === null) await menu.locator("summary").click();
  const [d] = await Promise.all([page.waitForEvent("download"), page.locator(button).click()]);
  return { name: d.suggestedFilename(), text: readFileSync((await d.path())!, "utf8") };
}

test("a fresh load, New: a named, empty project with its units shown; strip and map opened into it; exports named after it; a reload reopens it", async ({
  page,
}) => {
  await page.goto("/");
  await expect(rows(page, "targets")).toHaveCount(5);
  await newProject(page, "Beaufort 1974, strip 3");
  // Empty: no controls, no targets, no image; the units plainly shown; no sample's tables, no Reset to sample.
  await expect(rows(page, "controls")).toHaveCount(0);
  await expect(rows(page, "targets")).toHaveCount(0);
  expect((await current(page)).strip.image).toBeUndefined();
  await expect(page).toHaveTitle("Beaufort 1974, strip 3 · unbend");
  await expect(page.locator("#notice")).toContainText(
    'New project "Beaufort 1974, strip 3": empty, with a planar map in km',
  );
  await expect(page.locator("#strip-invite")).toBeVisible();
  await expect(page.locator("#strip-invite")).toContainText("Start with the strip image");
  await expect(page.locator("#map-invite")).toContainText("This map is planar, in km (1 km per unit)");
  await expect(page.locator("#map-units")).toHaveValue("km");
  await expect(page.locator("#map-km")).toHaveValue("1");
  await expect(page.locator("#paper")).toHaveCount(0);
  await expect(page.locator("#reset")).toBeHidden();
  // No controls, so no fit: the geometry's refusal, and what to do about it on this page.
  await expect(page.locator("#diagnostics [role=alert]")).toHaveText(
    "need at least 2 enabled controls, got 0. On this page: place 2 control pairs with Control pair (P): click a point on the strip, then the same point on the map.",
  );
  // The strip: a placeholder flight line gives way to the image's middle row (not "fits it and stays").
  await page.locator("#open-strip-image").setInputFiles({ name: "strip3.png", mimeType: "image/png", buffer: STRIP });
  await expect(status(page)).toContainText("Opened strip3.png");
  await expect(status(page)).toContainText("The flight line is its middle row for now");
  expect((await current(page)).strip.line).toMatchObject({ p0: [0, 20], p1: [120, 20] });
  await expect(page.locator("#strip-invite")).toBeHidden();
  await page.locator("#open-map-image").setInputFiles({ name: "chart.png", mimeType: "image/png", buffer: MAP });
  await expect(status(page)).toContainText("Opened chart.png");
  await expect(page.locator("#map-invite")).toBeHidden();
  // Three controls and a target.
  await page.locator("#tool-pair").click();
  for (const [sx, mx, my] of [
    [0.2, 0.25, 0.5],
    [0.5, 0.5, 0.45],
    [0.8, 0.75, 0.5],
  ] as const) {
    await clickPane(page, "strip", sx, 0.5);
    await clickPane(page, "map", mx, my);
  }
  await expect(rows(page, "controls")).toHaveCount(3);
  await page.locator("#tool-target").click();
  await clickPane(page, "strip", 0.6, 0.4);
  await expect(rows(page, "targets")).toHaveCount(1);
  await settled(page);
  // The exports carry the project's name.
  const csv = await exported(page, "#export-csv");
  expect(csv.name).toBe("Beaufort-1974-strip-3-targets.csv");
  const points = await exported(page, "#export-points");
  expect(points.name).toBe("Beaufort-1974-strip-3-controls.points");
  const file = await exported(page, "#export-project");
  expect(file.name).toBe("Beaufort-1974-strip-3.unbend.json");
  const saved = readProject(file.text);
  expect(saved.name).toBe("Beaufort 1974, strip 3");
  expect(saved.map).toMatchObject({ kind: "planar", units: "km", kmPerUnit: 1 });
  expect(saved.controls).toHaveLength(3);
  const before = await current(page);
  await kept(page);
  // A reload opens it again, images and all; the list holds it and nothing made from the sample.
  await page.reload();
  await ready(page);
  await expect(page.locator("#notice")).toContainText('Reopened your autosaved project "Beaufort 1974, strip 3"');
  expect(await current(page)).toEqual(before);
  await expect(page.locator("#strip-pane .unbend-image-layer canvas").first()).toBeAttached();
  await expect(page.locator("#map-pane .unbend-image-layer canvas").first()).toBeAttached();
  await page.locator("#projects-button").click();
  await expect(names(page)).toHaveText(["Beaufort 1974, strip 3 (open)"]);
  // And a fresh load of the page's root opens it too (the project opened last).
  await page.goto("/");
  await ready(page);
  await expect(page.locator("#project-name")).toHaveValue("Beaufort 1974, strip 3");
});

test("New, other units typed without their radio: what was typed is made; each label picks its own control", async ({
  page,
}) => {
  await page.goto("/");
  await expect(rows(page, "targets")).toHaveCount(5);
  await page.locator("#projects-button").click();
  await page.locator("#project-new").click();
  const dialog = page.locator("dialog#new-project");
  const inKm = dialog.getByRole("radio", { name: "planar, in kilometres" }),
    inUnits = dialog.getByRole("radio", { name: "planar, in other units" });
  // The fields by their labels' names: a label naming a radio of the same id leaves them unnamed.
  const unit = dialog.getByRole("textbox", { name: "unit", exact: true }),
    km = dialog.getByRole("spinbutton", { name: "km per unit" });
  await expect(inKm).toBeChecked();
  // Each label names its own control: the fields' labels focus the fields, not a radio.
  await dialog.locator("label", { hasText: "km per unit" }).click();
  await expect(km).toBeFocused();
  await expect(inUnits).toBeChecked();
  await dialog.locator("label", { hasText: "planar, in kilometres" }).click();
  await expect(inKm).toBeChecked();
  // Typing in the fields, radio untouched, chooses other units.
  await page.locator("#new-project-name").fill("Nautical miles");
  await unit.fill("nmi");
  await km.fill("1.852");
  await expect(inUnits).toBeChecked();
  await page.locator("#new-project-ok").click();
  await page.waitForURL(/[?&]project=p-/);
  await ready(page);
  await expect(page.locator("#project-name")).toHaveValue("Nautical miles");
  await expect(page.locator("#map-units")).toHaveValue("nmi");
  await expect(page.locator("#map-km")).toHaveValue("1.852");
  await expect(page.locator("#map-projection")).toHaveText("planar: nmi, 1 unit = 1.852 km");
  expect((await current(page)).map).toEqual({ kind: "planar", units: "nmi", kmPerUnit: 1.852 });
});

test("a new project's advice in Diagnostics holds while it is empty: it goes with the strip image, and an undo does not bring it back", async ({
  page,
}) => {
  await page.goto("/");
  await expect(rows(page, "targets")).toHaveCount(5);
  await newProject(page, "Beaufort 1974, strip 4");
  const notice = page.locator("#notice");
  await expect(notice).toContainText('New project "Beaufort 1974, strip 4": empty, with a planar map in km');
  // The map image alone: still no strip, no point, and the advice (open the strip image first) still holds.
  await page.locator("#open-map-image").setInputFiles({ name: "chart.png", mimeType: "image/png", buffer: MAP });
  await expect(status(page)).toContainText("Opened chart.png");
  await expect(notice).toContainText("Open the strip image first.");
  await page.locator("#open-strip-image").setInputFiles({ name: "strip4.png", mimeType: "image/png", buffer: STRIP });
  await expect(status(page)).toContainText("Opened strip4.png");
  await expect(notice).toHaveText("");
  // Undone, the project is empty of a strip again, but the advice was read: it stays gone.
  await page.keyboard.press("Control+z");
  await expect.poll(async () => (await current(page)).strip.image).toBeUndefined();
  await expect(notice).toHaveText("");
});
