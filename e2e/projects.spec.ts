/**
 * A person's own projects: New, the list (rename, duplicate, delete), samples as templates, an
 * autosave from before the list, the two-tab rule per project. Undo's label: undo.spec.ts; getting
 * started: getting-started.spec.ts.
 */
import { readFileSync } from "node:fs";
import type { Page } from "@playwright/test";
import { readProject, writeProject, type Project } from "../src/state";
import { readLing1978 } from "../src/ui/sample";
import { clickPane, expect, kept, newProject, ready, rows, settled, status, test } from "./fixtures";
import { png } from "./image-files";

const ling = readLing1978(readFileSync("public/samples/ling1978-table1.csv", "utf8")).project;

const current = (page: Page) =>
  page.evaluate(
    () =>
      JSON.parse(
        JSON.stringify((window as unknown as { unbend: { history: { current: unknown } } }).unbend.history.current),
      ) as Project,
  );

/** A row of the Projects list by the project's name. */
const listed = (page: Page, name: string) =>
  page.locator("#projects-table tbody tr").filter({ has: page.locator("td.unbend-project-name", { hasText: name }) });
const names = (page: Page) => page.locator("#projects-table td.unbend-project-name");

async function exported(page: Page, button: string): Promise<{ name: string; text: string }> {
  const menu = page.locator("#data-menu");
  if ((await menu.getAttribute("open")) === null) await menu.locator("summary").click();
  const [d] = await Promise.all([page.waitForEvent("download"), page.locator(button).click()]);
  return { name: d.suggestedFilename(), text: readFileSync((await d.path())!, "utf8") };
}

const XSS = "<img src=x onerror=window.__xss=1>";
const STRIP = png(120, 40, (c, r) => (c < 60 ? [40, 40, 40] : [200, 200 - r, 200]));
const MAP = png(80, 60, (c) => (c < 40 ? [20, 90, 160] : [230, 230, 210]));

test("a fresh load, New: a named, empty project with its units shown; strip and map opened into it; exports named after it; a reload reopens it", async ({
  page,
}) => {
  await page.goto("/");
  await expect(rows(page, "targets")).toHaveCount(5);
  await newProject(page, "Beaufort 1974, strip 3");
  // Empty: no controls, no targets, no image; the units plainly shown; no sample's tables, no Reset to sample.
  await expect(rows(page, "controls")).toHaveCount(0);
  await expect(rows(page, "targets")).toHaveCount(0);
  expect((await current(page)).strip.image).toBeUndefined();
  await expect(page).toHaveTitle("Beaufort 1974, strip 3 · unbend");
  await expect(page.locator("#notice")).toContainText(
    'New project "Beaufort 1974, strip 3": empty, with a planar map in km',
  );
  await expect(page.locator("#strip-invite")).toBeVisible();
  await expect(page.locator("#strip-invite")).toContainText("Start with the strip image");
  await expect(page.locator("#map-invite")).toContainText("This map is planar, in km (1 km per unit)");
  await expect(page.locator("#map-units")).toHaveValue("km");
  await expect(page.locator("#map-km")).toHaveValue("1");
  await expect(page.locator("#paper")).toHaveCount(0);
  await expect(page.locator("#reset")).toBeHidden();
  // The strip: a placeholder flight line gives way to the image's middle row (not "fits it and stays").
  await page.locator("#open-strip-image").setInputFiles({ name: "strip3.png", mimeType: "image/png", buffer: STRIP });
  await expect(status(page)).toContainText("Opened strip3.png");
  await expect(status(page)).toContainText("The flight line is its middle row for now");
  expect((await current(page)).strip.line).toMatchObject({ p0: [0, 20], p1: [120, 20] });
  await expect(page.locator("#strip-invite")).toBeHidden();
  await page.locator("#open-map-image").setInputFiles({ name: "chart.png", mimeType: "image/png", buffer: MAP });
  await expect(status(page)).toContainText("Opened chart.png");
  await expect(page.locator("#map-invite")).toBeHidden();
  // Three controls and a target.
  await page.locator("#tool-pair").click();
  for (const [sx, mx, my] of [
    [0.2, 0.25, 0.5],
    [0.5, 0.5, 0.45],
    [0.8, 0.75, 0.5],
  ] as const) {
    await clickPane(page, "strip", sx, 0.5);
    await clickPane(page, "map", mx, my);
  }
  await expect(rows(page, "controls")).toHaveCount(3);
  await page.locator("#tool-target").click();
  await clickPane(page, "strip", 0.6, 0.4);
  await expect(rows(page, "targets")).toHaveCount(1);
  await settled(page);
  // The exports carry the project's name.
  const csv = await exported(page, "#export-csv");
  expect(csv.name).toBe("Beaufort-1974-strip-3-targets.csv");
  const points = await exported(page, "#export-points");
  expect(points.name).toBe("Beaufort-1974-strip-3-controls.points");
  const file = await exported(page, "#export-project");
  expect(file.name).toBe("Beaufort-1974-strip-3.unbend.json");
  const saved = readProject(file.text);
  expect(saved.name).toBe("Beaufort 1974, strip 3");
  expect(saved.map).toMatchObject({ kind: "planar", units: "km", kmPerUnit: 1 });
  expect(saved.controls).toHaveLength(3);
  const before = await current(page);
  await kept(page);
  // A reload opens it again, images and all; the list holds it and nothing made from the sample.
  await page.reload();
  await ready(page);
  await expect(page.locator("#notice")).toContainText('Reopened your autosaved project "Beaufort 1974, strip 3"');
  expect(await current(page)).toEqual(before);
  await expect(page.locator("#strip-pane .unbend-image-layer canvas").first()).toBeAttached();
  await expect(page.locator("#map-pane .unbend-image-layer canvas").first()).toBeAttached();
  await page.locator("#projects-button").click();
  await expect(names(page)).toHaveText(["Beaufort 1974, strip 3 (open)"]);
  // And a fresh load of the page's root opens it too (the project opened last).
  await page.goto("/");
  await ready(page);
  await expect(page.locator("#project-name")).toHaveValue("Beaufort 1974, strip 3");
});

