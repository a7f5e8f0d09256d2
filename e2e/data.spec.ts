import { readFileSync } from "node:fs";
import type { Page } from "@playwright/test";
import { parseCsv, readPoints } from "../src/io";
import { readProject, type Project } from "../src/state";
import {
  expect,
  newProject,
  openLing,
  ownCopy,
  refuseStorage,
  rows,
  settled,
  status,
  tableRows,
  test,
} from "./fixtures";

/** The Data menu's exports and imports, and the autosave's notice, in the page. */

const XSS_IMG = "<img src=x onerror=window.__xss=1>";
const XSS_SCRIPT = "<script>window.__xss=1</script>";

/** The project in the page, as plain data. */
const current = (page: Page) =>
  page.evaluate(
    () =>
      JSON.parse(
        JSON.stringify((window as unknown as { unbend: { history: { current: unknown } } }).unbend.history.current),
      ) as Project,
  );

async function openData(page: Page): Promise<void> {
  const menu = page.locator("#data-menu");
  if ((await menu.getAttribute("open")) === null) await menu.locator("summary").click();
}

/** Click an export and read the file it downloads. */
async function exported(page: Page, button: string): Promise<{ name: string; text: string }> {
  await openData(page);
  const [d] = await Promise.all([page.waitForEvent("download"), page.locator(button).click()]);
  return { name: d.suggestedFilename(), text: readFileSync((await d.path())!, "utf8") };
}

/** Give a file to one of the Data menu's file inputs. */
async function importFile(
  page: Page,
  input: string,
  name: string,
  text: string,
  mimeType = "text/plain",
): Promise<void> {
  await openData(page);
  await page.locator(input).setInputFiles({ name, mimeType, buffer: Buffer.from(text, "utf8") });
}

test.beforeEach(({ page }) => openLing(page));

test("targets CSV: the table's numbers to the shown precision, and the error estimate column", async ({ page }) => {
  const { name, text } = await exported(page, "#export-csv");
  expect(name).toMatch(/^[A-Za-z0-9._-]+-targets\.csv$/);
  const csv = parseCsv(text, name);
  const col = (n: string) => csv.header.indexOf(n);
  // The Ling sample's test points have their measured (true) positions: the last two columns.
  expect(csv.header).toEqual([
    "id",
    "label",
    "floe",
    "strip",
    "time",
    "col",
    "row",
    "S",
    "t",
    "X",
    "Y",
    "model",
    "extrapolated",
    "error_km",
    "true_X",
    "true_Y",
  ]);
  const rows = await tableRows(page, "targets");
  expect(csv.rows).toHaveLength(rows.length);
  csv.rows.forEach((r, i) => {
    const cells = rows[i]!;
    expect(r.fields[col("id")]).toBe(cells.id);
    expect(Number(r.fields[col("X")]).toFixed(3)).toBe(cells.X);
    expect(Number(r.fields[col("Y")]).toFixed(3)).toBe(cells.Y);
    expect(Number(r.fields[col("error_km")]).toFixed(2)).toBe(cells["error estimate (km)"]);
    expect(r.fields[col("model")]).toBe("flightpath");
    expect(r.fields[col("strip")]).toBe("Ling 1978, Alaska"); // no image: the project's name
  });
});

test("GeoJSON is not offered on a planar map, saying why and pointing to CSV", async ({ page }) => {
  await openData(page);
  await expect(page.locator("#export-geojson")).toBeDisabled();
  await expect(page.locator("#export-geojson-why")).toBeVisible();
  await expect(page.locator("#export-geojson-why")).toContainText("planar map");
  await expect(page.locator("#export-geojson-why")).toContainText("CSV");
  await page.locator("#export-csv").focus();
  await page.keyboard.press("Escape");
  await expect(page.locator("#data-menu")).not.toHaveAttribute("open");
});

