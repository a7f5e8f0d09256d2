/** The floes' drift on the Chukchi sample: arrows on the map, the tracks table, the prediction, the exports, the layer switch. */
import { readFileSync } from "node:fs";
import AxeBuilder from "@axe-core/playwright";
import type { Page } from "@playwright/test";
import { planarFrame } from "../src/crs";
import { buildTracks, predictDrift, writeTracksCsv } from "../src/tracks";
import { expect, kept, ownCopy, settled, test } from "./fixtures";
import {
  A,
  B,
  centreOf,
  centreOn,
  chukchi,
  drift,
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

/** The Chukchi sample open with its tracks shown, and a floe it does not track (F11) picked on strip a where it truly is. */
async function openWithF11(page: Page) {
  await openChukchi(page);
  await show(page);
  const f = chukchi.targets[10]!.truth;
  return { f, pick: { floe: "F11", strip: "a", time: A, X: f[0], Y: f[1] } };
}

test("the prediction: a dashed ring where the nearby drift carries a picked floe; Enter takes it, Esc drops it", async ({
  page,
}) => {
  const { f, pick } = await openWithF11(page);
  const predicted = await page.evaluate(
    ({ pick, B }) => (window as unknown as PageApp).unbend.tracks.predict(pick, { strip: "b", time: B }),
    { pick, B },
  );
  const wanted = predictDrift({ X: f[0], Y: f[1], ms: Date.parse(A) }, Date.parse(B), expectedLegs(), 1)!;
  expect(predicted!.X).toBeCloseTo(wanted.X, 9);
  expect(predicted!.Y).toBeCloseTo(wanted.Y, 9);
  // Against the drift the sightings were made with: within the shear across the tracked floes and the 0.22 km seen off.
  const truth = drift(f, 1);
  expect(Math.hypot(predicted!.X - truth[0], predicted!.Y - truth[1])).toBeLessThan(1);
  const ring = "#map-pane .unbend-predicted";
  await expect(page.locator(ring)).toHaveCount(1);
  expect(near(await centreOf(page, ring), await onScreen(page, wanted.X, wanted.Y))).toBeLessThanOrEqual(2);
  await expect(page.locator("#tool-status")).toContainText("Floe F11 on strip b: the dashed ring");
  await page.keyboard.press("Enter");
  await expect(page.locator(ring)).toHaveCount(0);
  // The sightings here are made up, their strips none of the project's: nothing is added, and it says so (e2e/two-pass.spec.ts adds one).
  await expect(page.locator("#tool-status")).toContainText(
    `Floe F11 predicted on strip b at X ${wanted.X.toFixed(3)}, Y ${wanted.Y.toFixed(3)}, but the project has no strip b: no sighting added.`,
  );
  // With the other strip's map -> pixel (here a made-up one), the ring is on the strip pane too; Esc drops both.
  await page.evaluate(
    ({ pick, B }) =>
      (window as unknown as PageApp).unbend.tracks.predict(pick, {
        strip: "b",
        time: B,
        toPixel: (X: number, Y: number) => [10 * X, 500 - 10 * Y],
      }),
    { pick, B },
  );
  await expect(page.locator(ring)).toHaveCount(1);
  const stripRing = "#strip-pane .unbend-predicted";
  await expect(page.locator(stripRing)).toHaveCount(1);
  // The strip pane is L.CRS.Simple on image pixels: lat = -row, lng = col.
  const onStrip = await page.evaluate(
    ({ col, row }) => {
      const map = (window as unknown as PageApp).unbend.strip.map;
      const pane = map.getContainer(),
        box = pane.getBoundingClientRect(),
        size = map.getSize(),
        c = map.getCenter(),
        s = 2 ** map.getZoom();
      return {
        x: box.left + pane.clientLeft + size.x / 2 + (col - c.lng) * s,
        y: box.top + pane.clientTop + size.y / 2 - (-row - c.lat) * s,
      };
    },
    { col: 10 * wanted.X, row: 500 - 10 * wanted.Y },
  );
  expect(near(await centreOf(page, stripRing), onStrip)).toBeLessThanOrEqual(2);
  await page.keyboard.press("Escape");
  await expect(page.locator(ring)).toHaveCount(0);
  await expect(page.locator(stripRing)).toHaveCount(0);
  // Far from every tracked floe there is none.
  const none = await page.evaluate(
    ({ B }) =>
      (window as unknown as PageApp).unbend.tracks.predict(
        { floe: "far", strip: "a", time: "2024-03-01T00:00Z", X: 500, Y: 500 },
        { strip: "b", time: B },
      ),
    { B },
  );
  expect(none).toBeUndefined();
  await expect(page.locator("#tool-status")).toContainText("No floe is tracked within 25 km of far");
});

test("the prediction's 'predicted' reads over a control's marker just below it on the map", async ({ page }) => {
  const { f, pick } = await openWithF11(page);
  const wanted = predictDrift({ X: f[0], Y: f[1], ms: Date.parse(A) }, Date.parse(B), expectedLegs(), 1)!;
  // Control C1 moved to where its marker covers the word: 34 px right of the ring's centre, 6 px lower (a marker
  // drawn lower on the pane is drawn over those above it).
  await page.evaluate(
    ({ X, Y }) => {
      const app = (
        window as unknown as { unbend: PageApp["unbend"] & { run(l: string, c: (p: unknown) => unknown): void } }
      ).unbend;
      const s = 2 ** app.mapPane.map.getZoom();
      type Controls = { controls: { id: string; map: [number, number] }[] };
      app.run("move C1 beside the ring", (p) => ({
        ...(p as Controls),
        controls: (p as Controls).controls.map((c) => (c.id === "C1" ? { ...c, map: [X + 34 / s, Y - 6 / s] } : c)),
      }));
    },
    { X: wanted.X, Y: wanted.Y },
  );
  await settled(page);
  await page.evaluate(
    ({ pick, B }) => void (window as unknown as PageApp).unbend.tracks.predict(pick, { strip: "b", time: B }),
    { pick, B },
  );
  await expect(page.locator("#map-pane .unbend-predicted")).toHaveCount(1);
  // What is drawn topmost at the word's centre: the word takes pointer events for the look only.
  const top = await page.locator("#map-pane .unbend-predicted span").evaluate((span: HTMLElement) => {
    const b = span.getBoundingClientRect(),
      x = b.left + b.width / 2,
      y = b.top + b.height / 2;
    const under = document.elementFromPoint(x, y)?.closest(".unbend-control")?.getAttribute("title");
    span.style.pointerEvents = "auto";
    const shown = document.elementFromPoint(x, y) === span;
    span.style.pointerEvents = "";
    return { under, shown };
  });
  expect(top.under).toBe("control C1 on the map");
  expect(top.shown).toBe(true);
});

test("a prediction's ring out of the map pane's view (the map panned away): the map pans to it, zoom kept; Esc puts the view back", async ({
  page,
}) => {
  const { f, pick } = await openWithF11(page);
  const wanted = predictDrift({ X: f[0], Y: f[1], ms: Date.parse(A) }, Date.parse(B), expectedLegs(), 1)!;
  /** The map pane's view (L.CRS.Simple on planar map units: lat = Y, lng = X). */
  const mapView = () =>
    page.evaluate(() => {
      const map = (window as unknown as PageApp).unbend.mapPane.map;
      const b = map.getBounds(),
        c = map.getCenter();
      return { X: c.lng, Y: c.lat, zoom: map.getZoom(), west: b.getWest(), east: b.getEast() };
    });
  // The view moved east until the ring's place is a tenth of a pane's width west of it (the scene still in view).
  const at = await mapView();
  const width = at.east - at.west;
  await page.evaluate(
    ({ X, Y, zoom }) => (window as unknown as PageApp).unbend.mapPane.map.setView([Y, X], zoom, { animate: false }),
    { X: wanted.X + 0.6 * width, Y: wanted.Y, zoom: at.zoom },
  );
  const before = await mapView();
  expect(before.west).toBeGreaterThan(wanted.X);
  await page.evaluate(
    ({ pick, B }) => void (window as unknown as PageApp).unbend.tracks.predict(pick, { strip: "b", time: B }),
    { pick, B },
  );
  const ring = page.locator("#map-pane .unbend-predicted");
  await expect(ring).toHaveCount(1);
  const panned = await mapView();
  expect(panned.zoom).toBe(before.zoom);
  // Centred on it to a screen pixel (Leaflet pans by whole pixels; at zoom 0.75 a unit is 1.7 of them).
  const px = 2 ** panned.zoom;
  expect(Math.abs(panned.X - wanted.X) * px).toBeLessThanOrEqual(1);
  expect(Math.abs(panned.Y - wanted.Y) * px).toBeLessThanOrEqual(1);
  const pane = (await page.locator("#map-pane").boundingBox())!,
    centre = await centreOf(page, "#map-pane .unbend-predicted");
  expect(near(centre, { x: pane.x + pane.width / 2, y: pane.y + pane.height / 2 })).toBeLessThanOrEqual(3);
  await page.keyboard.press("Escape");
  await expect(ring).toHaveCount(0);
  expect(await mapView()).toEqual(before);
});

test("a prediction's ring on the strip pane out of that pane's view: the pane pans to it, Esc puts the view back; one in view moves nothing", async ({
  page,
}) => {
  const { pick } = await openWithF11(page);
  /** The strip pane's view (L.CRS.Simple on image pixels: lat = -row, lng = col) and its bounds in pixels. */
  const stripView = () =>
    page.evaluate(() => {
      const map = (window as unknown as PageApp).unbend.strip.map;
      const b = map.getBounds(),
        c = map.getCenter();
      return { col: c.lng, row: -c.lat, zoom: map.getZoom(), west: b.getWest(), east: b.getEast() };
    });
  /** Predict F11 on strip b with its ring at pixel (col, row) of the strip pane. */
  const predictAt = (col: number, row: number) =>
    page.evaluate(
      ({ pick, B, col, row }) =>
        void (window as unknown as PageApp).unbend.tracks.predict(pick, {
          strip: "b",
          time: B,
          toPixel: () => [col, row],
        }),
      { pick, B, col, row },
    );
  const stripRing = page.locator("#strip-pane .unbend-predicted");
  const before = await stripView();
  // A pane's width east of the view: out of it.
  const far = { col: before.east + (before.east - before.west), row: before.row };
  await predictAt(far.col, far.row);
  await expect(stripRing).toHaveCount(1);
  const panned = await stripView();
  expect(panned.zoom).toBe(before.zoom);
  expect(Math.abs(panned.col - far.col)).toBeLessThan(1e-6);
  expect(Math.abs(panned.row - far.row)).toBeLessThan(1e-6);
  // The ring inside the strip pane's box.
  const pane = (await page.locator("#strip-pane").boundingBox())!,
    ring = await centreOf(page, "#strip-pane .unbend-predicted");
  expect(ring.x).toBeGreaterThan(pane.x);
  expect(ring.x).toBeLessThan(pane.x + pane.width);
  expect(ring.y).toBeGreaterThan(pane.y);
  expect(ring.y).toBeLessThan(pane.y + pane.height);
  await page.keyboard.press("Escape");
  await expect(stripRing).toHaveCount(0);
  expect(await stripView()).toEqual(before);
  // In view already (a quarter of the way across): the strip pane stays where it is.
  await predictAt(before.west + (before.east - before.west) / 4, before.row);
  await expect(stripRing).toHaveCount(1);
  expect(await stripView()).toEqual(before);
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
