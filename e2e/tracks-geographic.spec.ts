/** The floes' drift on a geographic map: the Chukchi sample laid on EPSG:3413, against web Mercator written out. */
import { readFileSync } from "node:fs";
import { loadProjections, projectedFrame, resolveCrs } from "../src/crs";
import { buildTracks, writeTracksGeoJson } from "../src/tracks";
import { chukchiGeographic } from "../tests/cli/chukchi-globe";
import { expect, settled, test } from "./fixtures";
import { centreOf, legKey, near, openChukchi, type PageApp, shaftStart, sightings, tipOf } from "./tracks-fixtures";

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