test("controls as CSV: read into a new, empty project, they are the same controls, no column asked for", async ({
  page,
}) => {
  const p = await current(page);
  await settled(page);
  const csv = await exported(page, "#export-controls-csv");
  expect(csv.name).toMatch(/^[A-Za-z0-9._-]+-controls\.csv$/);
  expect(parseCsv(csv.text, csv.name).rows).toHaveLength(p.controls.length);
  await newProject(page, "controls back");
  await expect(rows(page, "controls")).toHaveCount(0);
  await importFile(page, "#import-controls", csv.name, csv.text, "text/csv");
  await expect(status(page)).toContainText(`Added ${p.controls.length} controls from ${csv.name}`);
  await expect(page.locator("#map-columns")).toHaveCount(0);
  expect((await current(page)).controls).toEqual(p.controls);
});

test("controls as .points and the project file read back to the page's controls", async ({ page }) => {
  const p = await current(page);
  const points = await exported(page, "#export-points");
  expect(points.name).toMatch(/-controls\.points$/);
  const lines = points.text.trimEnd().split("\n");
  expect(lines[0]).toBe("mapX,mapY,sourceX,sourceY,enable,dX,dY,residual");
  expect(lines).toHaveLength(1 + p.controls.length);
  expect(readPoints(points.text, points.name).points.map((q) => [q.mapX, q.mapY, q.col, q.row])).toEqual(
    p.controls.map((c) => [c.map[0], c.map[1], c.strip[0], c.strip[1]]),
  );
  const file = await exported(page, "#export-project");
  expect(file.name).toMatch(/^[A-Za-z0-9._-]+\.unbend\.json$/);
  const back = readProject(file.text);
  expect(back.controls).toEqual(p.controls);
  expect(back).toEqual(p);
});

test("a bad project file changes nothing and says file, line and path", async ({ page }) => {
  const before = await current(page);
  const bad = JSON.stringify(
    {
      format: "unbend-project",
      version: 1,
      project: { ...before, map: { kind: "planar", kmPerUnit: "lots", units: "u" } },
    },
    null,
    1,
  );
  await importFile(page, "#import-project", "bad.unbend.json", bad, "application/json");
  await expect(status(page)).toContainText("bad.unbend.json:");
  await expect(status(page)).toContainText("project.map.kmPerUnit");
  await expect(status(page)).toHaveClass(/unbend-error/);
  const line = Number(/bad\.unbend\.json:(\d+):/.exec((await status(page).textContent())!)![1]);
  expect(bad.split("\n")[line - 1]).toContain("kmPerUnit");
  expect(await current(page)).toEqual(before);
  await expect(page.locator("#undo")).toBeDisabled();
});

test("a good project file opens as a project of its own; the project open before stays as it was", async ({ page }) => {
  await ownCopy(page);
  const before = await current(page);
  await page.locator("#model").selectOption("ling1978");
  const edited = { ...before, model: "ling1978" };
  await expect.poll(() => current(page)).toEqual(edited);
  const next = { ...before, name: "other", controls: before.controls.slice(0, 4), model: "ling1978" };
  await importFile(
    page,
    "#import-project",
    "other.unbend.json",
    JSON.stringify({ format: "unbend-project", version: 1, project: next }),
    "application/json",
  );
  await expect(status(page)).toContainText(
    'Opened other.unbend.json (4 controls, 5 targets) as a project of its own, "other"; "Ling 1978, Alaska (copy)" is as you left it, under Projects.',
  );
  await expect(page.locator("#controls-table tbody tr")).toHaveCount(4);
  await expect(page.locator("#project-name")).toHaveValue("other");
  expect(await current(page)).toEqual(next);
  await expect(page.locator("#undo")).toBeDisabled();
  // The copy edited before is in the list, edit and all.
  await page.locator("#projects-button").click();
  const names = page.locator("#projects-table td.unbend-project-name");
  await expect(names).toHaveText(["other (open)", "Ling 1978, Alaska (copy)"]);
  await page
    .locator("#projects-table tbody tr", { hasText: "Ling 1978, Alaska (copy)" })
    .locator("[data-action=open]")
    .click();
  await expect(page.locator("#project-name")).toHaveValue("Ling 1978, Alaska (copy)");
  await page.waitForFunction(() => "unbend" in window);
  expect(await current(page)).toEqual(edited);
});

