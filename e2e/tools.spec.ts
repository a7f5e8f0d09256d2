import { execFileSync } from "node:child_process";
import { mkdtempSync, readFileSync, writeFileSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import type { Page } from "@playwright/test";
import { cellStarting, clickPane, expect, rows, settled, status, tableRows, test } from "./fixtures";

/** The project in the page (read-only), through the history the app exposes for tests. */
interface PageProject {
  controls: { id: string; strip: [number, number]; map: [number, number]; enabled: boolean }[];
  targets: { id: string; strip: [number, number] }[];
  strip: { line: { p0: [number, number]; p1: [number, number]; mirrored: boolean } };
  k?: number;
  crabDegrees?: number;
}
const project = (page: Page) =>
  page.evaluate(() => (window as unknown as { unbend: { history: { current: PageProject } } }).unbend.history.current);

/** Click a pane at a fraction of its width and height. */

test.beforeEach(async ({ page }) => {
  await page.goto("/");
  await expect(rows(page, "targets")).toHaveCount(5);
  await settled(page);
});

test("a control pair by clicking the strip then the map: the map end is predicted first", async ({ page }) => {
  await page.keyboard.press("p");
  await expect(page.locator("#tool-pair")).toHaveAttribute("aria-pressed", "true");
  await expect(page.locator("#strip-pane")).toHaveClass(/unbend-tool-pair/);
  await clickPane(page, "strip", 0.55, 0.3);
  await expect(page.locator("#map-pane .unbend-predicted")).toHaveCount(1);
  await expect(page.locator("#tool-status")).toContainText("predicts");
  await clickPane(page, "map", 0.5, 0.45);
  await expect(rows(page, "controls")).toHaveCount(6);
  await expect(page.locator("#map-pane .unbend-predicted")).toHaveCount(0);
  const added = (await project(page)).controls.at(-1)!;
  expect(added.id).toBe("C1");
  await expect(page.getByRole("button", { name: "control C1 on the map" })).toBeVisible();
  await page.keyboard.press("Control+z");
  await expect(rows(page, "controls")).toHaveCount(5);
});

test("a click on a control's marker with a point-placing tool places a point there; Select still drags it", async ({
  page,
}) => {
  const before = (await project(page)).targets.length;
  const marker = page.locator("#strip-pane .unbend-control").first();
  const box = (await marker.boundingBox())!;
  await page.keyboard.press("t");
  await page.mouse.click(box.x + box.width / 2, box.y + box.height / 2);
  await expect.poll(async () => (await project(page)).targets.length).toBe(before + 1);
  await page.keyboard.press("Escape");
  await page.keyboard.press("p");
  await page.mouse.click(box.x + box.width / 2, box.y + box.height / 2);
  await expect(page.locator("#map-pane .unbend-predicted")).toHaveCount(1);
  await page.keyboard.press("Escape");
  await page.keyboard.press("Escape");
  await expect(page.locator("#tool-select")).toHaveAttribute("aria-pressed", "true");
  await expect(marker).toHaveCSS("pointer-events", /auto|visiblepainted/i);
});

test("a control pair from the map first; Enter puts the strip end where the fit predicts it", async ({ page }) => {
  await page.locator("#tool-pair").click();
  await clickPane(page, "map", 0.4, 0.4);
  await expect(page.locator("#strip-pane .unbend-predicted")).toHaveCount(1);
  await page.keyboard.press("Enter");
  await expect(rows(page, "controls")).toHaveCount(6);
  // The strip end went exactly where the fit maps the map end back: its residual is ~0.
  const cells = (await tableRows(page, "controls")).at(-1)!;
  expect(Math.abs(Number(cellStarting(cells, "residual (")))).toBeLessThan(0.05);
});

test("Esc drops a half-placed pair, then leaves the tool", async ({ page }) => {
  await page.keyboard.press("p");
  await clickPane(page, "strip", 0.5, 0.3);
  await expect(page.locator("#strip-pane .unbend-pending")).toHaveCount(1);
  await page.keyboard.press("Escape");
  await expect(page.locator("#strip-pane .unbend-pending")).toHaveCount(0);
  await expect(page.locator("#tool-pair")).toHaveAttribute("aria-pressed", "true");
  await page.keyboard.press("Escape");
  await expect(page.locator("#tool-select")).toHaveAttribute("aria-pressed", "true");
  await expect(rows(page, "controls")).toHaveCount(5);
});

test("another tool chosen with a half-placed pair says the pair was dropped", async ({ page }) => {
  await page.keyboard.press("p");
  await clickPane(page, "strip", 0.5, 0.3);
  await expect(page.locator("#strip-pane .unbend-pending")).toHaveCount(1);
  await page.keyboard.press("t");
  await expect(page.locator("#strip-pane .unbend-pending")).toHaveCount(0);
  await expect(status(page)).toHaveText(
    "The half-placed control pair was dropped. Click the strip to add a target; it is projected onto the map at once.",
  );
  // Nothing half-done: the hint alone.
  await page.keyboard.press("v");
  await expect(status(page)).toHaveText(/^Drag a control to move it/);
  await expect(rows(page, "controls")).toHaveCount(5);
});

test("a target added on the strip is projected at once, where the command line puts it", async ({ page }) => {
  await page.keyboard.press("t");
  await clickPane(page, "strip", 0.35, 0.25);
  await expect(rows(page, "targets")).toHaveCount(6);
  const target = (await project(page)).targets.at(-1)!;
  expect(target.id).toBe("T1");
  const cells = (await tableRows(page, "targets")).at(-1)!;
  const X = Number(cells.X),
    Y = Number(cells.Y);
  // The same inputs through the command line: Table 1's controls and the target's S, t
  // (the Ling sample's strip pixels are col = S, row = -t).
  const dir = mkdtempSync(join(tmpdir(), "unbend-e2e-"));
  const table1 = readFileSync("public/samples/ling1978-table1.csv", "utf8")
    .split("\n")
    .filter((l) => l.startsWith("control,"));
  writeFileSync(
    join(dir, "controls.csv"),
    ["role,id,S,t,X,Y", ...table1.map((l) => l.split(",").slice(0, 6).join(","))].join("\n"),
  );
  writeFileSync(join(dir, "points.csv"), `id,S,t\nT1,${target.strip[0]},${0 - target.strip[1]}\n`);
  const out = execFileSync(
    "npm",
    [
      "run",
      "--silent",
      "unbend",
      "--",
      "transform",
      "--controls",
      join(dir, "controls.csv"),
      "--points",
      join(dir, "points.csv"),
    ],
    { encoding: "utf8" },
  );
  const [header, line] = out.trim().split("\n");
  const f = line!.split(","),
    h = header!.split(",");
  expect(Math.abs(Number(f[h.indexOf("X")]) - X)).toBeLessThan(6e-4);
  expect(Math.abs(Number(f[h.indexOf("Y")]) - Y)).toBeLessThan(6e-4);
  // Label and time are the target's own, kept as typed.
  await page.getByLabel("label of target T1").fill("ship <b>1</b>");
  await page.getByLabel("label of target T1").press("Enter");
  await expect
    .poll(async () => ((await project(page)).targets.at(-1) as { label?: string }).label)
    .toBe("ship <b>1</b>");
  await expect(page.locator("#targets-table b")).toHaveCount(0);
});

test("drawing the flight line lays a new S, t frame; undo puts the old one back", async ({ page }) => {
  const before = await rows(page, "controls").first().locator("td").allTextContents();
  await page.keyboard.press("l");
  await clickPane(page, "strip", 0.1, 0.75);
  await clickPane(page, "strip", 0.9, 0.7);
  await expect(page.locator("#tool-select")).toHaveAttribute("aria-pressed", "true");
  const line = (await project(page)).strip.line;
  expect(line.p0).not.toEqual([0, 0]);
  await expect.poll(async () => (await tableRows(page, "controls"))[0]!.t).not.toBe(before[4]);
  await page.keyboard.press("Control+z");
  await expect.poll(async () => await rows(page, "controls").first().locator("td").allTextContents()).toEqual(before);
});

test("mirrored film flips t; a bad pixel size is refused with a message", async ({ page }) => {
  const t = async () => Number((await tableRows(page, "targets"))[0]!.t);
  expect(await t()).toBeCloseTo(7.8, 3);
  await page.getByLabel("mirrored film (t flips sign)").check();
  await expect.poll(t).toBeCloseTo(-7.8, 3);
  await page.locator("#pixel-across").fill("-2");
  await page.locator("#pixel-across").press("Enter");
  await expect(page.locator("#strip-setup-problem")).toContainText("positive number");
  expect((await project(page)).strip.line).toMatchObject({ mirrored: true, pixelAcross: 1 });
});

test("a film read mirrored is named in the diagnostics, with what to switch; switched back, the warning goes", async ({
  page,
}) => {
  // The Chukchi strip: controls on both sides of the line, which show the side the film reads.
  await page.goto("/?sample=chukchi");
  await expect(rows(page, "controls")).not.toHaveCount(0);
  const warning = page.locator("#diagnostics li.unbend-warning", { hasText: "the film looks mirrored" });
  await settled(page);
  await expect(page.locator("#fit-status")).toContainText("flightpath");
  await expect(warning).toHaveCount(0);
  await page.getByLabel("mirrored film (t flips sign)").check();
  await settled(page);
  await expect(warning).toContainText("times better with their t reversed");
  await expect(warning.locator(".unbend-advice")).toContainText('switch "mirrored film" under the strip');
  await page.getByLabel("mirrored film (t flips sign)").uncheck();
  await settled(page);
  await expect(warning).toHaveCount(0);
});

test("pixel sizes in another unit than the map's are named from the fit's k, with the sizes in the map's unit", async ({
  page,
}) => {
  await page.goto("/?sample=chukchi");
  await expect(rows(page, "controls")).not.toHaveCount(0);
  await settled(page);
  const check = page.locator("#pixel-unit-check");
  await expect(check).toHaveText("");
  // 50 per pixel, in metres out of habit, on a map in km: the fit's k comes out near 1/1000.
  for (const id of ["#pixel-along", "#pixel-across"]) {
    await page.locator(id).fill("50");
    await page.locator(id).press("Enter");
  }
  await settled(page);
  await expect(check).toContainText("pixel sizes in km make it near 1");
  await expect(check).toContainText(/In km they would be about 0\.0(49\d?|5|50\d?) along/);
  await page.keyboard.press("Control+z");
  await page.keyboard.press("Control+z");
  await settled(page);
  await expect(check).toHaveText("");
});

test("measuring a segment on both panes fixes k, and the fit uses it", async ({ page }) => {
  await page.keyboard.press("k");
  await clickPane(page, "strip", 0.5, 0.3);
  await clickPane(page, "strip", 0.5, 0.6);
  await clickPane(page, "map", 0.3, 0.2);
  await clickPane(page, "map", 0.3, 0.35);
  await expect(page.locator("#measured-k")).toContainText("measured k =");
  const k = (await project(page)).k!;
  expect(k).toBeGreaterThan(0);
  // k with no uncertainty, to four figures.
  await expect(page.locator("#fit-status")).toContainText(`k as given: ${Number(k.toPrecision(4))}`);
  await page.locator("#clear-k").click();
  expect((await project(page)).k).toBeUndefined();
});

test("a crab from the flight's log: the fit holds it; a bad one is refused in place; Ctrl+Z, in the field or out, gives it back", async ({
  page,
}) => {
  const crab = page.locator("#crab-given"),
    problem = page.locator("#strip-setup-problem"),
    sense = page.locator("#crab-sense");
  await expect(crab).toHaveValue("");
  await expect(sense).toHaveText(
    "° (empty: estimated; + when the track runs left of the heading: a log's drift 4° to starboard is -4)",
  );
  await expect(page.locator("#fit-status")).not.toContainText("crab as given");
  for (const [typed, said] of [
    ["45", "The crab 45° is beyond ±30°: a crab that large needs a wind over half the airspeed; nothing changed."],
    ["2,5", "The crab must be a number of degrees (with a decimal point: 4.5, not 4,5), not '2,5'; nothing changed."],
  ]) {
    await crab.fill(typed!);
    await crab.press("Enter");
    await expect(problem).toHaveText(said!);
    expect((await project(page)).crabDegrees).toBeUndefined();
  }
  // A typographic minus and a degree sign are taken.
  await crab.fill("\u22122.5°");
  await crab.press("Enter");
  await settled(page);
  await expect(problem).toHaveText("");
  expect((await project(page)).crabDegrees).toBe(-2.5);
  await expect(crab).toHaveValue("-2.5");
  await expect(sense).toHaveText(
    "° (empty: estimated; + when the track runs left of the heading: a log's drift 4° to starboard is -4)",
  );
  await expect(page.locator("#fit-status")).toContainText("crab as given: -2.50°");
  // Every control of the Ling sample lies on the line: the diagnostics say the crab is held, unchecked.
  await expect(page.locator("#diagnostics")).toContainText(
    "Using k = 1 and the crab as given, -2.5°, which these controls cannot check",
  );
  await crab.fill("3");
  await crab.press("Enter");
  await settled(page);
  expect((await project(page)).crabDegrees).toBe(3);
  // Ctrl+Z with the focus still in the field undoes the edit, not the field's text.
  await page.keyboard.press("Control+z");
  await settled(page);
  expect((await project(page)).crabDegrees).toBe(-2.5);
  await expect(crab).toHaveValue("-2.5");
  // A model without a crab says it does not use it.
  await page.locator("#model").selectOption("ling1978");
  await settled(page);
  await expect(page.locator("#crab-unused")).toHaveText(
    "Ling1978 has no crab angle: the crab given (-2.5°) is not used; only flightpath takes one.",
  );
  await page.locator("#model").selectOption("flightpath");
  await crab.press("Tab");
  await page.keyboard.press("Control+z");
  await page.keyboard.press("Control+z");
  await page.keyboard.press("Control+z");
  await settled(page);
  expect((await project(page)).crabDegrees).toBeUndefined();
  await expect(crab).toHaveValue("");
  await expect(page.locator("#fit-status")).not.toContainText("crab as given");
});

test("selecting a control and pressing Delete removes it; Ctrl+Z brings it back", async ({ page }) => {
  await page.getByRole("button", { name: "control B on the strip" }).click();
  await expect(page.getByRole("button", { name: "control B on the map" })).toHaveClass(/unbend-selected/);
  await page.keyboard.press("Delete");
  await expect(rows(page, "controls")).toHaveCount(4);
  await expect(page.getByRole("button", { name: "control B on the map" })).toHaveCount(0);
  await page.keyboard.press("Control+z");
  await expect(rows(page, "controls")).toHaveCount(5);
});

test("F2 renames a control; a name in use is refused in place", async ({ page }) => {
  const row = page.locator('#controls-table tbody tr[data-id="B"]');
  await row.focus();
  await page.keyboard.press("F2");
  const input = page.getByLabel("new name for control B");
  await input.fill("A");
  await input.press("Enter");
  await expect(page.locator("#controls-table [role=alert]")).toContainText("already a control called A");
  await input.fill("Barrow");
  await input.press("Enter");
  await expect(page.getByRole("button", { name: "control Barrow on the map" })).toBeVisible();
  await page.keyboard.press("Control+z");
  await expect(page.getByRole("button", { name: "control B on the map" })).toBeVisible();
});

test("? lists the shortcuts; tool keys switch tools and cursors", async ({ page }) => {
  await page.keyboard.press("?");
  await expect(page.locator("#shortcuts")).toBeVisible();
  await expect(page.locator("#shortcuts")).toContainText("Delete / Backspace");
  await page.keyboard.press("Escape");
  await expect(page.locator("#shortcuts")).toBeHidden();
  for (const [key, tool] of [
    ["l", "line"],
    ["t", "target"],
    ["k", "measure"],
    ["v", "select"],
  ] as const) {
    await page.keyboard.press(key);
    await expect(page.locator(`#tool-${tool}`)).toHaveAttribute("aria-pressed", "true");
    await expect(page.locator("#map-pane")).toHaveClass(new RegExp(`unbend-tool-${tool}`));
  }
  const cursor = await page.locator("#strip-pane").evaluate((e) => getComputedStyle(e).cursor);
  await page.keyboard.press("t");
  expect(await page.locator("#strip-pane").evaluate((e) => getComputedStyle(e).cursor)).toBe("crosshair");
  expect(cursor).not.toBe("crosshair");
});

test("the checking layers come and go: residual vectors, normals", async ({ page }) => {
  await expect(page.locator("#map-pane .unbend-residual-scale")).toHaveCount(1);
  await page.getByLabel("residual vectors").uncheck();
  await expect(page.locator("#map-pane .unbend-residual-scale")).toHaveCount(0);
  await page.getByLabel("flight path and control line").uncheck();
  await expect(page.locator("#map-pane path.unbend-path")).toHaveCount(0);
  await page.getByLabel("flight path and control line").check();
  await expect(page.locator("#map-pane path.unbend-path")).toHaveCount(1);
  await page.getByLabel("envelope of circles").check();
  await expect(page.locator("#map-pane .unbend-tangency-label")).toHaveCount(5);
});

test("the Synthetic Chukchi sample opens with its controls, floes and their errors against the truth", async ({
  page,
}) => {
  await page.goto("/?sample=chukchi");
  await expect(rows(page, "controls")).toHaveCount(9);
  await expect(rows(page, "targets")).toHaveCount(36);
  // Every floe has a truth, so an error in km; the default model keeps them well under 1 km.
  const errors = await rows(page, "targets").evaluateAll((rs) =>
    rs.map((r) => Number(r.querySelectorAll("td")[13]!.textContent)),
  );
  expect(errors.every((e) => Number.isFinite(e))).toBe(true);
  const rms = Math.sqrt(errors.reduce((s, e) => s + e * e, 0) / errors.length);
  expect(rms).toBeLessThan(0.5);
  await page.goto("/?sample=ling1978");
  await expect(rows(page, "targets")).toHaveCount(5);
});

test("the end controls' leave-one-out is marked an extrapolation, and the mark moves with the ends", async ({
  page,
}) => {
  await page.goto("/?sample=chukchi");
  await expect(rows(page, "controls")).toHaveCount(9);
  await settled(page);
  const marked = () =>
    page.locator("#controls-table td.unbend-loo-end").evaluateAll((cs) => cs.map((c) => c.closest("tr")!.dataset.id));
  // The sample's first and last controls along track, C1 and C9 (S 7.5 and 113), one cell each on a map in km.
  await expect.poll(marked).toEqual(["C1", "C9"]);
  await expect(page.locator("#controls-table tr[data-id=C1] td.unbend-loo-end")).toHaveAttribute(
    "title",
    /an end control: left out, the path is extrapolated/,
  );
  await expect(page.locator("#controls-table tr[data-id=C5] td[title]")).toHaveCount(0);
  // Disable C1: C2 is the first control now.
  await page.locator("#controls-table tr[data-id=C1] input[type=checkbox]").uncheck();
  await expect.poll(marked).toEqual(["C2", "C9"]);
});

test("Enter on a focused button is the button's, even with a prediction waiting on the panes", async ({ page }) => {
  await page.locator("#tool-pair").click();
  await clickPane(page, "map", 0.4, 0.4);
  await expect(page.locator("#strip-pane .unbend-predicted")).toHaveCount(1);
  await page.locator("#help").focus();
  await page.keyboard.press("Enter");
  await expect(page.getByRole("dialog")).toBeVisible();
  await expect(rows(page, "controls")).toHaveCount(5);
  await page.keyboard.press("Escape");
  // Back on the pane, Enter accepts it.
  await page.locator("#map-pane").focus();
  await page.keyboard.press("Enter");
  await expect(rows(page, "controls")).toHaveCount(6);
});