test("New, other units typed without their radio: what was typed is made; each label picks its own control", async ({
  page,
}) => {
  await page.goto("/");
  await expect(rows(page, "targets")).toHaveCount(5);
  await page.locator("#projects-button").click();
  await page.locator("#project-new").click();
  const dialog = page.locator("dialog#new-project");
  const inKm = dialog.getByRole("radio", { name: "planar, in kilometres" }),
    inUnits = dialog.getByRole("radio", { name: "planar, in other units" });
  // The fields by their labels' names: a label naming a radio of the same id leaves them unnamed.
  const unit = dialog.getByRole("textbox", { name: "unit", exact: true }),
    km = dialog.getByRole("spinbutton", { name: "km per unit" });
  await expect(inKm).toBeChecked();
  // Each label names its own control: the fields' labels focus the fields, not a radio.
  await dialog.locator("label", { hasText: "km per unit" }).click();
  await expect(km).toBeFocused();
  await expect(inUnits).toBeChecked();
  await dialog.locator("label", { hasText: "planar, in kilometres" }).click();
  await expect(inKm).toBeChecked();
  // Typing in the fields, radio untouched, chooses other units.
  await page.locator("#new-project-name").fill("Nautical miles");
  await unit.fill("nmi");
  await km.fill("1.852");
  await expect(inUnits).toBeChecked();
  await page.locator("#new-project-ok").click();
  await page.waitForURL(/[?&]project=p-/);
  await ready(page);
  await expect(page.locator("#project-name")).toHaveValue("Nautical miles");
  await expect(page.locator("#map-units")).toHaveValue("nmi");
  await expect(page.locator("#map-km")).toHaveValue("1.852");
  await expect(page.locator("#map-projection")).toHaveText("planar: nmi, 1 unit = 1.852 km");
  expect((await current(page)).map).toEqual({ kind: "planar", units: "nmi", kmPerUnit: 1.852 });
});

test("a new project's advice in Diagnostics holds while it is empty: it goes with the strip image, and an undo does not bring it back", async ({
  page,
}) => {
  await page.goto("/");
  await expect(rows(page, "targets")).toHaveCount(5);
  await newProject(page, "Beaufort 1974, strip 4");
  const notice = page.locator("#notice");
  await expect(notice).toContainText('New project "Beaufort 1974, strip 4": empty, with a planar map in km');
  // The map image alone: still no strip, no point, and the advice (open the strip image first) still holds.
  await page.locator("#open-map-image").setInputFiles({ name: "chart.png", mimeType: "image/png", buffer: MAP });
  await expect(status(page)).toContainText("Opened chart.png");
  await expect(notice).toContainText("Open the strip image first.");
  await page.locator("#open-strip-image").setInputFiles({ name: "strip4.png", mimeType: "image/png", buffer: STRIP });
  await expect(status(page)).toContainText("Opened strip4.png");
  await expect(notice).toHaveText("");
  // Undone, the project is empty of a strip again, but the advice was read: it stays gone.
  await page.keyboard.press("Control+z");
  await expect.poll(async () => (await current(page)).strip.image).toBeUndefined();
  await expect(notice).toHaveText("");
});

