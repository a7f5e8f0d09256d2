import { readFileSync } from "node:fs";
import type { Page } from "@playwright/test";
import { cellStarting, expect, openLing, settled, tableRows, test } from "./fixtures";

/** The paper's column (6) for the five test points, from the bundled sample. */
const paper = readFileSync(new URL("../public/samples/ling1978-table1.csv", import.meta.url), "utf8")
  .split("\n")
  .filter((l) => l.startsWith("test,"))
  .map((l) => l.split(","))
  .map((f) => ({ id: f[1]!, X: Number(f[6]), Y: Number(f[7]) }));

/** The targets table as text, one array of cells per row. */
const targetRows = (page: Page) =>
  page
    .locator("#targets-table tbody tr")
    .evaluateAll((rows) => rows.map((r) => Array.from(r.querySelectorAll("td"), (td) => td.textContent ?? "")));

/** Drag an element by (dx, dy) screen pixels with the mouse, in small steps. */
async function drag(page: Page, selector: ReturnType<Page["locator"]>, dx: number, dy: number): Promise<void> {
  const box = (await selector.boundingBox())!;
  const x = box.x + box.width / 2,
    y = box.y + box.height / 2;
  await page.mouse.move(x, y);
  await page.mouse.down();
  await page.mouse.move(x + dx / 2, y + dy / 2, { steps: 5 });
  await page.mouse.move(x + dx, y + dy, { steps: 5 });
  await page.mouse.up();
}

test.beforeEach(({ page }) => openLing(page));

test("the app opens with two panes, the controls on both, and the tables", async ({ page }) => {
  await expect(page.locator("#strip-pane.leaflet-container")).toBeVisible();
  await expect(page.locator("#map-pane.leaflet-container")).toBeVisible();
  for (const id of ["A", "B", "C", "D", "E"]) {
    await expect(page.getByRole("button", { name: `control ${id} on the strip` })).toBeVisible();
    await expect(page.getByRole("button", { name: `control ${id} on the map` })).toBeVisible();
  }
  await expect(page.locator("#controls-table tbody tr")).toHaveCount(5);
  await expect(page.locator("#model")).toHaveValue("flightpath");
  await expect(page.locator("#diagnostics li").first()).toContainText(/k and the crab angle are not constrained/i);
  // The default model reports residual and leave-one-out per control.
  const loo = cellStarting((await tableRows(page, "controls"))[0]!, "leave-one-out (");
  expect(Number(loo)).toBeGreaterThan(0);
  await page.screenshot({ path: "test-results/app-1280x800.png" });
});

test("ling1978 puts the targets where the paper's column (6) does", async ({ page }) => {
  await page.locator("#model").selectOption("ling1978");
  await expect(page.locator("#fit-status")).toContainText("ling1978");
  const rows = await tableRows(page, "targets");
  expect(rows).toHaveLength(5);
  rows.forEach((cells, i) => {
    expect(cells.id).toBe(paper[i]!.id);
    expect(Math.abs(Number(cells.X) - paper[i]!.X)).toBeLessThanOrEqual(0.02);
    expect(Math.abs(Number(cells.Y) - paper[i]!.Y)).toBeLessThanOrEqual(0.02);
  });
});

for (const pane of ["map", "strip"]) {
  test(`dragging a control on the ${pane} refits, and Ctrl+Z / Ctrl+Shift+Z undo and redo it exactly`, async ({
    page,
  }) => {
    const before = await targetRows(page);
    const controlsBefore = await page.locator("#controls-table tbody").textContent();
    // Test point 4's label on the map sits at its projection.
    const label = page.locator("#map-pane .unbend-target-label").filter({ hasText: /^4$/ });
    const onMap = async () => {
      const b = (await label.boundingBox())!;
      return [Math.round(b.x), Math.round(b.y)];
    };
    const drawnBefore = await onMap();
    await drag(page, page.getByRole("button", { name: `control C on the ${pane}` }), 0, -40);
    await expect.poll(() => targetRows(page)).not.toEqual(before);
    await settled(page);
    const after = await targetRows(page);
    // ... and it moved on the map with the numbers in the table.
    expect(await onMap()).not.toEqual(drawnBefore);
    // The dragged control moved in the table, in the pane's frame.
    expect(await page.locator("#controls-table tbody").textContent()).not.toBe(controlsBefore);
    await page.keyboard.press("Control+z");
    await expect.poll(() => targetRows(page)).toEqual(before);
    expect(await page.locator("#controls-table tbody").textContent()).toBe(controlsBefore);
    await expect.poll(onMap).toEqual(drawnBefore);
    await page.keyboard.press("Control+Shift+z");
    await expect.poll(() => targetRows(page)).toEqual(after);
  });
}

