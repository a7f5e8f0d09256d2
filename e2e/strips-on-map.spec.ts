/**
 * Every strip on the map (issue 15): the two-pass sample's strips rectified and outlined in their
 * colours, each footprint's corners where `unbend transform` projects the strip's corners, a strip
 * hidden and kept hidden over a reload, the other strip left alone in a drag's frames.
 */
import AxeBuilder from "@axe-core/playwright";
import { execFileSync } from "node:child_process";
import { mkdtempSync, readFileSync, writeFileSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import type { Page } from "@playwright/test";
import { STRIP_PALETTE } from "../src/ui/overlay/strip-colours";
import { expect, kept, ownCopy, settled, test } from "./fixtures";

// eslint-disable-next-line @typescript-eslint/no-explicit-any -- the page's own objects, read as they are
type Any = any;

const sample = JSON.parse(readFileSync("public/samples/chukchi-two-pass/sample.json", "utf8")) as {
  strips: { id: string; name: string; image: { width: number; height: number } }[];
};

async function openTwoPass(page: Page): Promise<void> {
  await page.goto("/?sample=chukchi-two-pass");
  await expect(page.locator("#targets-table tbody tr").first()).toBeVisible();
  await settled(page);
}

const footprints = (page: Page) => page.locator("#map-pane path.unbend-footprint");

/** Each footprint drawn: its strip, its stroke, whether it is the current strip's, its vertices in the map pane's container pixels. */
const drawnFootprints = (page: Page) =>
  page.evaluate(() => {
    const map = (window as unknown as { unbend: Any }).unbend.mapPane.map;
    return [...map.getContainer().querySelectorAll("path.unbend-footprint")].map((p: Element) => {
      const n = (p.getAttribute("d") ?? "").match(/-?\d+(\.\d+)?/g)!.map(Number);
      const vertices: [number, number][] = [];
      for (let i = 0; i + 1 < n.length; i += 2) {
        const c = map.layerPointToContainerPoint([n[i], n[i + 1]]);
        vertices.push([c.x, c.y]);
      }
      return {
        strip: p.getAttribute("data-strip"),
        stroke: p.getAttribute("stroke"),
        current: p.classList.contains("unbend-footprint-current"),
        vertices,
      };
    });
  });

/** Planar map X, Y (the sample's km) in the map pane's container pixels. */
const onScreen = (page: Page, points: readonly (readonly [number, number])[]) =>
  page.evaluate((points) => {
    const map = (window as unknown as { unbend: Any }).unbend.mapPane.map;
    return points.map(([X, Y]) => {
      const c = map.latLngToContainerPoint([Y, X]);
      return [c.x, c.y] as [number, number];
    });
  }, points);

/** The alpha of a canvas of the map pane (by class) at container pixel (x, y). */
const alphaAt = (page: Page, cls: string, [x, y]: readonly [number, number]) =>
  page.evaluate(
    ({ cls, x, y }) => {
      const map = (window as unknown as { unbend: Any }).unbend.mapPane.map;
      const canvas = map.getContainer().querySelector(`canvas.${cls}`) as HTMLCanvasElement;
      const ratio = canvas.width / canvas.clientWidth,
        ctx = new OffscreenCanvas(canvas.width, canvas.height).getContext("2d")!;
      ctx.drawImage(canvas, 0, 0);
      return ctx.getImageData(Math.floor(x * ratio), Math.floor(y * ratio), 1, 1).data[3]!;
    },
    { cls, x, y },
  );

/** The project file the Data menu writes. */
async function projectFile(page: Page): Promise<string> {
  if (!(await page.locator("#data-menu").evaluate((d) => (d as HTMLDetailsElement).open)))
    await page.locator("#data-menu summary").click();
  const [d] = await Promise.all([page.waitForEvent("download"), page.locator("#export-project").click()]);
  await page.locator("#data-menu summary").click();
  return readFileSync((await d.path())!, "utf8");
}

/** Strip `id`'s image corners through `unbend transform --strip-id` (the command line's own fit of the project file). */
function cornersByCli(project: string, id: string, width: number, height: number): [number, number][] {
  const dir = mkdtempSync(join(tmpdir(), "unbend-strips-on-map-"));
  writeFileSync(join(dir, "project.json"), project);
  writeFileSync(
    join(dir, "corners.csv"),
    `id,col,row\nc00,0,0\nc10,${width},0\nc11,${width},${height}\nc01,0,${height}\n`,
  );
  const out = execFileSync(
    "npm",
    [
      ...["run", "--silent", "unbend", "--", "transform", "--project", join(dir, "project.json")],
      ...["--points", join(dir, "corners.csv"), "--strip-id", id],
    ],
    { encoding: "utf8", stdio: ["ignore", "pipe", "pipe"] },
  );
  const [head, ...rows] = out.trim().split("\n");
  const cols = head!.split(",");
  return rows.map((r) => {
    const f = r.split(",");
    return [Number(f[cols.indexOf("X")]), Number(f[cols.indexOf("Y")])];
  });
}

const nearest = (vertices: readonly (readonly [number, number])[], [x, y]: readonly [number, number]) =>
  Math.min(...vertices.map(([u, v]) => Math.hypot(u - x, v - y)));

/** Zoomed in on a map point (2^CLOSE_ZOOM screen pixels a km: a pixel is 31 m), how far strip `id`'s footprint's nearest vertex is from it, in screen pixels. */
const CLOSE_ZOOM = 5;
async function missAt(page: Page, id: string, at: readonly [number, number]): Promise<number> {
  await page.evaluate(
    ([X, Y, zoom]) =>
      new Promise((done) => {
        const map = (window as unknown as { unbend: Any }).unbend.mapPane.map;
        map.once("moveend", done);
        map.setView([Y, X], zoom, { animate: false });
      }),
    [at[0], at[1], CLOSE_ZOOM] as const,
  );
  const d = (await drawnFootprints(page)).find((f) => f.strip === id)!;
  return nearest(d.vertices, (await onScreen(page, [at]))[0]!);
}

test("both strips rectified on the map, each footprint in its colour with its corners where `unbend transform` puts them", async ({
  page,
}) => {
  await openTwoPass(page);
  const file = await projectFile(page);
  await expect(footprints(page)).toHaveCount(2);
  const drawn = await drawnFootprints(page);
  // B (the other strip) under A (the current one, marked); each in its palette colour, its id's.
  expect(drawn.map((d) => [d.strip, d.stroke, d.current])).toEqual([
    ["B", STRIP_PALETTE[1], false],
    ["A", STRIP_PALETTE[0], true],
  ]);
  const cli = new Map(sample.strips.map((s) => [s.id, cornersByCli(file, s.id, s.image.width, s.image.height)]));
  for (const d of drawn) {
    const strip = sample.strips.find((s) => s.id === d.strip)!;
    const corners = await onScreen(page, cli.get(strip.id)!);
    // The whole image is drawn (its controls span it, docs/overlay.md): its corners are the footprint's.
    for (const [i, c] of corners.entries())
      expect(nearest(d.vertices, c), `strip ${d.strip} corner ${i}`).toBeLessThan(1);
    // Both images are drawn: the other strip's on its own canvas, under the current one's.
    const mid: [number, number] = [
      corners.reduce((a, p) => a + p[0], 0) / 4,
      corners.reduce((a, p) => a + p[1], 0) / 4,
    ];
    const canvas = d.current ? "unbend-rectified" : "unbend-rectified-others";
    await expect.poll(() => alphaAt(page, canvas, mid), `strip ${d.strip}'s image`).toBeGreaterThan(0);
  }
  // Closer: each corner within a pixel at 32 pixels a km.
  for (const d of drawn)
    for (const [i, c] of cli.get(d.strip!)!.entries())
      expect(await missAt(page, d.strip!, c), `strip ${d.strip} corner ${i}, close up`).toBeLessThan(1);
  // The legend: a box per strip, its name, the current one marked.
  const legend = page.getByRole("group", { name: "strips on the map" });
  await expect(legend.getByRole("checkbox")).toHaveCount(2);
  await expect(legend.getByRole("checkbox", { name: `${sample.strips[0]!.name} (current)` })).toBeChecked();
  await expect(legend.getByRole("checkbox", { name: sample.strips[1]!.name, exact: true })).toBeChecked();
  // One slider for every strip's opacity.
  await page.locator("#rectified-opacity").fill("40");
  const opacities = await page
    .locator("#map-pane canvas.unbend-rectified, #map-pane canvas.unbend-rectified-others")
    .evaluateAll((cs) => cs.map((c) => (c as HTMLElement).style.opacity));
  expect(opacities).toEqual(["0.4", "0.4"]);
  // WCAG 2.2 AA on the switches' row, the legend in it (the map pane itself fails target-size
  // here at the sample's zoom, controls within 24 px of drift heads: e2e/tracks.spec.ts zooms in for that).
  const axe = await new AxeBuilder({ page })
    .include(".unbend-layers")
    .withTags(["wcag2a", "wcag2aa", "wcag21a", "wcag21aa", "wcag22aa"])
    .analyze();
  expect(axe.violations.filter((v) => v.impact === "serious" || v.impact === "critical")).toEqual([]);
});

test("a strip hidden by its box goes from the map, and stays hidden over a reload", async ({ page }) => {
  await openTwoPass(page);
  await ownCopy(page);
  const legend = page.getByRole("group", { name: "strips on the map" });
  const boxB = legend.getByRole("checkbox", { name: sample.strips[1]!.name, exact: true });
  const [b] = (await drawnFootprints(page)).filter((d) => d.strip === "B");
  const inB = b!.vertices.reduce(
    (a, p) => [a[0] + p[0] / b!.vertices.length, a[1] + p[1] / b!.vertices.length],
    [0, 0],
  );
  await expect.poll(() => alphaAt(page, "unbend-rectified-others", inB as [number, number])).toBeGreaterThan(0);
  await boxB.uncheck();
  await expect(footprints(page)).toHaveCount(1);
  await expect(page.locator('#map-pane path.unbend-footprint[data-strip="B"]')).toHaveCount(0);
  expect(await alphaAt(page, "unbend-rectified-others", inB as [number, number])).toBe(0);
  // The current strip stays, and can be hidden too.
  await expect(page.locator('#map-pane path.unbend-footprint-current[data-strip="A"]')).toHaveCount(1);
  await kept(page);
  await page.reload();
  await expect(page.locator("#targets-table tbody tr").first()).toBeVisible();
  await settled(page);
  await expect(boxB).not.toBeChecked();
  await expect(footprints(page)).toHaveCount(1);
  await expect(page.locator('#map-pane path.unbend-footprint[data-strip="A"]')).toHaveCount(1);
  expect(await alphaAt(page, "unbend-rectified-others", inB as [number, number])).toBe(0);
  // Shown again, and the current strip hidden: its footprint and image go, B's come back.
  await boxB.check();
  await legend.getByRole("checkbox", { name: `${sample.strips[0]!.name} (current)` }).uncheck();
  await expect(page.locator("#map-pane path.unbend-footprint")).toHaveCount(1);
  await expect(page.locator('#map-pane path.unbend-footprint[data-strip="B"]')).toHaveCount(1);
  await expect
    .poll(() => page.evaluate(() => (window as unknown as { unbend: Any }).unbend.mapPane.rectified.stats.triangles))
    .toBe(0);
});

test("a drag on the current strip redraws it, and neither refits nor redraws the other strip (timings logged)", async ({
  page,
}) => {
  await openTwoPass(page);
  await expect(footprints(page)).toHaveCount(2);
  // Both images decoded in full (a level arriving later redraws them, as it should).
  await expect
    .poll(() =>
      page.evaluate(() =>
        ["pass-a", "pass-b"].every((n) => {
          const e = (window as unknown as { unbend: Any }).unbend.images.store.get(
            `src:samples/chukchi-two-pass/${n}.png`,
          );
          return e?.status === "ready" && e.pyramid.complete && !e.refining;
        }),
      ),
    )
    .toBe(true);
  const counts = () =>
    page.evaluate(() => {
      const u = (window as unknown as { unbend: Any }).unbend;
      return {
        fits: u.stripFits.made as number,
        others: u.mapPane.others.stats.draws as number,
        current: u.mapPane.rectified.stats.draws as number,
        times: u.drawTimes.length as number,
      };
    });
  const start = await counts();
  const pathB = await page.locator('#map-pane path.unbend-footprint[data-strip="B"]').getAttribute("d");
  const pathA = await page.locator('#map-pane path.unbend-footprint[data-strip="A"]').getAttribute("d");
  const c = page.getByRole("button", { name: "control C6 on the map" });
  const box = (await c.boundingBox())!;
  const x = box.x + box.width / 2,
    y = box.y + box.height / 2;
  await page.mouse.move(x, y);
  await page.mouse.down();
  const during: Awaited<ReturnType<typeof counts>>[] = [];
  for (let i = 1; i <= 30; i++) {
    await page.mouse.move(x + i, y - i / 2);
    await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => r(undefined))));
    during.push(await counts());
  }
  // From the drag's first frame on (Leaflet starts a drag past a few pixels' move).
  const before = during.find((d) => d.current > start.current)!,
    last = during[during.length - 1]!;
  expect(last.current - before.current).toBeGreaterThan(10);
  expect(last.others).toBe(before.others);
  expect(last.fits).toBe(before.fits);
  // The current strip's footprint followed the drag; B's did not move.
  expect(await page.locator('#map-pane path.unbend-footprint[data-strip="A"]').getAttribute("d")).not.toBe(pathA);
  expect(await page.locator('#map-pane path.unbend-footprint[data-strip="B"]').getAttribute("d")).toBe(pathB);
  await page.mouse.up();
  const times = await page.evaluate(() => (window as unknown as { unbend: { drawTimes: number[] } }).unbend.drawTimes);
  const drag = times.slice(before.times + 5, last.times).sort((a, b) => a - b);
  console.log(
    `two strips, drag of C6: ${drag.length} redraws, median ${drag[drag.length >> 1]!.toFixed(1)} ms, p95 ${drag[Math.floor(0.95 * (drag.length - 1))]!.toFixed(1)} ms`,
  );
  // The drop refits strip A (an edit) for the tracks; B is not refitted.
  await settled(page);
  expect(await page.locator('#map-pane path.unbend-footprint[data-strip="B"]').getAttribute("d")).toBe(pathB);
});

