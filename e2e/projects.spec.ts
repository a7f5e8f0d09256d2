/**
 * A person's own projects: the list (rename, duplicate, delete), a project file opened as a
 * project of its own, samples as templates, an autosave from before the list, the two-tab rule per
 * project. New: new-project.spec.ts; undo's label: undo.spec.ts; getting started:
 * getting-started.spec.ts.
 */
import { readFileSync } from "node:fs";
import { readProject, writeProject, type Project } from "../src/state";
import { readLing1978 } from "../src/ui/sample";
import { clickPane, expect, kept, newProject, ready, rows, status, test } from "./fixtures";
import { current, listed, names, STRIP } from "./projects-fixtures";

const ling = readLing1978(readFileSync("public/samples/ling1978-table1.csv", "utf8")).project;

const XSS = "<img src=x onerror=window.__xss=1>";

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