test("the envelope-of-circles layer comes and goes with its toggle", async ({ page }) => {
  const layer = page.locator("#map-pane .leaflet-unbend-envelope-pane path.unbend-envelope");
  await expect(layer).toHaveCount(0);
  await page.getByLabel("envelope of circles").check();
  await expect(layer).toHaveCount(6); // the path and one circle per control
  await page.getByLabel("envelope of circles").uncheck();
  await expect(layer).toHaveCount(0);
});

test("a model that refuses Table 1's controls says why and shows no other model's numbers", async ({ page }) => {
  const before = await targetRows(page);
  const beforeRows = await tableRows(page, "targets");
  await page.locator("#model").selectOption("tps");
  await expect(page.locator("#diagnostics [role=alert]")).toContainText("tps: the system is singular");
  // The targets' strip positions stand; where tps would put them, nobody knows.
  const refused = await tableRows(page, "targets");
  const placed = (rows: Record<string, string>[]) =>
    rows.map((r) => [r.id, r.label, r.floe, r.time, r.col, r.row, r.S, r.t]);
  expect(placed(refused)).toEqual(placed(beforeRows));
  for (const cells of refused) expect([cells.X, cells.Y]).toEqual(["–", "–"]);
  // Choosing a model that works again refits.
  await page.locator("#model").selectOption("ling1978");
  await expect(page.locator("#diagnostics [role=alert]")).toHaveCount(0);
  await expect.poll(() => targetRows(page)).not.toEqual(before);
});

test("ling1978's diagnostics say its result depends on the map's axes; flightpath's do not", async ({ page }) => {
  const note = page.locator("#diagnostics li.unbend-note");
  await expect(page.locator("#fit-status")).toContainText("flightpath");
  await expect(note).toHaveCount(0);
  await page.locator("#model").selectOption("ling1978");
  await expect(note).toHaveCount(1);
  await expect(note).toContainText("ling1978's result depends on the map's axes");
  await expect(note).toContainText("on a rotated map give a different answer");
  await page.locator("#model").selectOption("flightpath");
  await expect(note).toHaveCount(0);
});

test("clicking a control's row centres both panes on it", async ({ page }) => {
  for (const id of ["A", "E"]) {
    await page.locator(`#controls-table tbody tr[data-id="${id}"] td`).first().click();
    for (const pane of ["strip", "map"]) {
      const paneBox = (await page.locator(`#${pane}-pane`).boundingBox())!;
      const m = (await page.getByRole("button", { name: `control ${id} on the ${pane}` }).boundingBox())!;
      expect(Math.abs(m.x + m.width / 2 - (paneBox.x + paneBox.width / 2))).toBeLessThan(3);
      expect(Math.abs(m.y + m.height / 2 - (paneBox.y + paneBox.height / 2))).toBeLessThan(3);
    }
  }
});

test("a drag refits live before the drop, and only the drop goes on the undo stack", async ({ page }) => {
  const before = await targetRows(page);
  const box = (await page.getByRole("button", { name: "control D on the map" }).boundingBox())!;
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  await page.mouse.down();
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2 - 30, { steps: 8 });
  await expect.poll(() => targetRows(page)).not.toEqual(before);
  await expect(page.locator("#undo")).toBeDisabled();
  await page.mouse.up();
  await expect(page.locator("#undo")).toBeEnabled();
  await page.locator("#undo").click();
  await expect.poll(() => targetRows(page)).toEqual(before);
  await expect(page.locator("#undo")).toBeDisabled();
});

test("a drag that ling1978 refuses shows its message and places no target; undo recovers", async ({ page }) => {
  await page.locator("#model").selectOption("ling1978");
  await expect(page.locator("#fit-status")).toContainText("ling1978");
  const good = await targetRows(page);
  // C dragged west of B: map x no longer increases along the controls.
  await drag(page, page.getByRole("button", { name: "control C on the map" }), -220, 0);
  await expect(page.locator("#diagnostics [role=alert]")).toContainText("control C: map X");
  await expect(page.locator("#diagnostics [role=alert]")).toContainText("use the default model flightpath");
  // X and Y (the cells after the id): not placed.
  for (const cells of await targetRows(page)) expect(cells.slice(1, 3)).toEqual(["–", "–"]);
  await expect(page.locator("#map-pane path.unbend-path-reference")).toHaveCount(1);
  await page.keyboard.press("Control+z");
  await expect(page.locator("#diagnostics [role=alert]")).toHaveCount(0);
  expect(await targetRows(page)).toEqual(good);
});

