/**
 * A person sees everything they work on: large strips and maps framed whole, predictions that
 * keep the panes on their content, the flight line drawn at once, tiles that fail said so, panes
 * that grow with the window, errors that go and views that come back on undo.
 */
import type { Page } from "@playwright/test";
import { clickPane, expect, kept, openLing, status, test } from "./fixtures";
import { greyPng, png } from "./image-files";

type Pane = "strip" | "map";
interface AppWindow {
  unbend: {
    strip: { map: L.Map };
    mapPane: { map: L.Map };
    history: { current: { controls: unknown[] }; run(label: string, f: (p: unknown) => unknown): void };
  };
}

/** A pane's view: its bounds in pane coordinates (lng = x, lat = y), its zoom and zoom limits. */
interface View {
  west: number;
  east: number;
  south: number;
  north: number;
  lat: number;
  lng: number;
  zoom: number;
  min: number;
  max: number;
}

const viewOf = (page: Page, pane: Pane): Promise<View> =>
  page.evaluate((pane) => {
    const app = (window as unknown as AppWindow).unbend;
    const m = pane === "strip" ? app.strip.map : app.mapPane.map;
    const b = m.getBounds(),
      c = m.getCenter();
    return {
      west: b.getWest(),
      east: b.getEast(),
      south: b.getSouth(),
      north: b.getNorth(),
      lat: c.lat,
      lng: c.lng,
      zoom: m.getZoom(),
      min: m.getMinZoom(),
      max: m.getMaxZoom(),
    };
  }, pane);

/** Does the view show all of [x0, x1] x [y0, y1]? */
const showsAll = (v: View, x0: number, x1: number, y0: number, y1: number) =>
  v.west <= x0 && v.east >= x1 && v.south <= y0 && v.north >= y1;

const setView = (page: Page, pane: Pane, lat: number, lng: number, zoom: number) =>
  page.evaluate(
    ({ pane, lat, lng, zoom }) => {
      const app = (window as unknown as AppWindow).unbend;
      (pane === "strip" ? app.strip.map : app.mapPane.map).setView([lat, lng], zoom, { animate: false });
    },
    { pane, lat, lng, zoom },
  );

/** Click a pane at a fraction of its width and height. */
/** The project with no controls and no targets: a person's own, before their first pair. */
const noPoints = (page: Page) =>
  page.evaluate(() =>
    (window as unknown as AppWindow).unbend.history.run("no points", (p) => ({
      ...(p as object),
      controls: [],
      targets: [],
    })),
  );

const file = (name: string, mimeType: string, buffer: Buffer) => ({ name, mimeType, buffer });

/** A 2,000 x 1,500 map, 50 m a pixel, north up, its top-left corner at E 500,000, N 7,800,000 (a UTM-like world file). */
const UTM = { x0: 500_000, x1: 600_000, y0: 7_725_000, y1: 7_800_000, pixel: 50 } as const;
const utmFiles = () => [
  file(
    "utm.png",
    "image/png",
    greyPng(2000, 1500, (y, out) => out.fill(y < 750 ? 90 : 180)),
  ),
  file("utm.pgw", "text/plain", Buffer.from("50\n0\n0\n-50\n500025\n7799975\n")),
];

async function openUtmMap(page: Page): Promise<void> {
  await page.locator("#open-map-image").setInputFiles(utmFiles());
  await expect(page.locator("#tool-status")).toContainText("Placed by utm.pgw");
}

