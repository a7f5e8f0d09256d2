import type { Page } from "@playwright/test";
import type L from "leaflet";
import { cellStarting, expect, openLing, settled, tableRows, test } from "./fixtures";

/** How many points each canvas points layer on the map pane holds (projections, true positions). */
const mapPoints = (page: Page) =>
  page
    .locator("#map-pane canvas.unbend-points")
    .evaluateAll((cs) => cs.map((c) => Number((c as HTMLCanvasElement).dataset.points)));

/** Click a table row on its id cell (not a field in it), with Shift when `add`. */
const clickRow = (page: Page, table: string, id: string, add: boolean) =>
  page
    .locator(`${table} tbody tr[data-id="${id}"] td`)
    .first()
    .click(add ? { modifiers: ["Shift"] } : {});

test.describe("deleted points are never drawn", () => {
  test.beforeEach(({ page }) => openLing(page));

  test("select every control and target by Shift-clicking rows, press Delete: the tables and the map hold none of them, the last path is marked for reference", async ({
    page,
  }) => {
    await expect(page.locator("#map-pane .unbend-target-label")).toHaveCount(5);
    const controls = ["A", "B", "C", "D", "E"],
      targets = ["1", "2", "3", "4", "5"];
    await clickRow(page, "#controls-table", "A", false);
    for (const id of controls.slice(1)) await clickRow(page, "#controls-table", id, true);
    for (const id of targets) await clickRow(page, "#targets-table", id, true);
    // Shift-click adds rows to the selection; it selects no page text from one click to the next.
    expect(await page.evaluate(() => window.getSelection()?.toString() ?? "")).toBe("");
    await expect(page.locator('#controls-table tbody tr[aria-selected="true"]')).toHaveCount(5);
    await expect(page.locator('#targets-table tbody tr[aria-selected="true"]')).toHaveCount(5);
    await page.keyboard.press("Delete");
    await expect(page.locator("#tool-status")).toContainText("Deleted A, B, C, D, E, 1, 2, 3, 4, 5");
    await expect(page.locator("#controls-table tbody tr")).toHaveCount(0);
    await expect(page.locator("#targets-table tbody tr")).toHaveCount(0);
    await expect(page.locator("#map-pane .unbend-target-label")).toHaveCount(0);
    await expect(page.locator("#map-pane .unbend-control")).toHaveCount(0);
    expect((await mapPoints(page)).every((n) => n === 0)).toBe(true);
    await expect(page.locator("#map-pane .unbend-residual")).toHaveCount(0);
    // The last good path stays, marked as such, and the diagnostics say what it is.
    await expect(page.locator("#map-pane path.unbend-path")).toHaveCount(0);
    await expect(page.locator("#map-pane path.unbend-path-reference")).toHaveCount(1);
    await expect(page.locator("#map-pane .unbend-reference-label")).toContainText("for reference");
    await expect(page.locator("#fit-status")).toContainText("The fit was refused");
    await expect(page.locator("#fit-status")).toContainText("for reference only");
    // Undo brings them back, placed by a fit again.
    await page.keyboard.press("Control+z");
    await expect(page.locator("#targets-table tbody tr")).toHaveCount(5);
    await expect(page.locator("#map-pane .unbend-target-label")).toHaveCount(5);
    await expect(page.locator("#map-pane path.unbend-path")).toHaveCount(1);
    await expect(page.locator("#map-pane path.unbend-path-reference")).toHaveCount(0);
    await settled(page);
  });

  test("a refused fit (all controls but one disabled) places no target: the table's map columns are empty and the map draws none", async ({
    page,
  }) => {
    for (const id of ["A", "B", "C", "D"]) await page.getByLabel(`use control ${id} in the fit`).uncheck();
    await expect(page.locator("#fit-status")).toContainText("The fit was refused");
    const rows = await tableRows(page, "targets");
    expect(rows).toHaveLength(5);
    for (const cells of rows) {
      // id, col, row, S, t stand (no fit needed); X, Y and the error estimate are not this fit's to give.
      expect(Number(cells.S)).not.toBeNaN();
      expect([cells.X, cells.Y, cells["error estimate (km)"]]).toEqual(["–", "–", "–"]);
    }
    await expect(page.locator("#targets-table caption")).toContainText("not projected");
    await expect(page.locator("#map-pane .unbend-target-label")).toHaveCount(0);
    expect((await mapPoints(page)).every((n) => n === 0)).toBe(true);
    // The controls table keeps no residual from the last good fit.
    const residuals = await page
      .locator("#controls-table tbody tr")
      .evaluateAll((rows) => rows.map((r) => r.querySelectorAll("td")[7]?.textContent));
    expect(residuals).toEqual(["–", "–", "–", "–", "–"]);
  });

  test("a refused fit exports no targets: the CSV and GeoJSON are refused with a reason, and written again once it fits", async ({
    page,
  }) => {
    const menu = page.locator("#data-menu");
    let downloads = 0;
    page.on("download", () => downloads++);
    for (const id of ["A", "B", "C", "D"]) await page.getByLabel(`use control ${id} in the fit`).uncheck();
    await expect(page.locator("#fit-status")).toContainText("The fit was refused");
    await menu.locator("summary").click();
    await page.locator("#export-csv").click();
    await expect(page.locator("#tool-status")).toContainText(
      "The fit was refused, so the targets CSV cannot be written",
    );
    await page.getByLabel("use control A in the fit").check();
    await page.getByLabel("use control B in the fit").check();
    await expect(page.locator("#fit-status")).not.toContainText("The fit was refused");
    if ((await menu.getAttribute("open")) === null) await menu.locator("summary").click();
    const [d] = await Promise.all([page.waitForEvent("download"), page.locator("#export-csv").click()]);
    expect(d.suggestedFilename()).toMatch(/\.csv$/);
    expect(downloads).toBe(1);
  });
});

