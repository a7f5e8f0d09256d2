import type { Page } from "@playwright/test";
import type { Project } from "../src/state";
import { expect, openLing, ownCopy, settled, status, test } from "./fixtures";

const XSS_IMG = "<img src=x onerror=window.__xss=1>";

const current = (page: Page) =>
  page.evaluate(() => (window as unknown as { unbend: { history: { current: Project } } }).unbend.history.current);

/** Drop text files on an element (by id; the page's body when none), as a person drags them from the desktop. */
async function dropFiles(
  page: Page,
  files: { name: string; text: string; type?: string }[],
  on?: string,
): Promise<void> {
  await page.evaluate(
    ({ files, on }) => {
      const dt = new DataTransfer();
      for (const f of files) dt.items.add(new File([f.text], f.name, { type: f.type ?? "text/plain" }));
      const target = on ? document.getElementById(on)! : document.body;
      for (const type of ["dragover", "drop"])
        target.dispatchEvent(new DragEvent(type, { dataTransfer: dt, bubbles: true, cancelable: true }));
    },
    { files, on },
  );
}

test.beforeEach(({ page }) => openLing(page));

test("a project file dropped on a sample as shipped opens as a project of its own; the sample is not made one", async ({
  page,
}) => {
  const p = await current(page);
  const next = { ...p, name: "dropped", model: "ling1978", controls: p.controls.slice(0, 4) };
  await dropFiles(page, [
    {
      name: "other.unbend.json",
      text: JSON.stringify({ format: "unbend-project", version: 1, project: next }),
      type: "application/json",
    },
  ]);
  await expect(status(page)).toContainText(
    'Opened other.unbend.json (4 controls, 5 targets) as a project of its own, "dropped"; the sample "Ling 1978, Alaska" stays as shipped.',
  );
  await expect(page).toHaveURL(/[?&]project=p-/);
  await expect(page.locator("#controls-table tbody tr")).toHaveCount(4);
  await expect(page.locator("#model")).toHaveValue("ling1978");
  expect(await current(page)).toEqual(next);
  // Only the dropped project is the person's: the sample was never edited, so no copy of it is listed.
  await page.locator("#projects-button").click();
  await expect(page.locator("#projects-table td.unbend-project-name")).toHaveText(["dropped (open)"]);
});

test("a project file dropped on a project of one's own opens beside it, under a name of its own", async ({ page }) => {
  await ownCopy(page);
  const p = await current(page);
  await dropFiles(page, [
    {
      name: "again.unbend.json",
      text: JSON.stringify({ format: "unbend-project", version: 1, project: p }),
      type: "application/json",
    },
  ]);
  await expect(status(page)).toContainText('as a project of its own, "Ling 1978, Alaska (copy) (2)"');
  expect(await current(page)).toEqual({ ...p, name: "Ling 1978, Alaska (copy) (2)" });
  await page.locator("#projects-button").click();
  await expect(page.locator("#projects-table td.unbend-project-name")).toHaveText([
    "Ling 1978, Alaska (copy) (2) (open)",
    "Ling 1978, Alaska (copy)",
  ]);
});

test("a .points file dropped on the map pane adds controls rather than opening as an image", async ({ page }) => {
  await dropFiles(
    page,
    [{ name: "gcps.points", text: "mapX,mapY,sourceX,sourceY,enable\n21,0.7,14,-0.5,1\n33,0.3,24,-0.1,1\n" }],
    "map-pane",
  );
  await expect(status(page)).toContainText("Added 2 controls from gcps.points (P1, P2)");
  await expect(page.locator("#controls-table tbody tr")).toHaveCount(7);
  await expect(page.locator("#map-pane .unbend-image-status")).toBeHidden();
});

test("a CSV dropped asks what it holds: targets added with their true positions, ids renamed where taken; Esc cancels", async ({
  page,
}) => {
  await ownCopy(page);
  const before = await current(page);
  const csv = {
    name: `${XSS_IMG}.csv`,
    text: "id,col,row,label,true_X,true_Y\n2,30,-1.5,again,40.5,1.25\nnew,45,2,,,\n",
    type: "text/csv",
  };
  await dropFiles(page, [csv]);
  const dialog = page.locator("#csv-use");
  await expect(dialog).toBeVisible();
  await expect(dialog).toContainText(`${XSS_IMG}.csv is a CSV`);
  // Pixels and a true position, no map position: targets, chosen to begin with.
  await expect(page.locator("#csv-use-add-targets")).toBeChecked();
  await page.keyboard.press("Escape");
  await expect(dialog).toHaveCount(0);
  await expect(status(page)).toContainText("Cancelled: nothing read");
  expect(await current(page)).toEqual(before);

  await dropFiles(page, [csv]);
  await page.locator("#csv-use-add-targets").check();
  await page.locator("#csv-use-ok").click();
  await expect(status(page)).toContainText("Added 2 targets from");
  await expect(status(page)).toContainText("1 with a true position");
  await expect(status(page)).toContainText("Renamed, as the ids were taken: 2 to 2_1");
  const p = await current(page);
  expect(p.targets.slice(0, 5)).toEqual(before.targets);
  expect(p.targets.slice(5)).toEqual([
    { id: "2_1", label: "again", strip: [30, -1.5], truth: [40.5, 1.25] },
    { id: "new", strip: [45, 2] },
  ]);
  // The true position is used: the new target's error against it is shown.
  await expect(page.locator('#targets-table tbody tr[data-id="2_1"] td').last()).not.toHaveText("");
  await page.keyboard.press("Control+z");
  expect(await current(page)).toEqual(before);
  expect(await page.evaluate(() => (window as unknown as { __xss?: unknown }).__xss)).toBeUndefined();
  await expect(page.locator("img[src=x]")).toHaveCount(0);
});

