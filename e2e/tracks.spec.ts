/** The floes' drift on the Chukchi sample: arrows on the map, the tracks table, the exports, the layer switch (the prediction: tracks-prediction.spec.ts). */
import { readFileSync } from "node:fs";
import AxeBuilder from "@axe-core/playwright";
import { planarFrame } from "../src/crs";
import { buildTracks, writeTracksCsv } from "../src/tracks";
import { expect, kept, ownCopy, settled, test } from "./fixtures";
import {
  centreOf,
  centreOn,
  expectedLegs,
  legKey,
  near,
  onScreen,
  openChukchi,
  type PageApp,
  shaftStart,
  show,
  SIGMA,
  sightings,
  tipOf,
} from "./tracks-fixtures";

test("an arrow per leg, from the first sighting to the next, within 2 px; the hover text by textContent", async ({
  page,
}) => {
  await openChukchi(page);
  await show(page);
  // 5.7 screen pixels a km, every arrow in view: the shortest, F1's 9 h leg, is 14 px long.
  await page.evaluate(() =>
    (window as unknown as PageApp).unbend.mapPane.map.setView([38, 18], 2.5, { animate: false }),
  );
  const legs = expectedLegs();
  expect(legs.length).toBe(10); // 8 floes a -> b, F1 b -> c, the markup floe a -> b
  await expect(page.locator("#map-pane .unbend-drift-head")).toHaveCount(legs.length);
  await expect(page.locator("#map-pane path.unbend-drift-shaft")).toHaveCount(legs.length);
  let worst = 0;
  for (const [i, leg] of legs.entries()) {
    const tip = await centreOf(page, `#map-pane .unbend-drift-head[data-leg="${legKey(leg)}"]`);
    worst = Math.max(worst, near(tip, await onScreen(page, leg.to.X, leg.to.Y)));
    worst = Math.max(worst, near(await shaftStart(page, i), await onScreen(page, leg.from.X, leg.from.Y)));
  }
  expect(worst).toBeLessThanOrEqual(2);
  // Hover: floe, strips, speed in km/day and cm/s, direction, dt, the 1-sigma and the error against the truth.
  const leg = legs[0]!;
  await centreOn(page, leg.to.X, leg.to.Y);
  await page.locator(`#map-pane .unbend-drift-head[data-leg="${legKey(leg)}"]`).hover();
  const tip = tipOf(page, "floe F1, leg 1: strip a → strip b");
  await expect(tip).toBeVisible();
  await expect(tip).toContainText(`${leg.speedKmPerDay!.toFixed(2)} km/day (${leg.speedCmPerS!.toFixed(2)} cm/s)`);
  await expect(tip).toContainText(`toward ${leg.direction!.toFixed(1)}° from grid north`);
  await expect(tip).toContainText("dt 24.00 h");
  await expect(tip).toContainText(`±${Math.hypot(SIGMA, SIGMA).toFixed(3)} km (1σ)`);
  await expect(tip).toContainText(`error vs truth ${Math.sqrt(0.05).toFixed(3)} km`);
  // A floe named with markup is shown as its text.
  const odd = legs.find((l) => l.floe.startsWith("<img"))!;
  await centreOn(page, odd.to.X, odd.to.Y);
  await page.locator(`#map-pane .unbend-drift-head[data-leg="${legKey(odd)}"]`).hover();
  const odder = tipOf(page, "floe <img src=x onerror=alert(1)>, leg 1");
  await expect(odder).toBeVisible();
  expect(await odder.locator("img").count()).toBe(0);
});