test("an edit, then at once another model: the flightpath answer for the edit does not stand for the new model", async ({
  page,
}) => {
  await page.goto("/?sample=chukchi");
  await expect(page.locator("#targets-table tbody tr")).toHaveCount(36);
  await settled(page);
  // Two commands in one task: the edit's full fit (in the worker) answers after the model changed.
  await page.evaluate(() => {
    type P = { model: string; controls: { id: string; map: [number, number] }[] };
    const app = (window as unknown as { unbend: { run(label: string, c: (p: P) => P): void } }).unbend;
    app.run("nudge C2", (p) => ({
      ...p,
      controls: p.controls.map((c) => (c.id === "C2" ? { ...c, map: [c.map[0] + 0.01, c.map[1]] } : c)),
    }));
    app.run("switch the model to affine", (p) => ({ ...p, model: "affine" }));
  });
  await expect(page.locator("#fit-status")).toContainText("Model affine");
  // The worker's answer (hundreds of milliseconds) arrives meanwhile; it is not this fit's.
  await page.waitForTimeout(2500);
  await expect(page.locator("#model")).toHaveValue("affine");
  await expect(page.locator("#fit-status")).toContainText("Model affine");
  await expect(page.locator("#fit-status")).not.toContainText("flightpath");
});

test.describe("diagnostics that warn when they should", () => {
  test("three of the four off-line controls left out leave the crab unconstrained: a warning, rounded, with what to do on this page", async ({
    page,
  }) => {
    await page.goto("/?sample=chukchi");
    await expect(page.locator("#targets-table tbody tr")).toHaveCount(36);
    await settled(page);
    // Nine controls, four far off the line: no warning.
    await expect(page.locator("#diagnostics li.unbend-warning")).toHaveCount(0);
    await expect(page.locator("#diagnostics li").first()).toHaveText("No warnings.");
    // One off-line control left out still holds the crab (3.6° ± 0.8° without C2): three do not.
    for (const id of ["C2", "C4", "C8"]) {
      await page.getByLabel(`use control ${id} in the fit`).uncheck();
      await settled(page);
    }
    const warning = page.locator("#diagnostics li.unbend-warning").filter({ hasText: "crab angle is not constrained" });
    await expect(warning).toHaveCount(1);
    // The crab to its uncertainty's figures (4.1° ± 3.5°), and advice naming the page's tool, not a flag.
    await expect(page.locator("#fit-status")).toContainText(/crab estimated: \d+\.\d° ± \d+\.\d°/);
    await expect(warning.locator(".unbend-advice")).toContainText("Control pair (P)");
    await expect(page.locator("#diagnostics")).not.toContainText("--");
    for (const id of ["C2", "C4", "C8"]) await page.getByLabel(`use control ${id} in the fit`).check();
    await settled(page);
    await expect(page.locator("#diagnostics li.unbend-warning")).toHaveCount(0);
  });

  test("ling1978 on a strip whose units are not the map's: the scale is named, and giving the pixel size in map units quiets it", async ({
    page,
  }) => {
    await openLing(page);
    await page.locator("#model").selectOption("ling1978");
    await expect(page.locator("#fit-status")).toContainText("Model ling1978");
    // The paper's method passes through Table 1's controls, all on one line: that is said (e2e below), nothing else.
    const others = page.locator("#diagnostics li.unbend-warning").filter({ hasNotText: "zero by construction" });
    await expect(page.locator("#diagnostics li.unbend-warning")).toHaveCount(1);
    await expect(others).toHaveCount(0);
    // The strip as a person's scan: 50 pixels per quarter inch, so S and t in pixels against a map in quarter inches.
    await page.locator("#pixel-along").fill("50");
    await page.locator("#pixel-along").press("Tab");
    await page.locator("#pixel-across").fill("50");
    await page.locator("#pixel-across").press("Tab");
    const warning = page.locator("#diagnostics li.unbend-warning").filter({ hasText: "k = 1 is assumed" });
    await expect(warning).toHaveCount(1);
    await expect(warning).toContainText("the strip's units do not match the map's");
    await expect(warning.locator(".unbend-advice")).toContainText("pixel sizes under the strip");
    await page.locator("#pixel-along").fill("1");
    await page.locator("#pixel-along").press("Tab");
    await page.locator("#pixel-across").fill("1");
    await page.locator("#pixel-across").press("Tab");
    await expect(others).toHaveCount(0);
  });

  test("residuals zero by construction are said so, with where the accuracy is read; a least-squares fit says nothing of it", async ({
    page,
  }) => {
    await openLing(page);
    const zero = page.locator("#diagnostics li.unbend-warning").filter({ hasText: "zero by construction" });
    // The default model on Table 1's five controls, all on the line: the path through every one.
    await expect(zero).toHaveCount(1);
    await expect(zero).toContainText(
      "The residuals are zero by construction: the fit has as many free parameters as the controls have coordinates",
    );
    await expect(zero).toContainText("the leave-one-out errors (each control against a fit without it) tell it.");
    await expect(zero.locator(".unbend-advice")).toContainText("leave-one-out error is in the controls table");
    const rows = await tableRows(page, "controls");
    expect(rows.map((r) => cellStarting(r, "residual ("))).toEqual(["0.000", "0.000", "0.000", "0.000", "0.000"]);
    expect(rows.every((r) => Number(cellStarting(r, "leave-one-out (")) > 0.05)).toBe(true);
    // helmert's four parameters by least squares on five controls: residuals that are the controls' own, and no word.
    await page.locator("#model").selectOption("helmert");
    await expect(page.locator("#fit-status")).toContainText("Model helmert");
    await expect(zero).toHaveCount(0);
    const helmert = await tableRows(page, "controls");
    expect(helmert.some((r) => Number(cellStarting(r, "residual (")) > 0.01)).toBe(true);
    // Two controls, its fewest: through both, and a control more is what checks it.
    for (const id of ["B", "C", "D"]) await page.getByLabel(`use control ${id} in the fit`).uncheck();
    await expect(zero).toHaveCount(1);
    await expect(zero).toContainText("with the fewest controls it takes, the model has as many free parameters");
    await expect(zero).toContainText("add a control");
    await page.getByLabel("use control C in the fit").check();
    await expect(zero).toHaveCount(0);
  });

  test("a model the page cannot fit leaves no other model's numbers in the tables, while the menu names it", async ({
    page,
  }) => {
    await page.goto("/?sample=chukchi");
    await expect(page.locator("#targets-table tbody tr")).toHaveCount(36);
    await settled(page);
    expect((await tableRows(page, "targets"))[0]!.X).not.toBe("–");
    await page.locator("#model").selectOption("ling1978");
    await expect(page.locator("#model")).toHaveValue("ling1978");
    await expect(page.locator("#fit-status")).toContainText("The fit was refused");
    await expect(page.locator("#diagnostics li.unbend-error")).toContainText("ling1978 needs y(x)");
    for (const cells of await tableRows(page, "targets"))
      expect([cells.X, cells.Y, cells["error estimate (km)"]]).toEqual(["–", "–", "–"]);
    const residuals = await page
      .locator("#controls-table tbody tr")
      .evaluateAll((rows) => rows.map((r) => r.querySelectorAll("td")[7]?.textContent));
    expect(new Set(residuals)).toEqual(new Set(["–"]));
    await expect(page.locator("#map-pane path.unbend-path-reference")).toHaveCount(1);
  });
});