test("choosing strip B in the strips list draws B as the current strip and A through its own fit, colours kept", async ({
  page,
}) => {
  await openTwoPass(page);
  const file = await projectFile(page);
  await page.locator('#strips-panel button[data-strip="B"][data-action="choose"]').click();
  await settled(page);
  const legend = page.getByRole("group", { name: "strips on the map" });
  await expect(legend.getByRole("checkbox", { name: `${sample.strips[1]!.name} (current)` })).toBeChecked();
  await expect(page.locator('#map-pane path.unbend-footprint-current[data-strip="B"]')).toHaveCount(1);
  const drawn = await drawnFootprints(page);
  // A under B now; each keeps its colour (its id's, not its being current).
  expect(drawn.map((d) => [d.strip, d.stroke, d.current])).toEqual([
    ["A", STRIP_PALETTE[0], false],
    ["B", STRIP_PALETTE[1], true],
  ]);
  // The strips list shows each strip's colour beside its name, the footprint's.
  for (const d of drawn) {
    const swatch = page.locator(
      `#strips-panel button[data-strip="${d.strip}"][data-action="choose"] .unbend-strip-swatch`,
    );
    const rgb = await swatch.evaluate((e) => getComputedStyle(e).backgroundColor);
    const hex =
      "#" +
      rgb
        .match(/\d+/g)!
        .slice(0, 3)
        .map((v) => Number(v).toString(16).padStart(2, "0"))
        .join("");
    expect(hex.toLowerCase()).toBe(d.stroke!.toLowerCase());
  }
  for (const d of drawn) {
    const strip = sample.strips.find((s) => s.id === d.strip)!;
    for (const [i, c] of cornersByCli(file, strip.id, strip.image.width, strip.image.height).entries())
      expect(await missAt(page, strip.id, c), `strip ${d.strip} corner ${i}, close up`).toBeLessThan(1);
  }
});