test("the list: rename (undoable), duplicate with its images, delete and its undo until a reload, delete the open one", async ({
  page,
}) => {
  await page.goto("/");
  await newProject(page, "Alpha");
  await page.locator("#open-strip-image").setInputFiles({ name: "alpha.png", mimeType: "image/png", buffer: STRIP });
  await expect(status(page)).toContainText("Opened alpha.png");
  await page.locator("#tool-target").click();
  await clickPane(page, "strip", 0.5, 0.5);
  // No controls, no fit: the target is on the strip (the table lists targets once there is a fit).
  const targets = async () => (await current(page)).targets.map((t) => t.id);
  await expect.poll(targets).toEqual(["T1"]);
  // Rename in place: the title follows; undo names what it undid.
  await page.locator("#project-name").fill("Alpha survey");
  await page.locator("#project-name").press("Enter");
  await expect(page).toHaveTitle("Alpha survey · unbend");
  await page.locator("#strip-pane").focus();
  await page.keyboard.press("Control+z");
  await expect(status(page)).toHaveText("Undid: renamed the project to Alpha survey.");
  await expect(page.locator("#project-name")).toHaveValue("Alpha");
  await page.keyboard.press("Control+Shift+z");
  await expect(page.locator("#project-name")).toHaveValue("Alpha survey");
  // A name that cannot be: said, and nothing changes.
  await page.locator("#project-name").fill("   ");
  await page.locator("#project-name").press("Enter");
  await expect(page.locator("#project-name-problem")).toContainText("A project needs a name.");
  await expect(page.locator("#project-name")).toHaveValue("Alpha survey");
  await kept(page);
  // Duplicate: the copy, with its image and target, opened.
  await page.locator("#projects-button").click();
  await listed(page, "Alpha survey").locator("[data-action=duplicate]").click();
  await expect(page.locator("#projects-status")).toHaveText('Duplicated "Alpha survey" as "Alpha survey (copy)".');
  await expect(names(page)).toHaveText(["Alpha survey (copy)", "Alpha survey (open)"]);
  await listed(page, "Alpha survey (copy)").locator("[data-action=open]").click();
  await expect(page.locator("#project-name")).toHaveValue("Alpha survey (copy)");
  await ready(page);
  await expect.poll(targets).toEqual(["T1"]);
  await expect(page.locator("#strip-pane .unbend-image-layer canvas").first()).toBeAttached();
  // Delete the original (not open here), then Undo: back as it was.
  await page.locator("#projects-button").click();
  await listed(page, "Alpha survey").filter({ hasNotText: "(copy)" }).locator("[data-action=delete]").click();
  await expect(page.locator("#projects-deleted")).toContainText('Deleted "Alpha survey" (until the page is reloaded)');
  await expect(names(page)).toHaveText(["Alpha survey (copy) (open)"]);
  await page.locator("#project-undo-delete").click();
  await expect(page.locator("#projects-status")).toHaveText('"Alpha survey" is back.');
  await expect(names(page)).toHaveCount(2);
  // Deleted again, and the page reloaded: gone for good, no undo offered.
  await listed(page, "Alpha survey").filter({ hasNotText: "(copy)" }).locator("[data-action=delete]").click();
  await expect(page.locator("#project-deleted")).toBeVisible();
  await page.reload();
  await ready(page);
  await expect(page.locator("#project-deleted")).toBeHidden();
  await page.locator("#projects-button").click();
  await expect(names(page)).toHaveText(["Alpha survey (copy) (open)"]);
  // Delete the project open here: the page moves on (to the sample: no other project is left) and offers the undo.
  await listed(page, "Alpha survey (copy)").locator("[data-action=delete]").click();
  await page.waitForURL((u) => !u.searchParams.has("project"));
  await ready(page);
  await expect(page.locator("#project-name")).toHaveValue("Ling 1978, Alaska");
  await expect(page.locator("#project-deleted")).toContainText('Deleted "Alpha survey (copy)"');
  await page.locator("#project-undo-delete-bar").click();
  await page.waitForURL(/[?&]project=p-/);
  await ready(page);
  await expect(page.locator("#project-name")).toHaveValue("Alpha survey (copy)");
  await expect.poll(targets).toEqual(["T1"]);
  await expect(page.locator("#strip-pane .unbend-image-layer canvas").first()).toBeAttached();
});

