/** The two-pass sample in the app: every strip's floes through its own fit, drift arrows, the tracks table against the truth, the export equal to `unbend tracks`. */
import { execFileSync } from "node:child_process";
import { mkdtempSync, readFileSync, writeFileSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import type { Page } from "@playwright/test";
import { parseCsv } from "../src/io";
import { chooseStrip, floeSightings, remove, stripById, type Project } from "../src/state";
import { readTwoPassSample } from "../src/ui/two-pass-sample";
import { expect, settled, test } from "./fixtures";

const truthText = readFileSync("public/samples/chukchi-two-pass/truth.json", "utf8");
const truth = JSON.parse(truthText) as {
  legs: { floe: string; dXKm: number; dYKm: number; speedKmPerDay: number }[];
  strips: { id: string; sightings: { floe: string; X: number; Y: number; time: string }[] }[];
};

async function openTwoPass(page: Page): Promise<void> {
  await page.goto("/?sample=chukchi-two-pass");
  await expect(page.locator("#targets-table tbody tr").first()).toBeVisible();
  await settled(page);
}

async function download(page: Page, button: string): Promise<string> {
  if (!(await page.locator("#data-menu").evaluate((d) => (d as HTMLDetailsElement).open)))
    await page.locator("#data-menu summary").click();
  const [d] = await Promise.all([page.waitForEvent("download"), page.locator(button).click()]);
  return readFileSync((await d.path())!, "utf8");
}

test("the two-pass sample: an arrow per leg, the tracks table's errors against truth.json", async ({ page }) => {
  await openTwoPass(page);
  // truth.json's 33 legs: a head per leg on the map, a row per leg in the table.
  await expect(page.locator("#map-pane .unbend-drift-head")).toHaveCount(truth.legs.length);
  const rows = page.locator("#tracks-table tbody tr");
  await expect(rows).toHaveCount(truth.legs.length);
  const heads = await page.locator("#tracks-table thead th").allTextContents();
  const col = (name: string) => heads.indexOf(name);
  expect(col("error vs truth (km)")).toBeGreaterThan(0);
  const cells = await rows.evaluateAll((trs) =>
    trs.map((tr) => [...tr.querySelectorAll("td, th")].map((c) => c.textContent ?? "")),
  );
  const errors: number[] = [];
  for (const r of cells) {
    const want = truth.legs.find((l) => l.floe === r[col("floe")])!;
    expect(r[col("from strip")]).toBe("A");
    expect(r[col("to strip")]).toBe("B");
    const error = Number(r[col("error vs truth (km)")]);
    // The error is the leg's displacement against the true one (table rounding: 1 m per coordinate).
    const dX = Number(r[col("dX (km)")]) - want.dXKm,
      dY = Number(r[col("dY (km)")]) - want.dYKm;
    expect(Math.abs(error - Math.hypot(dX, dY))).toBeLessThan(0.003);
    errors.push(error);
  }
  // docs/two-pass.md: legs 0.28 km RMS, 0.78 km at most, on this sample (0.40 and 1.06 before every control informed the path).
  const rms = Math.sqrt(errors.reduce((a, e) => a + e * e, 0) / errors.length);
  expect(rms).toBeGreaterThan(0.2);
  expect(rms).toBeLessThan(0.35);
  expect(Math.max(...errors)).toBeLessThan(1);
});

test("the Data menu's Tracks (CSV) is what `unbend tracks` makes of the Data menu's project file", async ({ page }) => {
  await openTwoPass(page);
  await expect(page.locator("#tracks-table tbody tr")).toHaveCount(truth.legs.length);
  const csv = await download(page, "#export-tracks-csv");
  const project = await download(page, "#export-project");
  const dir = mkdtempSync(join(tmpdir(), "unbend-two-pass-"));
  writeFileSync(join(dir, "project.json"), project);
  const out = execFileSync(
    "npm",
    ["run", "--silent", "unbend", "--", "tracks", "--project", join(dir, "project.json")],
    { encoding: "utf8", stdio: ["ignore", "pipe", "pipe"] },
  );
  expect(csv.split("\n").length).toBe(truth.legs.length + 2);
  // Field by field: text equal, numbers to 1e-9 (Chromium's and Node's V8 differ in the last bits
  // of the fits, about 1e-15 relative: docs/tracks.md).
  const fields = (text: string) => text.split("\n").map((l) => l.split(","));
  const got = fields(csv),
    want = fields(out);
  expect(got.map((r) => r.length)).toEqual(want.map((r) => r.length));
  got.forEach((row, i) =>
    row.forEach((f, j) => {
      const w = want[i]![j]!;
      if (f === w) return;
      expect(Number.isFinite(Number(f)) && f !== "", `row ${i} field ${j}: ${f} vs ${w}`).toBe(true);
      expect(Math.abs(Number(f) - Number(w)), `row ${i} field ${j}: ${f} vs ${w}`).toBeLessThan(1e-9);
    }),
  );
});

/** The page's app, as far as the prediction test uses it. */
type PredictingApp = {
  unbend: {
    history: { current: Project };
    tracks: { predict(pick: object, on: object): { X: number; Y: number } | undefined };
  };
};

test("Enter on a floe's prediction adds its sighting on the other strip, one undoable step, said", async ({ page }) => {
  await openTwoPass(page);
  const legs = page.locator("#tracks-table tbody tr");
  const choose = (strip: string) =>
    page.locator(`#strips-panel button[data-strip="${strip}"][data-action="choose"]`).click();
  // F5's sighting on strip B deleted: F5 is seen on strip A only.
  await choose("B");
  await page.locator('#targets-table tbody tr[data-id="F5"]').focus();
  await page.keyboard.press("Delete");
  await choose("A");
  await expect(legs).toHaveCount(truth.legs.length - 1);
  // Picked on strip A where the tracks place it (the same sightings as the page's), predicted for the time strip B crossed it.
  const { project } = readTwoPassSample(readFileSync("public/samples/chukchi-two-pass/sample.json", "utf8"), truthText);
  const onB = chooseStrip("B")(project);
  const without = chooseStrip("A")(remove([], ["F5"])(onB));
  const seenA = floeSightings(without).sightings.find((s) => s.strip === "A" && s.floe === "F5")!;
  const trueB = truth.strips[1]!.sightings.find((s) => s.floe === "F5")!;
  const pick = { floe: "F5", strip: "A", time: seenA.time, X: seenA.X, Y: seenA.Y };
  const predicted = await page.evaluate(
    ({ pick, time }) => (window as unknown as PredictingApp).unbend.tracks.predict(pick, { strip: "B", time }),
    { pick, time: trueB.time },
  );
  await expect(page.locator("#map-pane .unbend-predicted")).toHaveCount(1);
  // Enter on the page (not on the strips list's button, whose Enter it would be).
  await page.evaluate(() => (document.activeElement as HTMLElement | null)?.blur());
  await page.keyboard.press("Enter");
  const status = page.locator("#tool-status");
  await expect(status).toContainText(
    "Added target T1 on strip Pass B, 17 April 2024: floe F5 where its prediction is (col ",
  );
  await expect(page.locator("#map-pane .unbend-predicted")).toHaveCount(0);
  await expect(legs).toHaveCount(truth.legs.length);
  await expect(page.locator('#strips-panel button[aria-current="true"]')).toHaveAttribute("data-strip", "A");
  const after = (await page.evaluate(() =>
    JSON.parse(JSON.stringify((window as unknown as PredictingApp).unbend.history.current)),
  )) as Project;
  const added = stripById(after, "B")!.targets.find((t) => t.floe === "F5")!;
  expect(added.id).toBe("T1");
  // Through strip B's fit it is where the ring was (the inverse). Against where F5 truly was on B:
  // 3.2 km off, measured (F5, by the fast-ice edge, drifts 5.1 km, slower than the floes whose
  // drift predicts it), nearer all the same than its place on strip A is.
  const back = floeSightings(after).sightings.find((s) => s.strip === "B" && s.floe === "F5")!;
  expect(Math.hypot(back.X - predicted!.X, back.Y - predicted!.Y)).toBeLessThan(1e-6);
  const leg = truth.legs.find((l) => l.floe === "F5")!;
  expect(Math.hypot(back.X - trueB.X, back.Y - trueB.Y)).toBeLessThan(Math.hypot(leg.dXKm, leg.dYKm));
  // One step: Ctrl+Z takes it back, and says so.
  await page.keyboard.press("Control+z");
  await expect(status).toHaveText("Undid: added target T1 (floe F5) on strip Pass B, 17 April 2024.");
  await expect(legs).toHaveCount(truth.legs.length - 1);
  const undone = (await page.evaluate(() =>
    JSON.parse(JSON.stringify((window as unknown as PredictingApp).unbend.history.current)),
  )) as Project;
  expect(stripById(undone, "B")!.targets.some((t) => t.floe === "F5")).toBe(false);
});

test("the targets CSV carries the floe ids; read back in place of the targets, every floe and leg is kept", async ({
  page,
}) => {
  await openTwoPass(page);
  const legs = page.locator("#tracks-table tbody tr");
  await expect(legs).toHaveCount(truth.legs.length);
  const current = () =>
    page.evaluate(() =>
      JSON.parse(JSON.stringify((window as unknown as PredictingApp).unbend.history.current)),
    ) as Promise<Project>;
  const before = (await current()).targets;
  const text = await download(page, "#export-csv");
  const table = parseCsv(text, "targets.csv");
  expect(table.header.slice(0, 3)).toEqual(["id", "label", "floe"]);
  expect(table.rows.map((r) => r.fields[2])).toEqual(before.map((t) => t.floe ?? ""));
  await page.locator("#import-targets").setInputFiles({
    name: "targets.csv",
    mimeType: "text/csv",
    buffer: Buffer.from(text, "utf8"),
  });
  await expect(page.locator("#tool-status")).toContainText("targets.csv");
  await expect(legs).toHaveCount(truth.legs.length);
  expect((await current()).targets).toEqual(before);
});

test("a floe id typed in the targets table: refused where the strip has it; given, it is predicted on the strip that lacks it, and Enter adds it there", async ({
  page,
}) => {
  await openTwoPass(page);
  const legs = page.locator("#tracks-table tbody tr");
  const status = page.locator("#tool-status");
  const field = (id: string) => page.getByRole("textbox", { name: `floe of target ${id}`, exact: true });
  const type = async (id: string, floe: string) => {
    await field(id).fill(floe);
    await field(id).press("Enter");
  };
  await expect(field("F2")).toHaveValue("F2");
  // One floe, one point on a strip: refused, said, and the field shows the floe the target has.
  await type("F2", "F1");
  await expect(status).toContainText("Target F2 keeps its floe id: floe F1 is target F1 on this strip already");
  await expect(field("F2")).toHaveValue("F2");
  // F5's sighting on strip B deleted, and its id taken off on strip A: no leg for it.
  await page.locator('#strips-panel button[data-strip="B"][data-action="choose"]').click();
  await page.locator('#targets-table tbody tr[data-id="F5"]').focus();
  await page.keyboard.press("Delete");
  await page.locator('#strips-panel button[data-strip="A"][data-action="choose"]').click();
  await type("F5", "");
  await expect(legs).toHaveCount(truth.legs.length - 1);
  await expect(page.locator("#map-pane .unbend-predicted")).toHaveCount(0);
  // Given again on strip A: predicted on strip B, the one strip without it, from the drift of the floes near it.
  await type("F5", "F5");
  await expect(page.locator("#map-pane .unbend-predicted")).toHaveCount(1);
  await expect(status).toContainText("Floe F5 on strip B: the dashed ring");
  await page.evaluate(() => (document.activeElement as HTMLElement | null)?.blur());
  await page.keyboard.press("Enter");
  await expect(status).toContainText("floe F5 where its prediction is");
  await expect(legs).toHaveCount(truth.legs.length);
  // Nearer where F5 truly was on strip B than its drift over the day (e2e above: 3.2 km off, 5.1 km drift).
  const after = (await page.evaluate(() =>
    JSON.parse(JSON.stringify((window as unknown as PredictingApp).unbend.history.current)),
  )) as Project;
  const back = floeSightings(after).sightings.find((s) => s.strip === "B" && s.floe === "F5")!;
  const trueB = truth.strips[1]!.sightings.find((s) => s.floe === "F5")!;
  const leg = truth.legs.find((l) => l.floe === "F5")!;
  expect(Math.hypot(back.X - trueB.X, back.Y - trueB.Y)).toBeLessThan(Math.hypot(leg.dXKm, leg.dYKm));
});

test("a control picked on strip B where strip A has one is offered A's map position, typed once", async ({ page }) => {
  await openTwoPass(page);
  const sample = JSON.parse(readFileSync("public/samples/chukchi-two-pass/sample.json", "utf8")) as {
    strips: { id: string; controls: { id: string; strip: [number, number]; map: [number, number] }[] }[];
  };
  const onA = sample.strips[0]!.controls.find((c) => c.id === "C5")!,
    onB = sample.strips[1]!.controls.find((c) => c.id === "C5")!;
  // Strip B's C5 deleted: the coast point is strip A's control alone.
  await page.locator('#strips-panel button[data-strip="B"][data-action="choose"]').click();
  await page.locator('#controls-table tbody tr[data-id="C5"]').focus();
  await page.keyboard.press("Delete");
  await expect(page.locator("#controls-table tbody tr")).toHaveCount(8);
  await settled(page);
  await page.evaluate(() => (document.activeElement as HTMLElement | null)?.blur());
  await page.keyboard.press("p");
  // The Delete's row focus scrolled the page: the strip pane back in view.
  await page.evaluate(() => window.scrollTo(0, 0));
  // A click a few pixels off where B's C5 was picked (0.1 km a pixel): the fit puts it near A's C5.
  const at = await page.evaluate(
    ([col, row]) => {
      const map = (window as unknown as { unbend: { strip: { map: L.Map } } }).unbend.strip.map;
      map.setView([-row, col], 1, { animate: false });
      const p = map.latLngToContainerPoint([-row, col]),
        box = map.getContainer().getBoundingClientRect();
      return { x: box.left + p.x, y: box.top + p.y };
    },
    [onB.strip[0] + 3, onB.strip[1] - 2] as const,
  );
  await page.mouse.click(at.x, at.y);
  await expect(page.locator("#map-pane .unbend-predicted")).toHaveCount(1);
  await expect(page.locator("#tool-status")).toContainText("the dashed ring is control C5 of strip Pass A");
  await page.keyboard.press("Enter");
  await expect(page.locator("#controls-table tbody tr")).toHaveCount(9);
  const p = (await page.evaluate(() =>
    JSON.parse(JSON.stringify((window as unknown as PredictingApp).unbend.history.current)),
  )) as Project;
  // The new control's map position is A's, to the last digit: the landmark's, not the fit's guess.
  expect(p.controls.at(-1)!.map).toEqual(onA.map);
});

test("a target's time the tracks cannot read: refused at its field, marked; one already held costs that floe's leg alone", async ({
  page,
}) => {
  await openTwoPass(page);
  const legs = page.locator("#tracks-table tbody tr");
  const caption = page.locator("#tracks-table caption");
  const status = page.locator("#tool-status");
  const field = page.getByRole("textbox", { name: "time of target F5", exact: true });
  const current = async () =>
    (await page.evaluate(() =>
      JSON.parse(JSON.stringify((window as unknown as PredictingApp).unbend.history.current)),
    )) as Project;
  await expect(legs).toHaveCount(truth.legs.length);
  await expect(caption).toContainText(`Drift legs: ${truth.legs.length} of ${truth.legs.length} floes`);
  const before = await current();
  const held = before.targets.find((t) => t.id === "F5")!.time!;
  await expect(field).toHaveValue(held);
  for (const [typed, why] of [
    ["2024-04-16 10:23", "'2024-04-16 10:23' has no time zone: add Z for UTC or the offset, e.g. 2024-04-16 10:23Z"],
    ["12 March 1975", "'12 March 1975' is not an ISO 8601 time with a zone, e.g. 2024-03-01T14:05:00Z"],
  ] as const) {
    await field.fill(typed);
    await field.press("Enter");
    // Refused at the field, by the target's id: the typed text kept, marked, the form wanted beside it; nothing changed.
    await expect(status).toContainText(`Target F5 keeps its time ${held}: ${why}`);
    await expect(status).toHaveClass(/unbend-error/);
    await expect(field).toHaveAttribute("aria-invalid", "true");
    await expect(field).toHaveValue(typed);
    await expect(field).toHaveAccessibleDescription("ISO 8601 with a zone, e.g. 2024-04-16T10:23Z");
    await expect(legs).toHaveCount(truth.legs.length);
    expect(await current()).toEqual(before);
  }
  // Esc puts the target's own time back, the mark gone.
  await field.focus();
  await field.press("Escape");
  await expect(field).toHaveValue(held);
  await expect(field).not.toHaveAttribute("aria-invalid");
  await expect(field).toHaveAccessibleDescription("");
  // A time that reads is taken (one undoable step), with a zone the field's form.
  await field.fill("2024-04-16T10:23Z");
  await field.press("Enter");
  await expect.poll(async () => (await current()).targets.find((t) => t.id === "F5")!.time).toBe("2024-04-16T10:23Z");
  await expect(field).not.toHaveAttribute("aria-invalid");
  await expect(legs).toHaveCount(truth.legs.length);
  // A project already holding one (as a file or an older save may): F5's leg goes, the other 32 stay, and it is named.
  await page.evaluate(() =>
    (
      window as unknown as { unbend: { history: { run(l: string, f: (p: Project) => Project): void } } }
    ).unbend.history.run("an old save's time", (p) => ({
      ...p,
      targets: p.targets.map((t) => (t.id === "F5" ? { ...t, time: "2024-04-16 10:23" } : t)),
    })),
  );
  await expect(legs).toHaveCount(truth.legs.length - 1);
  await expect(caption).toContainText(`Drift legs: ${truth.legs.length - 1} of ${truth.legs.length - 1} floes`);
  const heads = await page.locator("#tracks-table thead th").allTextContents();
  const floes = await legs.evaluateAll(
    (trs, col) => trs.map((tr) => tr.querySelectorAll("td, th")[col]?.textContent),
    heads.indexOf("floe"),
  );
  expect(floes).toEqual(truth.legs.map((l) => l.floe).filter((f) => f !== "F5"));
  await expect(status).toContainText(
    "The floes' tracks leave out one sighting, and the legs that need it: target F5 (floe F5) on strip Pass A, 16 April 2024: '2024-04-16 10:23' has no time zone",
  );
  await expect(status).not.toContainText("targets[");
});

test("a floe given its id down at the targets table: the page comes back up to its prediction's ring, on screen with its message", async ({
  page,
}) => {
  await openTwoPass(page);
  const field = (id: string) => page.getByRole("textbox", { name: `floe of target ${id}`, exact: true });
  const type = async (id: string, floe: string) => {
    await field(id).fill(floe);
    await field(id).press("Enter");
  };
  // F5 seen on strip A only, its id taken off there: no leg for it.
  await page.locator('#strips-panel button[data-strip="B"][data-action="choose"]').click();
  await page.locator('#targets-table tbody tr[data-id="F5"]').focus();
  await page.keyboard.press("Delete");
  await page.locator('#strips-panel button[data-strip="A"][data-action="choose"]').click();
  await type("F5", "");
  await expect(page.locator("#tracks-table tbody tr")).toHaveCount(truth.legs.length - 1);
  // Down at the targets table, the map pane above the window.
  await field("F5").scrollIntoViewIfNeeded();
  await page.evaluate(() => window.scrollTo(0, document.documentElement.scrollHeight));
  const onScreen = (selector: string) =>
    page.locator(selector).evaluate((e) => {
      const r = e.getBoundingClientRect();
      return r.bottom > 0 && r.top < window.innerHeight && r.right > 0 && r.left < window.innerWidth;
    });
  expect(await onScreen("#map-pane")).toBe(false);
  await type("F5", "F5");
  await expect(page.locator("#tool-status")).toContainText("Floe F5 on strip B: the dashed ring");
  const ring = "#map-pane .unbend-predicted";
  await expect(page.locator(ring)).toHaveCount(1);
  expect(await onScreen(ring)).toBe(true);
  // Inside the map pane too, not only the window (the map panned to it where it was outside).
  const [inPane, pane] = [await page.locator(ring).boundingBox(), await page.locator("#map-pane").boundingBox()];
  expect(inPane!.y).toBeGreaterThanOrEqual(pane!.y);
  expect(inPane!.y + inPane!.height).toBeLessThanOrEqual(pane!.y + pane!.height);
  expect(inPane!.x).toBeGreaterThanOrEqual(pane!.x);
  expect(inPane!.x + inPane!.width).toBeLessThanOrEqual(pane!.x + pane!.width);
});
