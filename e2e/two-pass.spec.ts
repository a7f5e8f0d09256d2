/** The two-pass sample in the app: every strip's floes through its own fit, drift arrows, the tracks table against the truth, the export equal to `unbend tracks`. */
import { execFileSync } from "node:child_process";
import { mkdtempSync, readFileSync, writeFileSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import type { Page } from "@playwright/test";
import { expect, settled, test } from "./fixtures";

const truth = JSON.parse(readFileSync("public/samples/chukchi-two-pass/truth.json", "utf8")) as {
  legs: { floe: string; dXKm: number; dYKm: number; speedKmPerDay: number }[];
};

async function openTwoPass(page: Page): Promise<void> {
  await page.goto("/?sample=chukchi-two-pass");
  await expect(page.locator("#targets-table tbody tr").first()).toBeVisible();
  await settled(page);
}

async function download(page: Page, button: string): Promise<string> {
  if (!(await page.locator("#data-menu").evaluate((d) => (d as HTMLDetailsElement).open)))
    await page.locator("#data-menu summary").click();
  const [d] = await Promise.all([page.waitForEvent("download"), page.locator(button).click()]);
  return readFileSync((await d.path())!, "utf8");
}

test("the two-pass sample: an arrow per leg, the tracks table's errors against truth.json", async ({ page }) => {
  await openTwoPass(page);
  // truth.json's 33 legs: a head per leg on the map, a row per leg in the table.
  await expect(page.locator("#map-pane .unbend-drift-head")).toHaveCount(truth.legs.length);
  const rows = page.locator("#tracks-table tbody tr");
  await expect(rows).toHaveCount(truth.legs.length);
  const heads = await page.locator("#tracks-table thead th").allTextContents();
  const col = (name: string) => heads.indexOf(name);
  expect(col("error vs truth (km)")).toBeGreaterThan(0);
  const cells = await rows.evaluateAll((trs) =>
    trs.map((tr) => [...tr.querySelectorAll("td, th")].map((c) => c.textContent ?? "")),
  );
  const errors: number[] = [];
  for (const r of cells) {
    const want = truth.legs.find((l) => l.floe === r[col("floe")])!;
    expect(r[col("from strip")]).toBe("A");
    expect(r[col("to strip")]).toBe("B");
    const error = Number(r[col("error vs truth (km)")]);
    // The error is the leg's displacement against the true one (table rounding: 1 m per coordinate).
    const dX = Number(r[col("dX (km)")]) - want.dXKm,
      dY = Number(r[col("dY (km)")]) - want.dYKm;
    expect(Math.abs(error - Math.hypot(dX, dY))).toBeLessThan(0.003);
    errors.push(error);
  }
  // docs/two-pass.md: legs 0.40 km RMS, 1.06 km at most, on this sample.
  const rms = Math.sqrt(errors.reduce((a, e) => a + e * e, 0) / errors.length);
  expect(rms).toBeGreaterThan(0.3);
  expect(rms).toBeLessThan(0.5);
  expect(Math.max(...errors)).toBeLessThan(1.2);
});

test("the Data menu's Tracks (CSV) is what `unbend tracks` makes of the Data menu's project file", async ({ page }) => {
  await openTwoPass(page);
  await expect(page.locator("#tracks-table tbody tr")).toHaveCount(truth.legs.length);
  const csv = await download(page, "#export-tracks-csv");
  const project = await download(page, "#export-project");
  const dir = mkdtempSync(join(tmpdir(), "unbend-two-pass-"));
  writeFileSync(join(dir, "project.json"), project);
  const out = execFileSync(
    "npm",
    ["run", "--silent", "unbend", "--", "tracks", "--project", join(dir, "project.json")],
    { encoding: "utf8", stdio: ["ignore", "pipe", "pipe"] },
  );
  expect(csv.split("\n").length).toBe(truth.legs.length + 2);
  // Field by field: text equal, numbers to 1e-9 (Chromium's and Node's V8 differ in the last bits
  // of the fits, about 1e-15 relative: docs/tracks.md).
  const fields = (text: string) => text.split("\n").map((l) => l.split(","));
  const got = fields(csv),
    want = fields(out);
  expect(got.map((r) => r.length)).toEqual(want.map((r) => r.length));
  got.forEach((row, i) =>
    row.forEach((f, j) => {
      const w = want[i]![j]!;
      if (f === w) return;
      expect(Number.isFinite(Number(f)) && f !== "", `row ${i} field ${j}: ${f} vs ${w}`).toBe(true);
      expect(Math.abs(Number(f) - Number(w)), `row ${i} field ${j}: ${f} vs ${w}`).toBeLessThan(1e-9);
    }),
  );
});