test("disabling a control refits without it, as an undoable command", async ({ page }) => {
  const before = await targetRows(page);
  await page.getByLabel("use control C in the fit").uncheck();
  await expect.poll(() => targetRows(page)).not.toEqual(before);
  await expect(page.getByRole("button", { name: "control C on the map" })).toHaveClass(/unbend-disabled/);
  await page.keyboard.press("Control+z");
  await expect.poll(() => targetRows(page)).toEqual(before);
  await expect(page.getByLabel("use control C in the fit")).toBeChecked();
});

test("dragging a control with 10,000 targets refits, reprojects and redraws every frame (timings logged, not asserted)", async ({
  page,
}) => {
  await page.evaluate(() => {
    interface Target {
      id: string;
      strip: [number, number];
    }
    interface Project {
      targets: readonly Target[];
    }
    const app = (window as unknown as { unbend: { history: { run(label: string, f: (p: Project) => Project): void } } })
      .unbend;
    let seed = 12345;
    const rand = () => (seed = (seed * 1103515245 + 12345) % 2147483648) / 2147483648;
    const targets = Array.from({ length: 10_000 }, (_, i) => ({
      id: `p${i}`,
      strip: [60 * rand(), 8 - 16 * rand()] as [number, number],
    }));
    app.history.run("10,000 targets", (p) => ({ ...p, targets }));
  });
  await expect(page.locator("#targets-table caption")).toContainText("the first 100 of 10000");
  const before = await targetRows(page);
  const start = await page.evaluate(
    () => (window as unknown as { unbend: { drawTimes: number[] } }).unbend.drawTimes.length,
  );
  const box = (await page.getByRole("button", { name: "control C on the map" }).boundingBox())!;
  const x = box.x + box.width / 2,
    y = box.y + box.height / 2;
  await page.mouse.move(x, y);
  await page.mouse.down();
  for (let i = 1; i <= 60; i++) {
    await page.mouse.move(x + i, y - i);
    await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => r(undefined))));
  }
  await page.mouse.up();
  const times = await page.evaluate(() => (window as unknown as { unbend: { drawTimes: number[] } }).unbend.drawTimes);
  // The first frames of a drag warm up the JIT; the budget is for the drag's steady state.
  const WARM_UP = 5;
  const drag = times.slice(start + WARM_UP).sort((a, b) => a - b);
  expect(drag.length).toBeGreaterThanOrEqual(40);
  const p95 = drag[Math.floor(0.95 * (drag.length - 1))]!;
  console.log(
    `10,000 targets: ${drag.length} redraws, median ${drag[drag.length >> 1]!.toFixed(1)} ms, p95 ${p95.toFixed(1)} ms`,
  );
  // Speed is a measurement, not a pass mark (a loaded CI machine is no benchmark): the numbers
  // logged above are what the README and the notes report. What must hold: the targets moved.
  await expect.poll(() => targetRows(page)).not.toEqual(before);
});

test("arrow keys on a focused control marker move it, one undoable step per press", async ({ page }) => {
  const before = await page.locator('#controls-table tbody tr[data-id="D"]').textContent();
  const targetsBefore = await targetRows(page);
  const marker = page.getByRole("button", { name: "control D on the map" });
  await marker.focus();
  await page.keyboard.press("Shift+ArrowUp");
  await page.keyboard.press("Shift+ArrowUp");
  await expect(page.locator('#controls-table tbody tr[data-id="D"]')).not.toHaveText(before!);
  // Moved north on the map: Y grew, X stayed.
  const cells = (await tableRows(page, "controls")).find((r) => r.id === "D")!;
  expect(Number(cells.X)).toBeCloseTo(63.2, 2);
  expect(Number(cells.Y)).toBeGreaterThan(1);
  expect(await targetRows(page)).not.toEqual(targetsBefore);
  await page.keyboard.press("Control+z");
  await page.keyboard.press("Control+z");
  await expect(page.locator('#controls-table tbody tr[data-id="D"]')).toHaveText(before!);
  expect(await targetRows(page)).toEqual(targetsBefore);
});