test("a project file opens as a project of its own: the open project keeps its edits, after a reload too; a taken name gets (2)", async ({
  page,
}) => {
  await page.goto("/");
  await newProject(page, "Strip 14 geographic");
  const mine = new URL(page.url()).searchParams.get("project");
  await page.locator("#open-strip-image").setInputFiles({ name: "strip14.png", mimeType: "image/png", buffer: STRIP });
  await expect(status(page)).toContainText("Opened strip14.png");
  await page.locator("#tool-target").click();
  await clickPane(page, "strip", 0.5, 0.5);
  await expect.poll(async () => (await current(page)).targets.map((t) => t.id)).toEqual(["T1"]);
  const edited = await current(page);
  await kept(page);
  // Another project's file, opened from the Data menu: a new project, the page moved to it.
  const file = {
    name: "Strip-12-1975-Beaufort.unbend.json",
    mimeType: "application/json",
    buffer: Buffer.from(writeProject({ ...ling, name: "Strip 12 (1975), Beaufort" })),
  };
  const openFile = async () => {
    await page.locator("#data-menu summary").click();
    await page.locator("#import-project").setInputFiles(file);
  };
  await openFile();
  await page.waitForURL((u) => (u.searchParams.get("project") ?? mine) !== mine);
  await ready(page);
  const theirs = new URL(page.url()).searchParams.get("project");
  await expect(page.locator("#project-name")).toHaveValue("Strip 12 (1975), Beaufort");
  await expect(status(page)).toContainText(
    'Opened Strip-12-1975-Beaufort.unbend.json (5 controls, 5 targets) as a project of its own, "Strip 12 (1975), Beaufort"; "Strip 14 geographic" is as you left it, under Projects.',
  );
  await expect(page.locator("#notice")).toContainText("as a project of its own");
  await expect(rows(page, "controls")).toHaveCount(5);
  await expect(page.locator("#undo")).toBeDisabled();
  // The same file again, from that project: a third project, its name set apart.
  await openFile();
  await page.waitForURL((u) => ![mine, theirs].includes(u.searchParams.get("project")));
  await ready(page);
  await expect(page.locator("#project-name")).toHaveValue("Strip 12 (1975), Beaufort (2)");
  // After a reload all three are listed, each as it was.
  await page.reload();
  await ready(page);
  await expect(page.locator("#notice")).toContainText(
    'Reopened your autosaved project "Strip 12 (1975), Beaufort (2)"',
  );
  await page.locator("#projects-button").click();
  await expect(names(page)).toHaveText([
    "Strip 12 (1975), Beaufort (2) (open)",
    "Strip 12 (1975), Beaufort",
    "Strip 14 geographic",
  ]);
  await listed(page, "Strip 14 geographic").locator("[data-action=open]").click();
  await page.waitForURL((u) => u.searchParams.get("project") === mine);
  await ready(page);
  await expect(page.locator("#project-name")).toHaveValue("Strip 14 geographic");
  expect(await current(page)).toEqual(edited);
  await expect(page.locator("#strip-pane .unbend-image-layer canvas").first()).toBeAttached();
});

