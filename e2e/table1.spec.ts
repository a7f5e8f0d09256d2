import { readFileSync } from "node:fs";
import { expect, test } from "./fixtures";

const sample = readFileSync(new URL("../public/samples/ling1978-table1.csv", import.meta.url), "utf8")
  .split("\n")
  .filter((l) => l.startsWith("test,"))
  .map((l) => l.split(","));

const parsePair = (s: string) =>
  s
    .replace(/[()\s]/g, "")
    .split(",")
    .map(Number) as [number, number];

test("the start page computes Table 1 and Table 2 from the geometry", async ({ page }) => {
  await page.goto("/");
  await expect(page.getByRole("heading", { name: "unbend" })).toBeVisible();
  const rows = page.locator("#table1 tbody tr");
  await expect(rows).toHaveCount(5);
  for (let i = 0; i < 5; i++) {
    const cells = await rows.nth(i).locator("td").allTextContents();
    const computed = parsePair(cells[3]!);
    const paper = [Number(sample[i]![6]), Number(sample[i]![7])];
    // Shown to 2 decimals; the geometry is within 0.014 of the paper's column (6).
    expect(Math.abs(computed[0] - paper[0]!)).toBeLessThanOrEqual(0.02);
    expect(Math.abs(computed[1] - paper[1]!)).toBeLessThanOrEqual(0.02);
  }
  const t2 = page.locator("#table2 tbody tr");
  await expect(t2).toHaveCount(5);
  for (let i = 0; i < 5; i++) {
    const cells = await t2.nth(i).locator("td").allTextContents();
    const [ours, paper] = [parsePair(cells[3]!), parsePair(cells[4]!)];
    // Both rounded to 0.01 (55.565 shows as 55.57 here, 55.56 in the paper).
    expect(Math.abs(ours[0] - paper[0])).toBeLessThanOrEqual(0.011);
    expect(Math.abs(ours[1] - paper[1])).toBeLessThanOrEqual(0.011);
  }
});

test("the page ships a Content-Security-Policy without unsafe script sources", async ({ page, watched }) => {
  await page.goto("/");
  const csp = await page.locator('meta[http-equiv="Content-Security-Policy"]').getAttribute("content");
  expect(csp).toMatch(/script-src 'self'/);
  expect(csp).not.toMatch(/script-src[^;]*unsafe-(inline|eval)/);
  // An inline script injected by the page itself is refused by the policy.
  const ran = await page.evaluate(() => {
    const w = window as unknown as { injected?: boolean };
    const s = document.createElement("script");
    s.textContent = "window.injected = true";
    document.body.append(s);
    return w.injected === true;
  });
  expect(ran).toBe(false);
  // Chromium reports the refusal on the console: that one error is the point of this test.
  expect(watched.errors.join("\n")).toMatch(/violates the following Content Security Policy/);
  watched.errors.length = 0;
});
