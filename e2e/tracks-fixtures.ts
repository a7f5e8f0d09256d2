/** The made-up floe sightings and the screen measures e2e/tracks*.spec.ts share: the Chukchi sample's floes drifting a day. */
import { readFileSync } from "node:fs";
import type { Page } from "@playwright/test";
import { planarFrame } from "../src/crs";
import { buildTracks, type Leg, type Sighting } from "../src/tracks";
import { expect, settled } from "./fixtures";

/** A sighting as the page's `tracks.show` takes it: with the true position where it is known. */
export type FloeSighting = Sighting & { truth?: [number, number] };

/** The page's app, as far as these tests use it. */
export type PageApp = {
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

export const chukchi = JSON.parse(
  readFileSync(new URL("../public/samples/chukchi/project.json", import.meta.url), "utf8"),
).project as { targets: { id: string; truth: [number, number] }[] };

export const A = "2024-03-01T00:00Z",
  B = "2024-03-02T00:00Z",
  // 09:00Z on 2 March, written in the zone of a film marked in Moscow time: 33 h after A.
  C = "2024-03-02T12:00+03:00";
/** The made-up drift over a day, km: 8 east with a shear across the scene, 2 north. */
export const drift = ([X, Y]: readonly [number, number], days: number): [number, number] => [
  X + (8 + 0.05 * (Y - 50)) * days,
  Y + 2 * days,
];
/** Where each floe is seen on strip b: its true position there, 0.1 km east and 0.2 km south of it (the leg error is sqrt(0.05) km). */
export const SEEN_OFF: [number, number] = [0.1, -0.2];
export const SIGMA = 0.25;

/** Eight floes of the sample seen on strips a and b, F1 on c too, one floe with markup for a name, one seen once. */
export function sightings(): FloeSighting[] {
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

export const expectedLegs = (): Leg[] => buildTracks(sightings(), planarFrame(1), false).tracks.flatMap((t) => t.legs);
export const legKey = (leg: Leg) => `${leg.floe}#${leg.index}`;

export async function openChukchi(page: Page): Promise<void> {
  await page.goto("/?sample=chukchi");
  await expect(page.locator("#targets-table tbody tr").first()).toBeVisible();
  await settled(page);
}

export const show = (page: Page) =>
  page.evaluate(async (s) => void (await (window as unknown as PageApp).unbend.tracks.show(s)), sightings());

/** A planar map point (L.CRS.Simple: lat = Y, lng = X) on screen: 2^zoom pixels a unit from the view's centre, y down. */
export const onScreen = (page: Page, X: number, Y: number) =>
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
export const centreOn = (page: Page, X: number, Y: number) =>
  page.evaluate(({ X, Y }) => (window as unknown as PageApp).unbend.mapPane.map.panTo([Y, X], { animate: false }), {
    X,
    Y,
  });

/** An element's centre on screen. */
export const centreOf = async (page: Page, selector: string) => {
  const b = (await page.locator(selector).boundingBox())!;
  return { x: b.x + b.width / 2, y: b.y + b.height / 2 };
};

/** Where a leg's shaft starts on screen (its SVG path's first point through the path's screen transform). */
export const shaftStart = (page: Page, i: number) =>
  page
    .locator("#map-pane path.unbend-drift-shaft")
    .nth(i)
    .evaluate((p: SVGPathElement) => {
      const at = p.getPointAtLength(0),
        m = p.getScreenCTM()!;
      return { x: m.a * at.x + m.c * at.y + m.e, y: m.b * at.x + m.d * at.y + m.f };
    });

/** The hover text that says `text` (one that closed fades out for a moment beside it). */
export const tipOf = (page: Page, text: string) =>
  page.locator(".leaflet-tooltip.unbend-drift-tip").filter({ hasText: text });

export const near = (a: { x: number; y: number }, b: { x: number; y: number }) => Math.hypot(a.x - b.x, a.y - b.y);