test("edits are autosaved: a reload reopens them, Reset to sample (undoable) puts the sample back", async ({
  page,
}) => {
  const sample = await targetRows(page);
  await page.locator("#model").selectOption("ling1978");
  await drag(page, page.getByRole("button", { name: "control D on the map" }), 0, -30);
  await expect.poll(() => targetRows(page)).not.toEqual(sample);
  await settled(page);
  const edited = await targetRows(page);
  await page.reload();
  await expect(page.locator("#notice")).toContainText("Reopened your autosaved project");
  await expect(page.locator("#model")).toHaveValue("ling1978");
  await expect.poll(() => targetRows(page)).toEqual(edited);
  // It asks first: Cancel (or Esc) keeps the project, OK puts the sample back.
  await page.locator("#reset").click();
  await expect(page.locator("#reset-confirm")).toContainText("This replaces your project (5 controls, 5 targets)");
  await page.locator("#reset-confirm-cancel").click();
  await expect(page.locator("#reset-confirm")).toHaveCount(0);
  await expect(page.locator("#model")).toHaveValue("ling1978");
  await page.locator("#reset").click();
  await page.locator("#reset-confirm-ok").click();
  await expect(page.locator("#model")).toHaveValue("flightpath");
  await expect.poll(() => targetRows(page)).toEqual(sample);
  await page.keyboard.press("Control+z");
  await expect.poll(() => targetRows(page)).toEqual(edited);
});

test("a corrupt autosave is reported and the sample opens", async ({ page }) => {
  await page.evaluate(() =>
    localStorage.setItem("unbend:project:Ling 1978, Alaska", '{"version":1,"project":{"model":"flightpath"}}'),
  );
  await page.reload();
  await expect(page.locator("#notice")).toContainText("could not be used");
  await expect(page.locator("#targets-table tbody tr")).toHaveCount(5);
  await expect(page.locator("#model")).toHaveValue("flightpath");
});

test("the enable box keeps the keyboard focus across the refit, and Space toggles it back", async ({ page }) => {
  const box = page.getByLabel("use control B in the fit");
  await box.focus();
  await page.keyboard.press("Space");
  await expect(box).not.toBeChecked();
  await expect(box).toBeFocused();
  // The full fit's answer rebuilds the rows once more; a Space (keydown, keyup) split across
  // that rebuild would land on two different boxes, so wait for it, as a person would see it.
  await settled(page);
  await expect(box).toBeFocused();
  await page.keyboard.press("Space");
  await expect(box).toBeChecked();
});

test("the comparison panel lines up every model on the controls, as the paper's Table 2", async ({ page }) => {
  await page.goto("/");
  const rows = page.locator("#comparison-table tbody tr");
  await expect(rows).toHaveCount(11);
  // Collinear controls: tps refuses, and says so instead of showing numbers.
  await expect(page.locator('#comparison-table tr[data-model="tps"] td').nth(2)).toHaveText("refused");
  await expect(page.locator('#comparison-table tr[data-model="tps"] td').nth(3)).toContainText("singular");
  // ling1978 on the measured test points: RMS / max in km; the paper's column (6) misses by 0.50 units = 0.79 km at most.
  const ling = await page.locator('#comparison-table tr[data-model="ling1978"] td').nth(2).textContent();
  const [, max] = ling!.split(" / ").map(Number);
  expect(Math.abs(max! - 0.79)).toBeLessThan(0.03);
  // Disabling a control refits the comparison too.
  const before = await page.locator('#comparison-table tr[data-model="flightpath"]').textContent();
  await page.getByLabel("use control C in the fit").uncheck();
  await expect(page.locator('#comparison-table tr[data-model="flightpath"]')).not.toHaveText(before!);
});

test("hovering shows the pointer's coordinates in each pane's own frame", async ({ page }) => {
  // Over control C: on the strip S 30.6, t 0; on the map X 41.7, Y 0.4 (Table 1), to a few pixels.
  const cases = [
    ["strip", "control C on the strip", /S (-?\d+\.\d{3}), t (-?\d+\.\d{3})$/, 30.6, 0],
    ["map", "control C on the map", /^X (-?\d+\.\d{3}), Y (-?\d+\.\d{3})/, 41.7, 0.4],
  ] as const;
  for (const [pane, name, pattern, x, y] of cases) {
    const box = (await page.getByRole("button", { name }).boundingBox())!;
    await page.mouse.move(box.x + box.width / 2 + 12, box.y + box.height / 2 + 12);
    await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
    const readout = page.locator(`#${pane}-pane .unbend-readout`);
    await expect(readout).toHaveText(pattern);
    const [, rx, ry] = pattern.exec((await readout.textContent())!)!.map(Number);
    expect(Math.abs(rx! - x)).toBeLessThan(1);
    expect(Math.abs(ry! - y)).toBeLessThan(1);
  }
});