test("a sample is a template: an edit makes it one's own copy, Save as my own does too, and the sample never changes", async ({
  page,
}) => {
  await page.goto("/?sample=ling1978");
  await expect(rows(page, "targets")).toHaveCount(5);
  await expect(page.locator("#project-kind")).toContainText('The sample "Ling 1978, Alaska", as shipped');
  await expect(page).toHaveTitle("Ling 1978, Alaska (sample) · unbend");
  await expect(page.locator("#paper")).toBeVisible();
  await page.getByLabel("use control B in the fit").uncheck();
  // Now a project of one's own, under a name of its own, at an address of its own.
  await expect(page.locator("#project-name")).toHaveValue("Ling 1978, Alaska (copy)");
  await expect(page.locator("#project-kind")).toHaveText('Your project, copied from the sample "Ling 1978, Alaska".');
  await expect(page.locator("#notice")).toContainText('This is now your own project, "Ling 1978, Alaska (copy)"');
  await expect(page).toHaveURL(/[?&]project=p-/);
  await expect(page).toHaveTitle("Ling 1978, Alaska (copy) · unbend");
  await expect(page.locator("#project-save-own")).toBeHidden();
  // Undo leaves it the person's (named as the copy), with the sample's contents.
  await page.keyboard.press("Control+z");
  await expect(status(page)).toHaveText("Undid: disabled B.");
  await expect(page.locator("#project-name")).toHaveValue("Ling 1978, Alaska (copy)");
  await page.getByLabel("use control B in the fit").uncheck();
  await kept(page);
  // The sample again, from the list: as shipped (B enabled), its name its own.
  await page.locator("#projects-button").click();
  await expect(names(page)).toHaveText(["Ling 1978, Alaska (copy) (open)"]);
  await page.locator('#projects-samples [data-sample="ling1978"]').click();
  await page.waitForURL(/[?&]sample=ling1978/);
  await ready(page);
  await expect(page.getByLabel("use control B in the fit")).toBeChecked();
  await expect(page.locator("#project-name")).toHaveValue("Ling 1978, Alaska");
  expect(await current(page)).toEqual(ling);
  // Save as my own, without an edit: the second copy is named apart, and reopens on a reload.
  await page.locator("#project-save-own").click();
  await expect(page.locator("#project-name")).toHaveValue("Ling 1978, Alaska (copy 2)");
  await expect(status(page)).toContainText('Saved as your own project "Ling 1978, Alaska (copy 2)"');
  await kept(page);
  await page.reload();
  await ready(page);
  await expect(page.locator("#project-name")).toHaveValue("Ling 1978, Alaska (copy 2)");
  await expect(page.locator("#notice")).toContainText('Reopened your autosaved project "Ling 1978, Alaska (copy 2)"');
  // Nothing was ever written under the sample's own name (version 1's slot).
  const slots = await page.evaluate(
    () =>
      new Promise<string[]>((resolve) => {
        const req = indexedDB.open("unbend");
        req.onsuccess = () => {
          const keys = req.result.transaction("projects").objectStore("projects").getAllKeys();
          keys.onsuccess = () => {
            resolve(keys.result.map(String));
            req.result.close();
          };
        };
      }),
  );
  expect(slots).toHaveLength(2);
  expect(slots.every((k) => /^unbend:project:p-/.test(k))).toBe(true);
  expect(await page.evaluate(() => localStorage.getItem("unbend:project:Ling 1978, Alaska"))).toBeNull();
});

test("an autosave from before the list (a sample's slot, as version 1 wrote it) opens as the person's project, nothing lost", async ({
  page,
}) => {
  const slot = "unbend:project:Ling 1978, Alaska";
  const edited: Project = {
    ...ling,
    model: "ling1978",
    strip: { ...ling.strip, image: { name: "old film.png", width: 120, height: 40, key: "img-old" } },
    controls: ling.controls.map((c) => (c.id === "D" ? { ...c, map: [63.2, 3] as const } : c)),
  };
  // Version 1's database (version 1, three stores), its record, session and image; and localStorage's copy.
  await page.route("**/before-the-list", (r) => r.fulfill({ contentType: "text/html", body: "<p>version 1</p>" }));
  await page.goto("/before-the-list");
  await page.evaluate(
    ({ slot, file, bytes }) =>
      new Promise<void>((resolve, reject) => {
        const req = indexedDB.open("unbend", 1);
        req.onupgradeneeded = () => {
          for (const s of ["projects", "sessions", "images"]) req.result.createObjectStore(s);
        };
        req.onsuccess = () => {
          const tx = req.result.transaction(["projects", "sessions", "images"], "readwrite");
          tx.objectStore("projects").put({ stamp: 1700000000000, file }, slot);
          tx.objectStore("sessions").put({ tool: "pair", selected: ["D"], layers: { envelope: true } }, slot);
          tx.objectStore("images").put(
            new Blob([new Uint8Array(bytes)], { type: "image/png" }),
            `${slot}\u0000img-old`,
          );
          tx.oncomplete = () => {
            req.result.close();
            localStorage.setItem(slot, file);
            localStorage.setItem(`${slot}:stamp`, "1700000000000");
            resolve();
          };
          tx.onerror = () => reject(tx.error);
        };
      }),
    { slot, file: writeProject(edited), bytes: [...STRIP] },
  );
  await page.goto("/");
  await ready(page);
  await expect(page.locator("#notice")).toContainText('Reopened your autosaved project "Ling 1978, Alaska"');
  expect(await current(page)).toEqual(edited);
  await expect(page.locator("#model")).toHaveValue("ling1978");
  await expect(page.locator("#tool-pair")).toHaveAttribute("aria-pressed", "true");
  await expect(page.locator('#controls-table tbody tr[data-id="D"]')).toHaveAttribute("aria-selected", "true");
  await expect(page.locator("#show-envelope")).toBeChecked();
  await expect(page.locator("#strip-pane .unbend-image-layer canvas").first()).toBeAttached();
  await expect(page.locator("#project-kind")).toHaveText('Your project, copied from the sample "Ling 1978, Alaska".');
  await page.locator("#projects-button").click();
  await expect(names(page)).toHaveText(["Ling 1978, Alaska (open)"]);
  await expect(listed(page, "Ling 1978, Alaska").locator("td").nth(2)).toHaveText("Ling 1978, Alaska");
  // It goes on saving where it was, and Reset to sample still has the sample to go back to.
  await page.locator("#projects-close").click();
  await page.locator("#model").selectOption("affine");
  await kept(page);
  await expect(page.locator("#reset")).toBeVisible();
  const record = await page.evaluate(
    (slot) =>
      new Promise<string>((resolve) => {
        const req = indexedDB.open("unbend");
        req.onsuccess = () => {
          const get = req.result.transaction("projects").objectStore("projects").get(slot);
          get.onsuccess = () => {
            resolve((get.result as { file: string }).file);
            req.result.close();
          };
        };
      }),
    slot,
  );
  expect(readProject(record).model).toBe("affine");
});