test("the arrows' heads keep their size at every zoom, and the shafts follow to them", async ({ page }) => {
  await openChukchi(page);
  await show(page);
  const leg = expectedLegs()[2]!; // F2's, 7.2 km
  expect(legKey(leg)).toBe("F2#1");
  const head = page.locator('#map-pane .unbend-drift-head[data-leg="F2#1"]');
  const sizes: number[] = [];
  for (const zoom of [-2, 1, 3, 6]) {
    await page.evaluate(
      ({ X, Y, z }) => (window as unknown as PageApp).unbend.mapPane.map.setView([Y, X], z, { animate: false }),
      { X: (leg.from.X + leg.to.X) / 2, Y: (leg.from.Y + leg.to.Y) / 2, z: zoom },
    );
    const b = (await head.locator("svg").boundingBox())!;
    sizes.push(Math.round(b.width));
    expect(
      near(
        await centreOf(page, `#map-pane .unbend-drift-head[data-leg="F2#1"]`),
        await onScreen(page, leg.to.X, leg.to.Y),
      ),
    ).toBeLessThanOrEqual(2);
    // 7.2 km is 1.8 px at zoom -2, within the head: no shaft; at the others it starts at the first sighting.
    const shaft = page.locator("#map-pane path.unbend-drift-shaft").nth(2);
    if (zoom === -2) expect(await shaft.evaluate((p: SVGPathElement) => p.getTotalLength())).toBe(0);
    else expect(near(await shaftStart(page, 2), await onScreen(page, leg.from.X, leg.from.Y))).toBeLessThanOrEqual(2);
  }
  expect(new Set(sizes).size).toBe(1);
});

test("the tracks table: a row per leg, its numbers src/tracks' legs, the error column from the truth; a row marks its arrow", async ({
  page,
}) => {
  await openChukchi(page);
  await expect(page.locator("#tracks-table")).toBeHidden();
  await show(page);
  const legs = expectedLegs();
  const rows = page.locator("#tracks-table tbody tr");
  await expect(rows).toHaveCount(legs.length);
  const header = await page.locator("#tracks-table thead th").allTextContents();
  expect(header).toEqual([
    "floe",
    "leg",
    "from strip",
    "from time",
    "to strip",
    "to time",
    "dt (h)",
    "dX (km)",
    "dY (km)",
    "distance (km)",
    "speed (km/day)",
    "speed (cm/s)",
    "direction (° from grid north)",
    "1σ (km)",
    "error vs truth (km)",
    "speed error (km/day)",
  ]);
  for (const [i, leg] of legs.entries()) {
    const cells = await rows.nth(i).locator("td").allTextContents();
    expect(cells.slice(0, 6)).toEqual([
      leg.floe,
      String(leg.index),
      leg.from.strip,
      leg.from.time,
      leg.to.strip,
      leg.to.time,
    ]);
    const numbers = cells.slice(6).map(Number);
    const wanted = [
      [leg.dtHours, 2],
      [leg.dXKm, 3],
      [leg.dYKm, 3],
      [leg.distanceKm, 3],
      [leg.speedKmPerDay!, 2],
      [leg.speedCmPerS!, 2],
      [leg.direction!, 1],
      [leg.sigmaKm ?? NaN, 3],
    ] as const;
    wanted.forEach(([x, digits], j) => {
      if (Number.isNaN(x))
        expect(cells[6 + j]).toBe("–"); // the markup floe's sightings have no sigma
      else expect(Math.abs(numbers[j]! - x)).toBeLessThanOrEqual(0.5 * 10 ** -digits);
    });
    // The truth: every leg a -> b is seen SEEN_OFF from it at b only; F1's b -> c is off by -SEEN_OFF; the markup floe has none.
    if (leg.floe.startsWith("<img")) expect(cells.slice(14)).toEqual(["–", "–"]);
    else expect(Number(cells[14])).toBeCloseTo(Math.sqrt(0.05), 3);
  }
  expect(legs.find((l) => l.floe === "F1" && l.index === 2)!.dtHours).toBe(9);
  // A row marks its arrow; Enter on a row too.
  await rows.nth(3).click();
  const key = legKey(legs[3]!);
  await expect(rows.nth(3)).toHaveAttribute("aria-selected", "true");
  await expect(page.locator(`#map-pane .unbend-drift-head[data-leg="${key}"]`)).toHaveClass(/unbend-selected/);
  await expect(page.locator("#map-pane .unbend-drift-head.unbend-selected")).toHaveCount(1);
  await rows.nth(5).focus();
  await page.keyboard.press("Enter");
  await expect(rows.nth(5)).toHaveAttribute("aria-selected", "true");
  await expect(rows.nth(3)).toHaveAttribute("aria-selected", "false");
  await expect(page.locator(`#map-pane .unbend-drift-head[data-leg="${legKey(legs[5]!)}"]`)).toHaveClass(
    /unbend-selected/,
  );
});