test.describe("a large strip or map is seen whole", () => {
  test("a 20,000 x 4,000 strip opens whole; zoomed in to a pixel, the fit button and F show it whole again", async ({
    page,
  }) => {
    test.setTimeout(180_000);
    await openLing(page);
    const W = 20_000,
      H = 4_000;
    const buf = greyPng(W, H, (y, out) => out.fill(y < H / 2 ? 60 : 200));
    await page.locator("#open-strip-image").setInputFiles(file("long.png", "image/png", buf));
    await expect(status(page)).toContainText("Opened long.png (20000 x 4000 pixels)", { timeout: 150_000 });
    let v = await viewOf(page, "strip");
    expect(showsAll(v, 0, W, -H, 0), JSON.stringify(v)).toBe(true);
    // Further out than the whole strip (a margin), and in until an image pixel is 8 screen pixels or more.
    expect(v.min).toBeLessThan(v.zoom);
    expect(2 ** v.max).toBeGreaterThanOrEqual(8);
    await setView(page, "strip", -100, 100, 3);
    expect((await viewOf(page, "strip")).zoom).toBe(3);
    await page.getByRole("button", { name: "fit the strip to the view" }).click();
    v = await viewOf(page, "strip");
    expect(showsAll(v, 0, W, -H, 0), JSON.stringify(v)).toBe(true);
    await setView(page, "strip", -3900, 19900, 3);
    await page.locator("#strip-pane").hover();
    await page.keyboard.press("f");
    expect(showsAll(await viewOf(page, "strip"), 0, W, -H, 0)).toBe(true);
  });

  test("a 2,000 x 1,500 map in metres opens whole and zooms to a pixel; a view left 500 km off is framed again after a reload", async ({
    page,
  }) => {
    await openLing(page);
    await noPoints(page);
    await openUtmMap(page);
    let v = await viewOf(page, "map");
    expect(showsAll(v, UTM.x0, UTM.x1, UTM.y0, UTM.y1), JSON.stringify(v)).toBe(true);
    expect(v.min).toBeLessThan(v.zoom);
    // A 50 m pixel can be made 8 screen pixels or more.
    expect(UTM.pixel * 2 ** v.max).toBeGreaterThanOrEqual(8);
    await setView(page, "map", 7_760_000, 550_000, v.max);
    expect((await viewOf(page, "map")).zoom).toBe(v.max);
    await page.getByRole("button", { name: "fit the map to the view" }).click();
    v = await viewOf(page, "map");
    expect(showsAll(v, UTM.x0, UTM.x1, UTM.y0, UTM.y1)).toBe(true);
    // The person's view ends 500 km south of the image; the page is reloaded.
    await setView(page, "map", 7_260_000, 550_000, v.zoom);
    await kept(page);
    await page.reload();
    await page.waitForFunction(() => "unbend" in window);
    await expect(page.locator("#notice")).toContainText("Reopened your autosaved project");
    v = await viewOf(page, "map");
    expect(showsAll(v, UTM.x0, UTM.x1, UTM.y0, UTM.y1), JSON.stringify(v)).toBe(true);
  });
});

test.describe("the first pairs keep both panes on their content", () => {
  test.beforeEach(({ page }) => openLing(page));

  test("with every control deleted, a click in the pair tool predicts nothing and moves neither pane", async ({
    page,
  }) => {
    await page.getByRole("button", { name: "control A on the strip" }).click();
    for (const id of ["B", "C", "D", "E"])
      await page.getByRole("button", { name: `control ${id} on the strip` }).click({ modifiers: ["Shift"] });
    await page.keyboard.press("Delete");
    await expect(page.locator("#controls-table tbody tr")).toHaveCount(0);
    const map = await viewOf(page, "map"),
      strip = await viewOf(page, "strip");
    await page.keyboard.press("p");
    await clickPane(page, "strip", 0.5, 0.4);
    await expect(page.locator("#strip-pane .unbend-pending")).toHaveCount(1);
    await expect(status(page)).toHaveText(
      "Now click the same point on the map. No prediction: there is no fit of these controls yet.",
    );
    await expect(page.locator(".unbend-predicted")).toHaveCount(0);
    expect(await viewOf(page, "map")).toEqual(map);
    await page.keyboard.press("Escape");
    // The map first: the strip stays.
    await clickPane(page, "map", 0.5, 0.4);
    await expect(status(page)).toHaveText(
      "Now click the same point on the strip. No prediction: there is no fit of these controls yet.",
    );
    await expect(page.locator(".unbend-predicted")).toHaveCount(0);
    expect(await viewOf(page, "strip")).toEqual(strip);
  });

  test("a strip click beyond the controls predicts nothing, and says why", async ({ page }) => {
    await page.keyboard.press("p");
    await clickPane(page, "strip", 0.99, 0.4);
    await expect(page.locator("#strip-pane .unbend-pending")).toHaveCount(1);
    await expect(status(page)).toHaveText(
      "Now click the same point on the map. No prediction: the point lies beyond the controls along the strip, where the fit extrapolates.",
    );
    await expect(page.locator(".unbend-predicted")).toHaveCount(0);
  });

  test("on the sample's controls with a map of my own in metres, a strip click does not send the map off the image", async ({
    page,
  }) => {
    await openUtmMap(page);
    const before = await viewOf(page, "map");
    expect(showsAll(before, UTM.x0, UTM.x1, UTM.y0, UTM.y1)).toBe(true);
    await page.keyboard.press("p");
    await clickPane(page, "strip", 0.55, 0.3);
    await expect(page.locator("#strip-pane .unbend-pending")).toHaveCount(1);
    await expect(page.locator("#map-pane .unbend-predicted")).toHaveCount(0);
    expect(await viewOf(page, "map")).toEqual(before);
  });

  test("Esc after a prediction puts the map's view back where it was", async ({ page }) => {
    // The map zoomed in on control A, far from where the next pair's map end is predicted.
    const a = await page.evaluate(() => {
      const c = (window as unknown as { unbend: { history: { current: { controls: { map: number[] }[] } } } }).unbend
        .history.current.controls[0]!;
      return c.map;
    });
    await setView(page, "map", a[1]!, a[0]!, 7);
    const before = await viewOf(page, "map");
    await page.keyboard.press("p");
    await clickPane(page, "strip", 0.55, 0.3);
    await expect(page.locator("#map-pane .unbend-predicted")).toHaveCount(1);
    expect((await viewOf(page, "map")).lng).not.toBe(before.lng);
    await page.keyboard.press("Escape");
    await expect(page.locator("#map-pane .unbend-predicted")).toHaveCount(0);
    expect(await viewOf(page, "map")).toEqual(before);
  });
});