test("a CSV dropped as targets in place of the project's; a bad one changes nothing and names the line", async ({
  page,
}) => {
  const before = await current(page);
  await dropFiles(page, [{ name: "bad.csv", text: "id,col,row,true_X,true_Y\nq1,1,2,3,\n", type: "text/csv" }]);
  await page.locator("#csv-use-replace-targets").check();
  await page.locator("#csv-use-ok").click();
  await expect(status(page)).toContainText("bad.csv:2: a true position needs both true_X and true_Y");
  expect(await current(page)).toEqual(before);
  await dropFiles(page, [{ name: "good.csv", text: "id,col,row\nq1,10,1\nq2,20,-1\n", type: "text/csv" }]);
  await page.locator("#csv-use-replace-targets").check();
  await page.locator("#csv-use-ok").click();
  await expect(status(page)).toContainText("Read 2 targets from good.csv in place of the previous ones");
  expect((await current(page)).targets.map((t) => t.id)).toEqual(["q1", "q2"]);
});

test("a file the app does not read, dropped on the page, is refused by name", async ({ page }) => {
  const before = await current(page);
  await dropFiles(page, [{ name: "notes.docx", text: "PK\u0003\u0004" }]);
  await expect(status(page)).toContainText("notes.docx: not a file unbend reads here");
  expect(await current(page)).toEqual(before);
});

test("the Data menu opens fully on screen, whether the header keeps it on the right or wraps it to the left", async ({
  page,
}) => {
  for (const width of [1900, 1400, 900]) {
    await page.setViewportSize({ width, height: 800 });
    // Measured in the task of the click itself: the menu's first frame is already on screen (the toggle event
    // comes a task later, and a menu placed only then is drawn half off the page first).
    const first = await page.evaluate(() => {
      document.querySelector<HTMLElement>("#data-menu summary")!.click();
      const r = document.querySelector(".unbend-data-items")!.getBoundingClientRect();
      return { left: r.left, right: r.right };
    });
    expect(first.left, `first frame's left edge at ${width} px`).toBeGreaterThanOrEqual(0);
    expect(first.right, `first frame's right edge at ${width} px`).toBeLessThanOrEqual(width);
    await expect(page.locator("#data-menu")).toHaveAttribute("open", "");
    const box = (await page.locator(".unbend-data-items").boundingBox())!;
    expect(box.x, `left edge at ${width} px`).toBeGreaterThanOrEqual(0);
    expect(box.x + box.width, `right edge at ${width} px`).toBeLessThanOrEqual(width);
    await page.locator("#data-menu summary").click();
    await expect(page.locator("#data-menu")).not.toHaveAttribute("open");
  }
});

test("after the map setup changes (the map pane rebuilt, twice), a file dropped on the map is handled once", async ({
  page,
}) => {
  // To a geographic map (a new pane) and back by undo (another): each rebuild used to add a drop listener.
  await page.evaluate(() => {
    const app = (window as unknown as { unbend: { run(label: string, c: (p: Project) => Project): void } }).unbend;
    app.run("geographic", (p) => ({
      ...p,
      controls: [],
      targets: p.targets.map(({ truth: _t, ...t }) => t),
      map: { kind: "geographic", crs: "", tiles: { url: "", attribution: "" } },
    }));
  });
  await expect(page.locator("#map-pane")).toHaveAttribute("aria-label", "map (lon/lat)");
  await page.keyboard.press("Control+z");
  await expect(page.locator("#map-pane")).toHaveAttribute("aria-label", "map (X east, Y north)");
  await settled(page);
  await dropFiles(
    page,
    [{ name: "gcps.points", text: "mapX,mapY,sourceX,sourceY,enable\n21,0.7,14,-0.5,1\n33,0.3,24,-0.1,1\n" }],
    "map-pane",
  );
  await expect(status(page)).toContainText("Added 2 controls from gcps.points");
  await settled(page);
  await expect(page.locator("#controls-table tbody tr")).toHaveCount(7);
});

test("targets read in place of the project's never take a control's id (deleting the target must not delete the control)", async ({
  page,
}) => {
  const before = await current(page);
  const control = before.controls[0]!.id;
  await dropFiles(page, [{ name: "same.csv", text: `id,col,row\n${control},10,1\nq2,20,-1\n`, type: "text/csv" }]);
  await page.locator("#csv-use-replace-targets").check();
  await page.locator("#csv-use-ok").click();
  await expect(status(page)).toContainText("Read 2 targets from same.csv in place of the previous ones");
  const ids = (await current(page)).targets.map((t) => t.id);
  expect(ids).toEqual([`${control}_1`, "q2"]);
  await expect(status(page)).toContainText(`Renamed, as the ids were taken: ${control} to ${control}_1`);
  await settled(page);
  await page.locator(`#targets-table tbody tr[data-id="${control}_1"] td`).first().click();
  await page.keyboard.press("Delete");
  await expect(page.locator("#targets-table tbody tr")).toHaveCount(1);
  expect((await current(page)).controls).toEqual(before.controls);
});
