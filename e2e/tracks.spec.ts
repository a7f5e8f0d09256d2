/** The floes' drift on the Chukchi sample: arrows on the map, the tracks table, the prediction, the exports, the layer switch. */
import { readFileSync } from "node:fs";
import AxeBuilder from "@axe-core/playwright";
import type { Page } from "@playwright/test";
import { loadProjections, planarFrame, projectedFrame, resolveCrs } from "../src/crs";
import { buildTracks, predictDrift, writeTracksCsv, writeTracksGeoJson, type Leg, type Sighting } from "../src/tracks";
import { chukchiGeographic } from "../tests/cli/chukchi-globe";
import { expect, kept, ownCopy, settled, test } from "./fixtures";

/** A sighting as the page's `tracks.show` takes it: with the true position where it is known. */
type FloeSighting = Sighting & { truth?: [number, number] };

/** The page's app, as far as these tests use it. */
type PageApp = {
  unbend: {
    tracks: {
      show(s: FloeSighting[]): unknown;
      predict(pick: object, on: object): { X: number; Y: number } | undefined;
      selection: string | undefined;
    };
    mapPane: { map: L.Map };
    strip: { map: L.Map };
  };
};

const chukchi = JSON.parse(readFileSync(new URL("../public/samples/chukchi/project.json", import.meta.url), "utf8"))
  .project as { targets: { id: string; truth: [number, number] }[] };

const A = "2024-03-01T00:00Z",
  B = "2024-03-02T00:00Z",
  // 09:00Z on 2 March, written in the zone of a film marked in Moscow time: 33 h after A.
  C = "2024-03-02T12:00+03:00";
/** The made-up drift over a day, km: 8 east with a shear across the scene, 2 north. */
const drift = ([X, Y]: readonly [number, number], days: number): [number, number] => [
  X + (8 + 0.05 * (Y - 50)) * days,
  Y + 2 * days,
];
/** Where each floe is seen on strip b: its true position there, 0.1 km east and 0.2 km south of it (the leg error is sqrt(0.05) km). */
const SEEN_OFF: [number, number] = [0.1, -0.2];
const SIGMA = 0.25;

/** Eight floes of the sample seen on strips a and b, F1 on c too, one floe with markup for a name, one seen once. */
function sightings(): FloeSighting[] {
  const out: FloeSighting[] = [];
  const floes = chukchi.targets.slice(0, 8);
  for (const { id, truth } of floes) {
    const b = drift(truth, 1);
    out.push({ floe: id, strip: "a", time: A, X: truth[0], Y: truth[1], sigma: SIGMA, truth });
    out.push({ floe: id, strip: "b", time: B, X: b[0] + SEEN_OFF[0], Y: b[1] + SEEN_OFF[1], sigma: SIGMA, truth: b });
  }
  const f1 = chukchi.targets[0]!.truth,
    c = drift(f1, 33 / 24);
  out.push({ floe: "F1", strip: "c", time: C, X: c[0], Y: c[1], sigma: SIGMA, truth: c });
  out.push({ floe: "<img src=x onerror=alert(1)>", strip: "a", time: A, X: 30, Y: 60 });
  out.push({ floe: "<img src=x onerror=alert(1)>", strip: "b", time: B, X: 36, Y: 62 });
  out.push({ floe: "alone", strip: "a", time: A, X: 40, Y: 40 });
  return out;
}

const expectedLegs = (): Leg[] => buildTracks(sightings(), planarFrame(1), false).tracks.flatMap((t) => t.legs);
const legKey = (leg: Leg) => `${leg.floe}#${leg.index}`;

async function openChukchi(page: Page): Promise<void> {
  await page.goto("/?sample=chukchi");
  await expect(page.locator("#targets-table tbody tr").first()).toBeVisible();
  await settled(page);
}

const show = (page: Page) =>
  page.evaluate(async (s) => void (await (window as unknown as PageApp).unbend.tracks.show(s)), sightings());

/** A planar map point (L.CRS.Simple: lat = Y, lng = X) on screen: 2^zoom pixels a unit from the view's centre, y down. */
const onScreen = (page: Page, X: number, Y: number) =>
  page.evaluate(
    ({ X, Y }) => {
      const map = (window as unknown as PageApp).unbend.mapPane.map;
      // The pane's content box: inside its border.
      const pane = map.getContainer(),
        box = pane.getBoundingClientRect(),
        size = map.getSize(),
        c = map.getCenter(),
        s = 2 ** map.getZoom();
      const left = box.left + pane.clientLeft,
        top = box.top + pane.clientTop;
      return { x: left + size.x / 2 + (X - c.lng) * s, y: top + size.y / 2 - (Y - c.lat) * s };
    },
    { X, Y },
  );

/** Put a planar map point at the map pane's centre (clear of the pane's controls, to hover there). */
const centreOn = (page: Page, X: number, Y: number) =>
  page.evaluate(({ X, Y }) => (window as unknown as PageApp).unbend.mapPane.map.panTo([Y, X], { animate: false }), {
    X,
    Y,
  });

/** An element's centre on screen. */
const centreOf = async (page: Page, selector: string) => {
  const b = (await page.locator(selector).boundingBox())!;
  return { x: b.x + b.width / 2, y: b.y + b.height / 2 };
};

/** Where a leg's shaft starts on screen (its SVG path's first point through the path's screen transform). */
const shaftStart = (page: Page, i: number) =>
  page
    .locator("#map-pane path.unbend-drift-shaft")
    .nth(i)
    .evaluate((p: SVGPathElement) => {
      const at = p.getPointAtLength(0),
        m = p.getScreenCTM()!;
      return { x: m.a * at.x + m.c * at.y + m.e, y: m.b * at.x + m.d * at.y + m.f };
    });

