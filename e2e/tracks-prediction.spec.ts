/** The floes' drift on the Chukchi sample: the prediction of a picked floe's sighting on the other strip, its ring on both panes. */
import type { Page } from "@playwright/test";
import { predictDrift } from "../src/tracks";
import { expect, settled, test } from "./fixtures";
import {
  A,
  B,
  centreOf,
  chukchi,
  drift,
  expectedLegs,
  near,
  onScreen,
  openChukchi,
  type PageApp,
  show,
} from "./tracks-fixtures";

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