test("a flight line drawn before any fit is drawn at once, its S/t grid along it", async ({ page }) => {
  await openLing(page);
  await noPoints(page);
  await page.keyboard.press("l");
  const box = (await page.locator("#strip-pane").boundingBox())!;
  const clicks = [
    [box.x + 0.2 * box.width, box.y + 0.8 * box.height],
    [box.x + 0.8 * box.width, box.y + 0.3 * box.height],
  ] as const;
  for (const [x, y] of clicks) await page.mouse.click(x, y);
  await expect(status(page)).toContainText("Flight line drawn");
  const drawn = await page.evaluate(() => {
    const path = document.querySelector<SVGPathElement>("#strip-pane path.unbend-flight-line");
    if (!path) return undefined;
    const n = (path.getAttribute("d") ?? "").match(/-?\d+(\.\d+)?(e-?\d+)?/g)!.map(Number);
    const m = path.getScreenCTM()!;
    const at = (i: number) => new DOMPoint(n[i], n[i + 1]).matrixTransform(m);
    const a = at(0),
      b = at(n.length - 2);
    const labels = (cls: string) =>
      [...document.querySelectorAll<HTMLElement>(`#strip-pane .${cls}`)].map((e) => {
        const r = e.getBoundingClientRect();
        return [r.left, r.top];
      });
    return { a: [a.x, a.y], b: [b.x, b.y], S: labels("unbend-grid-label-x"), t: labels("unbend-grid-label-y") };
  });
  expect(drawn, "the flight line is drawn").toBeDefined();
  const { a, b, S, t } = drawn!;
  const angle = (p: readonly number[], q: readonly number[]) =>
    (Math.atan2(q[1]! - p[1]!, q[0]! - p[0]!) * 180) / Math.PI;
  const offLine = ([x, y]: readonly number[]) =>
    Math.abs((b[0]! - a[0]!) * (a[1]! - y!) - (a[0]! - x!) * (b[1]! - a[1]!)) /
    Math.hypot(b[0]! - a[0]!, b[1]! - a[1]!);
  // Through both clicks, to within a screen pixel or two.
  for (const c of clicks) expect(offLine(c)).toBeLessThan(2);
  // The S labels run along the line (at the grid's edge t0), the t labels across it.
  const along = angle(clicks[0], clicks[1]);
  expect(S.length).toBeGreaterThan(2);
  expect(t.length).toBeGreaterThan(2);
  const turn = (d: number) => ((((d - along) % 180) + 270) % 180) - 90;
  expect(Math.abs(turn(angle(S[0]!, S.at(-1)!)))).toBeLessThan(1);
  expect(Math.abs(Math.abs(turn(angle(t[0]!, t.at(-1)!))) - 90)).toBeLessThan(1);
});