test("the arrows are reached from the keyboard: named buttons, the text on focus, Enter selects the leg", async ({
  page,
}) => {
  await openChukchi(page);
  await show(page);
  const legs = expectedLegs();
  // F1's two legs come first, then F2's.
  const f2 = legs[2]!;
  expect(legKey(f2)).toBe("F2#1");
  const head = page.locator('#map-pane .unbend-drift-head[data-leg="F2#1"]');
  await expect(head).toHaveAttribute("tabindex", "0");
  await expect(head).toHaveAttribute("role", "button");
  await expect(head).toHaveAttribute(
    "aria-label",
    `drift of floe F2, leg 1: ${f2.speedKmPerDay!.toFixed(2)} km/day toward ${f2.direction!.toFixed(1)}°`,
  );
  // Tab from the arrow before it reaches it.
  await page.locator('#map-pane .unbend-drift-head[data-leg="F1#2"]').focus();
  await page.keyboard.press("Tab");
  await expect(head).toBeFocused();
  await expect(tipOf(page, "floe F2, leg 1")).toBeVisible();
  await page.keyboard.press("Enter");
  await expect(page.locator('#tracks-table tbody tr[data-leg="F2#1"]')).toHaveAttribute("aria-selected", "true");
  // The app shows the tracks again on every redraw: the focused head is kept, not rebuilt under the keyboard.
  await head.evaluate((e) => ((window as unknown as { kept: Element }).kept = e));
  await show(page);
  await expect(head).toBeFocused();
  expect(await head.evaluate((e) => e === (window as unknown as { kept: Element }).kept)).toBe(true);
  await expect(head).toHaveClass(/unbend-selected/);
  // Zoomed in enough that no head lies within 24 px of a control's 18 px marker: nearer, WCAG 2.2's
  // target-size rule flags the pair, as it does two controls that near (see docs/tracks.md).
  await page.evaluate(() => (window as unknown as PageApp).unbend.mapPane.map.setView([22, 8], 4, { animate: false }));
  const result = await new AxeBuilder({ page })
    .withTags(["wcag2a", "wcag2aa", "wcag21a", "wcag21aa", "wcag22aa"])
    .analyze();
  const bad = result.violations.filter((v) => v.impact === "serious" || v.impact === "critical");
  expect(bad.map((v) => `${v.id}: ${v.nodes.map((n) => n.target.join(" ")).join(", ")}`)).toEqual([]);
});

test("the Data menu's tracks items: disabled without legs, the CSV is src/tracks' writer's, GeoJSON refused on a planar map", async ({
  page,
}) => {
  await openChukchi(page);
  await page.locator("#data-menu summary").click();
  await expect(page.locator("#export-tracks-csv")).toBeDisabled();
  await expect(page.locator("#export-tracks-csv-why")).toContainText("no drift legs yet");
  await show(page);
  await expect(page.locator("#export-tracks-csv")).toBeEnabled();
  await expect(page.locator("#export-tracks-geojson")).toBeDisabled();
  await expect(page.locator("#export-tracks-geojson-why")).toContainText(
    "Not for a planar map: GeoJSON needs longitude",
  );
  const [d] = await Promise.all([page.waitForEvent("download"), page.locator("#export-tracks-csv").click()]);
  expect(d.suggestedFilename()).toBe("Synthetic-Chukchi-strip-tracks.csv");
  expect(readFileSync((await d.path())!, "utf8")).toBe(writeTracksCsv(buildTracks(sightings(), planarFrame(1), false)));
  await expect(page.locator("#tool-status")).toContainText("Saved 10 drift legs of 9 floes");
});

test("the drift arrows' switch is kept over a reload, like the other layers", async ({ page }) => {
  await openChukchi(page);
  await ownCopy(page);
  await show(page);
  const heads = page.locator("#map-pane .unbend-drift-head");
  await expect(heads).toHaveCount(10);
  await page.locator("#show-tracks").uncheck();
  await expect(heads).toHaveCount(0);
  await kept(page);
  await page.reload();
  await page.waitForFunction(() => "unbend" in window);
  await settled(page);
  await expect(page.locator("#show-tracks")).not.toBeChecked();
  await show(page);
  await expect(page.locator("#tracks-table tbody tr")).toHaveCount(10);
  await expect(heads).toHaveCount(0);
  await page.locator("#show-tracks").check();
  await expect(heads).toHaveCount(10);
});