/** The hover text that says `text` (one that closed fades out for a moment beside it). */
const tipOf = (page: Page, text: string) => page.locator(".leaflet-tooltip.unbend-drift-tip").filter({ hasText: text });

const near = (a: { x: number; y: number }, b: { x: number; y: number }) => Math.hypot(a.x - b.x, a.y - b.y);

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

test("the prediction: a dashed ring where the nearby drift carries a picked floe; Enter takes it, Esc drops it", async ({
  page,
}) => {
  await openChukchi(page);
  await show(page);
  // A floe of the sample not tracked, picked on strip a where it truly is.
  const f = chukchi.targets[10]!.truth;
  const pick = { floe: "F11", strip: "a", time: A, X: f[0], Y: f[1] };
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
  await expect(page.locator("#tool-status")).toContainText(`Floe F11 predicted on strip b at X ${wanted.X.toFixed(3)}`);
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

/** Leaflet's web Mercator world pixels at zoom 0 (256 a world), for placing lon/lat on screen independently. */
const mercator = (lon: number, lat: number) => {
  const phi = (lat * Math.PI) / 180;
  return [((lon + 180) / 360) * 256, (0.5 - Math.log(Math.tan(Math.PI / 4 + phi / 2)) / (2 * Math.PI)) * 256] as const;
};

test("on a geographic map (EPSG:3413): each arrow's head on its sighting's lon/lat in web Mercator, true north, the GeoJSON export", async ({
  page,
}) => {
  await loadProjections();
  const frame = projectedFrame(resolveCrs("EPSG:3413") as string);
  const [x0, y0] = frame.toPlanar([-166, 70]);
  // The planar sightings laid on the globe as the command line's tests lay the sample: km -> metres about 70 N, 166 W.
  const metres = sightings().map((s) => ({
    ...s,
    X: x0 + s.X * 1000,
    Y: y0 + s.Y * 1000,
    ...(s.sigma !== undefined ? { sigma: s.sigma * 1000 } : {}),
    ...(s.truth ? { truth: [x0 + s.truth[0] * 1000, y0 + s.truth[1] * 1000] as [number, number] } : {}),
  }));
  await openChukchi(page);
  await page.evaluate(
    (p) =>
      (window as unknown as { unbend: { history: { run(l: string, f: () => unknown): void } } }).unbend.history.run(
        "globe",
        () => p,
      ),
    chukchiGeographic,
  );
  await expect(page.locator("#map-pane")).toHaveAttribute("aria-label", "map (lon/lat)");
  await settled(page);
  await page.evaluate(async (s) => void (await (window as unknown as PageApp).unbend.tracks.show(s)), metres);
  const tracks = buildTracks(metres, frame, true);
  const legs = tracks.tracks.flatMap((t) => t.legs);
  await expect(page.locator("#map-pane .unbend-drift-head")).toHaveCount(legs.length);
  // Every arrow in view.
  const ends = legs.flatMap((l) => [l.from, l.to]).map((f) => [f.lat!, f.lon!] as [number, number]);
  await page.evaluate(
    (ends) => (window as unknown as PageApp).unbend.mapPane.map.fitBounds(ends, { animate: false, padding: [30, 30] }),
    ends,
  );
  const view = await page.evaluate(() => {
    const map = (window as unknown as PageApp).unbend.mapPane.map;
    const pane = map.getContainer(),
      box = pane.getBoundingClientRect(),
      c = map.getCenter();
    return {
      left: box.left + pane.clientLeft,
      top: box.top + pane.clientTop,
      size: map.getSize(),
      c,
      z: map.getZoom(),
    };
  });
  const onGlobe = (lon: number, lat: number) => {
    const [x, y] = mercator(lon, lat),
      [cx, cy] = mercator(view.c.lng, view.c.lat),
      s = 2 ** view.z;
    return { x: view.left + view.size.x / 2 + (x - cx) * s, y: view.top + view.size.y / 2 + (y - cy) * s };
  };
  let worst = 0;
  for (const [i, leg] of legs.entries()) {
    const tip = await centreOf(page, `#map-pane .unbend-drift-head[data-leg="${legKey(leg)}"]`);
    worst = Math.max(worst, near(tip, onGlobe(leg.to.lon!, leg.to.lat!)));
    worst = Math.max(worst, near(await shaftStart(page, i), onGlobe(leg.from.lon!, leg.from.lat!)));
  }
  expect(worst).toBeLessThanOrEqual(2);
  const f2 = legs[2]!;
  await page.locator('#map-pane .unbend-drift-head[data-leg="F2#1"]').focus();
  await expect(tipOf(page, "floe F2, leg 1")).toContainText(`toward ${f2.direction!.toFixed(1)}° from true north`);
  await expect(page.locator("#tracks-table thead th").nth(12)).toHaveText("direction (° from true north)");
  await page.locator("#data-menu summary").click();
  await expect(page.locator("#export-tracks-geojson")).toBeEnabled();
  const [d] = await Promise.all([page.waitForEvent("download"), page.locator("#export-tracks-geojson").click()]);
  expect(d.suggestedFilename()).toBe("Synthetic-Chukchi-strip-tracks.geojson");
  // The page's proj4 and Node's may differ in the last bit of a longitude: equal to 12 significant digits.
  const rounded = (text: string) =>
    JSON.stringify(JSON.parse(text), (_, v) => (typeof v === "number" ? Number(v.toPrecision(12)) : v));
  expect(rounded(readFileSync((await d.path())!, "utf8"))).toBe(rounded(writeTracksGeoJson(tracks, frame)));
});