test.describe("geographic maps show what they have", () => {
  test.beforeEach(({ page }) => openLing(page));

  test("offline, the map says how many tiles failed and from which host, and draws a graticule", async ({
    page,
    watched,
  }) => {
    await page.route("**/tiles/**", (route) => route.abort("internetdisconnected"));
    const origin = new URL(page.url());
    await page.evaluate((url) => {
      (window as unknown as AppWindow).unbend.history.run("geographic", (p) => ({
        ...(p as object),
        controls: [],
        targets: [],
        map: { kind: "geographic", crs: "", tiles: { url, attribution: "local tiles" } },
      }));
    }, `${origin.origin}/tiles/{z}/{x}/{y}.png`);
    const notice = page.locator("#map-pane .unbend-tile-notice");
    await expect(notice).toContainText(new RegExp(`\\d+ of \\d+ map tiles from ${origin.host} did not load`));
    await expect(page.locator("#map-pane .unbend-grid-label").first()).toContainText(/lon|lat/);
    // The failed loads are what this test provokes: the browser logs each.
    expect(
      watched.errors.every((e) => /Failed to load resource/.test(e)),
      watched.errors.join("\n"),
    ).toBe(true);
    watched.errors.length = 0;
  });

  test("a raster in degrees opened on a world view is framed", async ({ page }) => {
    await page.evaluate(() => {
      (window as unknown as AppWindow).unbend.history.run("geographic", (p) => ({
        ...(p as object),
        controls: [],
        targets: [],
        map: { kind: "geographic", crs: "", tiles: { url: "", attribution: "" } },
      }));
    });
    await expect(page.locator("#map-pane")).toHaveAttribute("aria-label", "map (lon/lat)");
    // 40 x 20 pixels, 0.25 degree by 0.1: bounds -170, 69, -160, 71.
    await page.locator("#open-map-image").setInputFiles([
      file(
        "r.png",
        "image/png",
        png(40, 20, () => [0, 200, 0]),
      ),
      file("r.pgw", "text/plain", Buffer.from("0.25\n0\n0\n-0.1\n-169.875\n70.95\n")),
    ]);
    await expect(status(page)).toContainText("Placed by r.pgw");
    const v = await viewOf(page, "map");
    expect(showsAll(v, -170, -160, 69, 71), JSON.stringify(v)).toBe(true);
    // Framed: the raster spans most of the view's width, not a speck.
    expect(10 / (v.east - v.west)).toBeGreaterThan(0.5);
  });
});

test("the panes grow with the window, and a splitter between them and the tables sets their height", async ({
  page,
}) => {
  await openLing(page);
  const height = () => page.locator("#strip-pane").evaluate((e) => e.clientHeight);
  const leafletHeight = (pane: Pane) =>
    page.evaluate((pane) => {
      const app = (window as unknown as AppWindow).unbend;
      return (pane === "strip" ? app.strip.map : app.mapPane.map).getSize().y;
    }, pane);
  const small = await height();
  await page.setViewportSize({ width: 1920, height: 1080 });
  await expect.poll(height).toBeGreaterThan(small + 200);
  await expect.poll(() => leafletHeight("map")).toBe(await height());
  const splitter = page.getByRole("separator", { name: "pane height" });
  const start = await height();
  const s = (await splitter.boundingBox())!;
  await page.mouse.move(s.x + s.width / 2, s.y + s.height / 2);
  await page.mouse.down();
  await page.mouse.move(s.x + s.width / 2, s.y + s.height / 2 - 60, { steps: 4 });
  await page.mouse.move(s.x + s.width / 2, s.y + s.height / 2 - 120, { steps: 4 });
  await page.mouse.up();
  await expect.poll(height).toBeCloseTo(start - 120, -1);
  await expect.poll(() => leafletHeight("strip")).toBe(await height());
  await expect(splitter).toHaveAttribute("aria-valuenow", String(await height()));
  // The keyboard moves it too.
  const dragged = await height();
  await splitter.focus();
  await page.keyboard.press("ArrowDown");
  await expect.poll(height).toBeGreaterThan(dragged);
});

test.describe("errors go, views come back", () => {
  test.beforeEach(({ page }) => openLing(page));

  test("an error box over the strip goes when the next action succeeds", async ({ page }) => {
    await page.locator("#open-strip-image").setInputFiles(file("notes.png", "image/png", Buffer.from("hello")));
    const box = page.locator("#strip-pane .unbend-image-status");
    await expect(box).toContainText("'notes.png' is not an image this app opens");
    await expect(box).toBeVisible();
    await page.keyboard.press("t");
    await clickPane(page, "strip", 0.4, 0.4);
    await expect(page.locator("#targets-table tbody tr")).toHaveCount(6);
    await expect(box).toBeHidden();
  });

  for (const pane of ["strip", "map"] as const) {
    test(`undoing an image on the ${pane} puts back the view from before it; redo frames the image again`, async ({
      page,
    }) => {
      const before = await viewOf(page, pane);
      if (pane === "strip")
        await page.locator("#open-strip-image").setInputFiles(
          file(
            "wide.png",
            "image/png",
            png(400, 200, () => [200, 200, 200]),
          ),
        );
      else await openUtmMap(page);
      await expect(status(page)).toContainText("Opened");
      const framed = await viewOf(page, pane);
      expect(framed).not.toEqual(before);
      await page.keyboard.press("Control+z");
      await expect.poll(() => viewOf(page, pane)).toEqual(before);
      await page.keyboard.press("Control+Shift+z");
      await expect.poll(() => viewOf(page, pane)).toEqual(framed);
    });
  }
});