test("a .points file adds its controls in one step, and Ctrl+Z takes them out", async ({ page }) => {
  const text = "mapX,mapY,sourceX,sourceY,enable,dX,dY,residual\n20,1,15,-0.5,1,0,0,0\n30,0.5,22,0.2,0,0,0,0\n";
  await importFile(page, "#import-controls", "more.points", text);
  await expect(page.locator("#controls-table tbody tr")).toHaveCount(7);
  await expect(status(page)).toContainText("Added 2 controls from more.points (P1, P2)");
  const p = await current(page);
  expect(p.controls.at(-1)).toEqual({ id: "P2", strip: [22, -0.2], map: [30, 0.5], enabled: false });
  await page.locator("h1").click();
  await page.keyboard.press("Control+z");
  await expect(page.locator("#controls-table tbody tr")).toHaveCount(5);
  // A malformed file adds nothing.
  await importFile(page, "#import-controls", "broken.points", "mapX,mapY,sourceX,sourceY\n1,2,3,4\n5,6\n");
  await expect(status(page)).toContainText("broken.points:3:");
  await expect(page.locator("#controls-table tbody tr")).toHaveCount(5);
});

test("a CSV whose columns are not recognised asks for them; Esc cancels, OK reads", async ({ page }) => {
  const text = "pt,u,v,east,north\nQ1,12,-0.4,18,0.9\nQ2,25,0.3,35,0.2\n";
  await importFile(page, "#import-controls", "odd.csv", text, "text/csv");
  const dialog = page.locator("dialog#map-columns");
  await expect(dialog).toBeVisible();
  await expect(dialog).toContainText("no column found for id, col, row");
  await page.keyboard.press("Escape");
  await expect(dialog).toHaveCount(0);
  await expect(status(page)).toContainText("Cancelled");
  await expect(page.locator("#controls-table tbody tr")).toHaveCount(5);
  await expect(page.locator("#undo")).toBeDisabled();

  await importFile(page, "#import-controls", "odd.csv", text, "text/csv");
  await expect(dialog).toBeVisible();
  await expect(page.locator("#map-column-X")).toHaveValue("3"); // guessed: east
  await page.locator("#map-column-id").selectOption({ label: "pt" });
  await page.locator("#map-column-col").selectOption({ label: "u" });
  await page.locator("#map-column-row").selectOption({ label: "v" });
  // Beside each choice, what its column holds on the first row.
  await expect(page.locator("#map-column-X-first")).toHaveText(" first row: 18");
  await expect(page.locator("#map-column-col-first")).toHaveText(" first row: 12");
  await expect(page.locator("#map-column-row-first")).toHaveText(" first row: -0.4");
  await page.locator("#map-columns-ok").click();
  await expect(dialog).toHaveCount(0);
  await expect(page.locator("#controls-table tbody tr")).toHaveCount(7);
  const p = await current(page);
  expect(p.controls.slice(-2)).toEqual([
    { id: "Q1", strip: [12, -0.4], map: [18, 0.9], enabled: true },
    { id: "Q2", strip: [25, 0.3], map: [35, 0.2], enabled: true },
  ]);
});

test("markup in file names, target labels and control ids stays text", async ({ page }) => {
  await importFile(
    page,
    "#import-targets",
    `${XSS_IMG}.csv`,
    `id,col,row,label\n"${XSS_IMG}",10,-2,"${XSS_SCRIPT}"\nq2,20,1,plain\n`,
    "text/csv",
  );
  await expect(page.locator("#targets-table tbody tr")).toHaveCount(2);
  await expect(page.locator("#targets-table tbody tr").first().locator("td").first()).toHaveText(XSS_IMG);
  await expect(page.locator("#targets-table tbody tr").first().locator("input.unbend-target-label-field")).toHaveValue(
    XSS_SCRIPT,
  );
  await expect(status(page)).toContainText(`${XSS_IMG}.csv`);

  await importFile(
    page,
    "#import-controls",
    `${XSS_IMG}.csv`,
    `id,col,row,X,Y\n"${XSS_SCRIPT}",14,0.5,21,0.7\n"${XSS_IMG}",24,0.1,33,0.3\n`,
    "text/csv",
  );
  await expect(page.locator("#controls-table tbody tr")).toHaveCount(7);
  await expect(page.locator("#controls-table td.unbend-id").nth(5)).toHaveText(XSS_SCRIPT);
  await expect(page.locator("#controls-table td.unbend-id").nth(6)).toHaveText(XSS_IMG);
  await expect(page.getByRole("button", { name: `control ${XSS_IMG} on the map` })).toHaveCount(1);

  // A project named so, and a bad file named so.
  const p = await current(page);
  await importFile(
    page,
    "#import-project",
    `${XSS_IMG}.json`,
    JSON.stringify({ format: "unbend-project", version: 1, project: { ...p, name: XSS_SCRIPT } }),
    "application/json",
  );
  await expect(status(page)).toContainText(`Opened ${XSS_IMG}.json`);
  const file = await exported(page, "#export-project");
  expect(file.name).toBe("script-window.__xss-1-script.unbend.json");
  await importFile(page, "#import-project", `${XSS_IMG}.json`, '{"format": 1}', "application/json");
  await expect(status(page)).toContainText(`${XSS_IMG}.json:1: format`);

  await page.waitForTimeout(200); // an onerror would have fired by now
  expect(await page.evaluate(() => (window as unknown as { __xss?: unknown }).__xss)).toBeUndefined();
  await expect(page.locator("img[src=x], #app script")).toHaveCount(0);
});