test("past 500 targets each is a square of its colour at its projection on the map, and nothing is drawn away from them", async ({
  page,
}) => {
  await openLing(page);
  await page.evaluate(() => {
    let seed = 7;
    const rand = () => (seed = (seed * 1103515245 + 12345) % 2147483648) / 2147483648;
    const targets = Array.from({ length: 1000 }, (_, i) => ({ id: `q${i}`, strip: [60 * rand(), 8 - 16 * rand()] }));
    (
      window as unknown as { unbend: { history: { run(l: string, f: (p: object) => object): void } } }
    ).unbend.history.run("1,000 targets", (p) => ({ ...p, targets }));
  });
  await settled(page);
  await expect.poll(() => mapPoints(page)).toContain(1000);
  const got = await page.evaluate(() => {
    // eslint-disable-next-line @typescript-eslint/no-explicit-any -- the page's own objects
    const unbend = (window as any).unbend;
    const pane = unbend.mapPane,
      map = pane.map as L.Map;
    const xy = unbend.fits.lastOutcome.solution.targets as Float64Array;
    const canvas = [...map.getContainer().querySelectorAll("canvas.unbend-points")].find(
      (c) => (c as HTMLCanvasElement).dataset.points === "1000",
    ) as HTMLCanvasElement;
    const ratio = canvas.width / canvas.clientWidth;
    const { data, width: w, height: h } = canvas.getContext("2d")!.getImageData(0, 0, canvas.width, canvas.height);
    const at: [number, number][] = [];
    for (let i = 0; i < xy.length; i += 2) {
      const p = map.latLngToContainerPoint(pane.toLatLng(xy[i], xy[i + 1]));
      at.push([p.x * ratio, p.y * ratio]);
    }
    const pixel = (x: number, y: number) => Array.from(data.subarray(4 * (y * w + x), 4 * (y * w + x) + 4));
    let under = 0,
      off = 0,
      strays = 0,
      away = 0;
    for (const [x, y] of at) {
      if (x < 1 || y < 1 || x >= w - 1 || y >= h - 1) continue;
      const [r, g, b, a] = pixel(Math.floor(x), Math.floor(y));
      if (r === 179 && g === 38 && b === 30 && a === 255) under++;
      else off++;
    }
    // Every fourth pixel farther than 3.5 device pixels from every projection: transparent.
    const reach = 3.5 * ratio;
    for (let y = 0; y < h; y += 2)
      for (let x = 0; x < w; x += 2) {
        if (at.some(([px, py]) => Math.abs(px - x - 0.5) <= reach && Math.abs(py - y - 0.5) <= reach)) continue;
        away++;
        if (pixel(x, y)[3] !== 0) strays++;
      }
    return { under, off, strays, away };
  });
  expect(got.under).toBeGreaterThan(500);
  expect(got.off).toBe(0);
  expect(got.away).toBeGreaterThan(10_000);
  expect(got.strays).toBe(0);
});