test("the two-tab rule holds per project: a tab overtaken on one project says so, and another project's tab saves on", async ({
  page,
}) => {
  await page.goto("/");
  await newProject(page, "Shared");
  const url = page.url();
  await newProject(page, "Elsewhere");
  const other = page.url();
  await page.goto(url);
  await ready(page);
  const tab = await page.context().newPage();
  await tab.goto(url);
  await ready(tab);
  await tab.locator("#model").selectOption("ling1978");
  await kept(tab);
  await tab.goto(other);
  await ready(tab);
  await page.locator("#model").selectOption("affine");
  await expect(page.locator("#autosave-status")).toContainText("Another tab saved this project");
  // The other project's tab is not held back by it.
  await tab.locator("#model").selectOption("tps");
  await kept(tab);
  await expect(tab.locator("#autosave-status")).toBeHidden();
  await tab.reload();
  await ready(tab);
  await expect(tab.locator("#model")).toHaveValue("tps");
  // A project open in another tab is neither renamed nor deleted from this one.
  const row = page.locator(`#projects-table tr[data-id="${new URL(other).searchParams.get("project")}"]`);
  await page.locator("#projects-button").click();
  await row.locator("[data-action=rename]").click();
  await page.locator("#project-rename-field").fill("Renamed from afar");
  await page.locator("#project-rename-field").press("Enter");
  await expect(row).toContainText("It is open in another tab: rename it there.");
  await row.locator("[data-action=delete]").click();
  await expect(page.locator("#projects-status")).toHaveText(
    "That project is open in another tab: close it there first, then delete it.",
  );
  await expect(names(page)).toHaveCount(2);
  await tab.close();
  // Closed there: renamed from here, its name (markup and all) shown as text.
  await page.locator("#projects-close").click();
  await page.locator("#projects-button").click();
  await row.locator("[data-action=rename]").click();
  await page.locator("#project-rename-field").fill(XSS);
  await page.locator("#project-rename-field").press("Enter");
  await expect(page.locator("#projects-status")).toHaveText(`Renamed it to "${XSS}".`);
  await expect(names(page)).toHaveText([XSS, "Shared (open)"]);
  await expect(page.locator("img[src=x]")).toHaveCount(0);
  expect(await page.evaluate(() => (window as unknown as { __xss?: unknown }).__xss)).toBeUndefined();
  await page.reload();
  await ready(page);
  await expect(page.locator("#model")).toHaveValue("ling1978");
  await page.goto(other);
  await ready(page);
  await expect(page.locator("#project-name")).toHaveValue(XSS);
  await expect(page).toHaveTitle(`${XSS} · unbend`);
  await expect(page.locator("#model")).toHaveValue("tps");
});