test("when storage is full the status says so and offers the project file, which keeps the edit", async ({ page }) => {
  await refuseStorage(page, "all");
  await page.reload();
  await expect(page.locator("#targets-table tbody tr")).toHaveCount(5);
  await settled(page);
  await expect(page.locator("#autosave-status")).toBeHidden();
  await page.locator("#model").selectOption("ling1978");
  await expect(page.locator("#autosave-status")).toBeVisible();
  await expect(page.locator("#autosave-status")).toContainText("storage is full");
  const [d] = await Promise.all([page.waitForEvent("download"), page.locator("#autosave-export").click()]);
  const back = readProject(readFileSync((await d.path())!, "utf8"));
  expect(back.model).toBe("ling1978");
  expect(back).toEqual(await current(page));
});

test("on a geographic map GeoJSON is offered and holds the targets, the path and the controls", async ({ page }) => {
  const p = await current(page);
  // Table 1's controls placed in Alaska, no tiles (nothing leaves localhost).
  const geo = {
    ...p,
    name: "Alaska lon/lat",
    map: { kind: "geographic", crs: "", tiles: { url: "", attribution: "" } },
    controls: p.controls.map((c) => ({ ...c, map: [-150 + 0.03 * c.map[0], 65 + 0.015 * c.map[1]] })),
    // The sample's true positions are in map units, not lon/lat.
    targets: p.targets.map(({ truth: _truth, ...t }) => t),
  };
  await importFile(
    page,
    "#import-project",
    "alaska.unbend.json",
    JSON.stringify({ format: "unbend-project", version: 1, project: geo }),
    "application/json",
  );
  await expect(page.locator("#map-kind-geographic")).toBeChecked();
  await settled(page);
  await openData(page);
  await expect(page.locator("#export-geojson")).toBeEnabled();
  await expect(page.locator("#export-geojson-why")).toHaveText("");
  await page.screenshot({ path: "test-results/data-menu-1280x800.png" });
  const { name, text } = await exported(page, "#export-geojson");
  expect(name).toBe("Alaska-lon-lat-targets.geojson");
  const g = JSON.parse(text) as {
    type: string;
    features: { geometry: { type: string; coordinates: number[] }; properties: { kind: string; id?: string } }[];
  };
  expect(g.type).toBe("FeatureCollection");
  const kinds = g.features.map((f) => f.properties.kind);
  expect(kinds.filter((k) => k === "target")).toHaveLength(5);
  expect(kinds.filter((k) => k === "control")).toHaveLength(5);
  expect(kinds.filter((k) => k === "flight-path")).toHaveLength(1);
  // The targets' lon, lat are the table's to its five decimals.
  const rows = await tableRows(page, "targets");
  g.features
    .filter((f) => f.properties.kind === "target")
    .forEach((f, i) => {
      expect(f.geometry.coordinates[0]!.toFixed(5)).toBe(rows[i]!.lon);
      expect(f.geometry.coordinates[1]!.toFixed(5)).toBe(rows[i]!.lat);
    });
  const points = await exported(page, "#export-points");
  expect(points.text.split("\n")[0]).toMatch(/^#CRS: GEOGCS\["WGS 84"/);
});