test("the residual vectors follow a drag in place: one per enabled control, starting at its control, and a disabled control's goes", async ({
  page,
}) => {
  await openLing(page);
  const vectors = page.locator("#map-pane path.unbend-residual");
  await expect(vectors).toHaveCount(5);
  /** Each vector's start, and its control's marker centre, in page pixels. */
  const starts = () =>
    page.evaluate(() =>
      Array.from(document.querySelectorAll("#map-pane path.unbend-residual"), (p) => {
        const path = p as SVGPathElement,
          m = path.getScreenCTM()!,
          q = path.getPointAtLength(0);
        return [m.a * q.x + m.c * q.y + m.e, m.b * q.x + m.d * q.y + m.f];
      }),
    );
  const markers = async () =>
    Promise.all(
      ["A", "B", "C", "D", "E"].map(async (id) => {
        const b = (await page.getByRole("button", { name: `control ${id} on the map` }).boundingBox())!;
        return [b.x + b.width / 2, b.y + b.height / 2];
      }),
    );
  const near = (a: number[][], b: number[][]) =>
    a.every((p) => b.some((q) => Math.hypot(p[0]! - q[0]!, p[1]! - q[1]!) < 1.5));
  expect(near(await starts(), await markers())).toBe(true);
  const first = await vectors.first().elementHandle();
  const before = await vectors.first().getAttribute("d");
  const c = (await page.getByRole("button", { name: "control C on the map" }).boundingBox())!;
  await page.mouse.move(c.x + c.width / 2, c.y + c.height / 2);
  await page.mouse.down();
  for (let k = 1; k <= 5; k++) {
    await page.mouse.move(c.x + c.width / 2 + 6 * k, c.y + c.height / 2 - 4 * k);
    await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => r(undefined))));
  }
  // Mid-drag: the same element, redrawn; still one a control, each at its control.
  expect(await first!.evaluate((p) => p.isConnected)).toBe(true);
  expect(await first!.getAttribute("d")).not.toBe(before);
  await expect(vectors).toHaveCount(5);
  expect(near(await starts(), await markers())).toBe(true);
  await page.mouse.up();
  await settled(page);
  await page.getByLabel("use control D in the fit").uncheck();
  await settled(page);
  await expect(vectors).toHaveCount(4);
  expect(near(await starts(), await markers())).toBe(true);
});
