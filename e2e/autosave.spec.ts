import { readFileSync } from "node:fs";
import type { Page } from "@playwright/test";
import { expect, kept, ownCopy, settled, test } from "./fixtures";
import { png } from "./image-files";

type AppHandle = { unbend: { history: { current: unknown }; strip: { map: L.Map }; mapPane: { map: L.Map } } };

/** The project, and both panes' views, as the page has them now. */
const state = (page: Page) =>
  page.evaluate(() => {
    const app = (window as unknown as AppHandle).unbend;
    const view = (m: L.Map) => ({ centre: m.getCenter(), zoom: m.getZoom() });
    return { project: app.history.current, strip: view(app.strip.map), map: view(app.mapPane.map) };
  });

const setView = (page: Page, pane: "strip" | "map", lat: number, lng: number, zoom: number) =>
  page.evaluate(
    ({ pane, lat, lng, zoom }) => {
      const app = (window as unknown as AppHandle).unbend;
      (pane === "strip" ? app.strip.map : app.mapPane.map).setView([lat, lng], zoom, { animate: false });
    },
    { pane, lat, lng, zoom },
  );

test("an afternoon's work survives a reload: the points, the strip image, both views, the tool, the selection, the layers, the model", async ({
  page,
}) => {
  await page.goto("/");
  await expect(page.locator("#targets-table tbody tr")).toHaveCount(5);
  await settled(page);
  // Work: a strip image, a model, a control moved by the keyboard, a target added, one deleted.
  await page.locator("#open-strip-image").setInputFiles({
    name: "film.png",
    mimeType: "image/png",
    buffer: png(120, 40, (c) => (c < 60 ? [30, 30, 30] : [230, 230, 230])),
  });
  await expect(page.locator("#tool-status")).toContainText("Opened film.png");
  await page.locator("#model").selectOption("ling1978");
  await page.locator('#controls-table tbody tr[data-id="B"]').click();
  await page.keyboard.press("Escape");
  await page.keyboard.press("t");
  const strip = page.locator("#strip-pane");
  const box = (await strip.boundingBox())!;
  await page.mouse.click(box.x + box.width * 0.4, box.y + box.height * 0.45);
  await expect(page.locator("#targets-table tbody tr")).toHaveCount(6);
  await page.keyboard.press("v");
  await page.locator("#targets-table tbody tr td").first().click(); // its id cell, not a field
  await page.keyboard.press("Delete");
  await expect(page.locator("#targets-table tbody tr")).toHaveCount(5);
  // The session: the views, two layers switched, a selection, the pair tool.
  await page.locator('#controls-table tbody tr[data-id="C"]').click(); // selects C and centres both panes on it
  await setView(page, "strip", -18.5, 77.25, 2);
  await setView(page, "map", 11.5, 19.75, 3);
  await page.locator("#show-envelope").check();
  await page.locator("#show-normals").uncheck();
  await page.keyboard.press("p");
  await expect(page.locator("#tool-pair")).toHaveAttribute("aria-pressed", "true");
  await settled(page);
  const before = await state(page);
  await kept(page);

  await page.reload();
  await page.waitForFunction(() => "unbend" in window);
  await expect(page.locator("#notice")).toContainText("Reopened your autosaved project");
  const after = await state(page);
  expect(after.project).toEqual(before.project);
  expect(after.strip).toEqual(before.strip);
  expect(after.map).toEqual(before.map);
  expect(after.strip).toEqual({ centre: { lat: -18.5, lng: 77.25 }, zoom: 2 });
  expect(after.map).toEqual({ centre: { lat: 11.5, lng: 19.75 }, zoom: 3 });
  await expect(page.locator("#model")).toHaveValue("ling1978");
  await expect(page.locator("#tool-pair")).toHaveAttribute("aria-pressed", "true");
  await expect(page.locator("#show-envelope")).toBeChecked();
  await expect(page.locator("#show-normals")).not.toBeChecked();
  await expect(page.locator("#show-path")).toBeChecked();
  await expect(page.locator('#controls-table tbody tr[data-id="C"]')).toHaveAttribute("aria-selected", "true");
  await expect(page.locator('#controls-table tbody tr[data-id="B"]')).toHaveAttribute("aria-selected", "false");
  await expect(page.locator("#strip-pane .unbend-image-layer canvas").first()).toBeAttached();
  await expect(page.locator("#strip-pane .unbend-image-status")).toBeHidden();
  // And the restored page goes on working: undo has nothing from before the reload, new edits are kept.
  await expect(page.locator("#undo")).toBeDisabled();
});

test("a session saved for another kind of map keeps the map's own view, and unknown tools and ids are ignored", async ({
  page,
}) => {
  await page.goto("/");
  await expect(page.locator("#targets-table tbody tr")).toHaveCount(5);
  const fresh = await state(page);
  // An edit, so there is a project to reopen, then a session that does not fit it.
  await page.locator("#model").selectOption("ling1978");
  await kept(page);
  // Under the project's own key (the sample made one's own by that edit).
  const key = await page.evaluate(
    () => (window as unknown as { unbend: { autosave: { key: string } } }).unbend.autosave.key,
  );
  await page.evaluate(
    (key) =>
      new Promise<void>((resolve, reject) => {
        const req = indexedDB.open("unbend");
        req.onsuccess = () => {
          const tx = req.result.transaction("sessions", "readwrite");
          tx.objectStore("sessions").put(
            {
              map: { centre: [70, -150], zoom: 5, kind: "geographic" },
              tool: "lasso",
              selected: ["nope", "A"],
              layers: { nonsense: true },
            },
            key,
          );
          tx.oncomplete = () => resolve();
          tx.onerror = () => reject(tx.error);
        };
      }),
    key,
  );
  await page.reload();
  await page.waitForFunction(() => "unbend" in window);
  await expect(page.locator("#model")).toHaveValue("ling1978");
  expect((await state(page)).map).toEqual(fresh.map);
  await expect(page.locator("#tool-select")).toHaveAttribute("aria-pressed", "true");
  await expect(page.locator('#controls-table tbody tr[data-id="A"]')).toHaveAttribute("aria-selected", "true");
  await expect(page.locator('#controls-table tbody tr[aria-selected="true"]')).toHaveCount(1);
});

test("undo walks back through a mixed sequence of edits (imports and deletions among them), redo forward again", async ({
  page,
}) => {
  await page.goto("/");
  await expect(page.locator("#targets-table tbody tr")).toHaveCount(5);
  await ownCopy(page);
  const states = [(await state(page)).project];
  const step = async (label: string, act: () => Promise<unknown>) => {
    await act();
    await expect
      .poll(async () => JSON.stringify((await state(page)).project), { message: label })
      .not.toBe(JSON.stringify(states.at(-1)));
    states.push((await state(page)).project);
  };
  const input = (id: string, name: string, text: string) =>
    page.locator(id).setInputFiles({ name, mimeType: "text/plain", buffer: Buffer.from(text) });
  await step("model", () => page.locator("#model").selectOption("ling1978"));
  await step("import controls", async () => {
    await page.locator("#data-menu summary").click();
    await input("#import-controls", "more.points", "mapX,mapY,sourceX,sourceY,enable\n21,0.7,14,-0.5,1\n");
  });
  await step("disable", () => page.getByLabel("use control B in the fit").uncheck());
  await step("delete a control", async () => {
    await page.locator('#controls-table tbody tr[data-id="D"]').click();
    await page.keyboard.press("Delete");
  });
  await step("add targets", () => input("#import-targets-add", "t.csv", "id,col,row\nz1,30,1\nz2,40,-2\n"));
  await step("delete a target", async () => {
    await page.locator('#targets-table tbody tr[data-id="z1"] td').first().click();
    await page.keyboard.press("Delete");
  });
  await step("replace the targets", () => input("#import-targets", "r.csv", "id,col,row\nr1,20,0\n"));
  await step("back to flightpath", () => page.locator("#model").selectOption("flightpath"));
  expect(states).toHaveLength(9);
  for (let i = states.length - 2; i >= 0; i--) {
    await page.locator("#undo").click();
    await expect.poll(async () => (await state(page)).project).toEqual(states[i]);
  }
  await expect(page.locator("#undo")).toBeDisabled();
  for (let i = 1; i < states.length; i++) {
    await page.keyboard.press("Control+Shift+z");
    await expect.poll(async () => (await state(page)).project).toEqual(states[i]);
  }
  await expect(page.locator("#redo")).toBeDisabled();
});

test("a browser without IndexedDB: the notice says images are not kept, and the project is still kept in localStorage", async ({
  page,
}) => {
  await page.addInitScript(() => {
    IDBFactory.prototype.open = () => {
      throw new DOMException("The operation is insecure.", "SecurityError");
    };
  });
  await page.goto("/");
  await expect(page.locator("#notice")).toContainText(
    "This browser's IndexedDB cannot be used (The operation is insecure.)",
  );
  await expect(page.locator("#notice")).toContainText("opened images are not kept across a reload");
  await page.locator("#model").selectOption("ling1978");
  await expect(page.locator("#autosave-status")).toBeHidden();
  await page.reload();
  await expect(page.locator("#notice")).toContainText("Reopened your autosaved project");
  await expect(page.locator("#model")).toHaveValue("ling1978");
});

test("a project file with its images embedded carries the strip image; opened elsewhere, the image is shown and kept there", async ({
  page,
}) => {
  await page.goto("/");
  await expect(page.locator("#targets-table tbody tr")).toHaveCount(5);
  const buf = png(60, 20, (c) => (c < 30 ? [250, 120, 0] : [0, 120, 250]));
  await page.locator("#open-strip-image").setInputFiles({ name: "film.png", mimeType: "image/png", buffer: buf });
  await expect(page.locator("#tool-status")).toContainText("Opened film.png");
  await kept(page);
  await page.locator("#data-menu summary").click();
  const [d] = await Promise.all([page.waitForEvent("download"), page.locator("#export-project-images").click()]);
  await expect(page.locator("#tool-status")).toContainText("Saved the project with its images");
  const text = readFileSync((await d.path())!, "utf8");
  // Version 2: the strip's image is the image of the project's one strip.
  const file = JSON.parse(text) as {
    version: number;
    project: { strips: { image: { src?: string; key?: string } }[] };
  };
  expect(file.version).toBe(2);
  expect(file.project.strips[0]!.image.key).toBeUndefined();
  expect(file.project.strips[0]!.image.src).toBe(`data:image/png;base64,${buf.toString("base64")}`);

  // Elsewhere: a browser with nothing kept (a fresh context) opens the file.
  const other = await page.context().browser()!.newContext();
  const there = await other.newPage();
  await there.goto(page.url());
  await expect(there.locator("#targets-table tbody tr")).toHaveCount(5);
  await there.locator("#data-menu summary").click();
  await there
    .locator("#import-project")
    .setInputFiles({ name: "moved.unbend.json", mimeType: "application/json", buffer: Buffer.from(text) });
  await expect(there.locator("#tool-status")).toContainText("Opened moved.unbend.json");
  await expect(there.locator("#strip-pane .unbend-image-layer canvas").first()).toBeAttached();
  // Moved into that browser's storage: the project holds a key, and a reload there draws it again.
  const key = await there.evaluate(
    () =>
      (window as unknown as { unbend: { history: { current: { strip: { image: { key?: string; src?: string } } } } } })
        .unbend.history.current.strip.image,
  );
  expect(key.key).toMatch(/^img-/);
  expect(key.src).toBeUndefined();
  await kept(there);
  await there.reload();
  await there.waitForFunction(() => "unbend" in window);
  await expect(there.locator("#strip-pane .unbend-image-layer canvas").first()).toBeAttached();
  await expect(there.locator("#strip-pane .unbend-image-status")).toBeHidden();
  await other.close();
});

test("a second tab's opening does not forget an image the first tab can still undo back to", async ({ page }) => {
  await page.goto("/");
  await expect(page.locator("#targets-table tbody tr")).toHaveCount(5);
  await page
    .locator("#open-strip-image")
    .setInputFiles({ name: "first.png", mimeType: "image/png", buffer: png(60, 20, () => [250, 120, 0]) });
  await expect(page.locator("#tool-status")).toContainText("Opened first.png");
  await kept(page);
  await page
    .locator("#open-strip-image")
    .setInputFiles({ name: "second.png", mimeType: "image/png", buffer: png(60, 20, () => [0, 120, 250]) });
  await expect(page.locator("#tool-status")).toContainText("Opened second.png");
  await kept(page);
  // Another tab of the same project opens (its opening cleans up the images the project no longer names).
  const tab = await page.context().newPage();
  await tab.goto(page.url());
  await tab.waitForFunction(() => "unbend" in window);
  await tab.waitForTimeout(1500);
  await tab.close();
  // The first tab undoes back to its first image, then reloads: that image is still kept.
  await page.locator("#undo").click();
  await expect
    .poll(() =>
      page.evaluate(
        () =>
          (window as unknown as { unbend: { history: { current: { strip: { image?: { name: string } } } } } }).unbend
            .history.current.strip.image?.name,
      ),
    )
    .toBe("first.png");
  await kept(page);
  await page.reload();
  await page.waitForFunction(() => "unbend" in window);
  await expect(page.locator("#strip-pane .unbend-image-layer canvas").first()).toBeAttached();
  await expect(page.locator("#strip-pane .unbend-image-status")).toBeHidden();
  // Alone now, the opening does forget the image no longer named (second.png).
  const images = () =>
    page.evaluate(
      () =>
        new Promise<number>((resolve) => {
          const req = indexedDB.open("unbend");
          req.onsuccess = () => {
            const keys = req.result.transaction("images").objectStore("images").getAllKeys();
            keys.onsuccess = () => {
              resolve(keys.result.length);
              req.result.close();
            };
          };
        }),
    );
  await expect.poll(images).toBe(1);
});

test("a tab left open does not overwrite what another tab saved since: it says so and offers the project file", async ({
  page,
}) => {
  await page.goto("/");
  await expect(page.locator("#targets-table tbody tr")).toHaveCount(5);
  // The rule is per project: the sample made one's own here, then opened in the other tab too.
  await ownCopy(page);
  await kept(page);
  const tab = await page.context().newPage();
  await tab.goto(page.url());
  await expect(tab.locator("#targets-table tbody tr")).toHaveCount(5);
  await tab.locator("#model").selectOption("ling1978");
  await kept(tab);
  await tab.close();
  await page.locator("#model").selectOption("affine");
  await expect(page.locator("#autosave-status")).toContainText("Another tab saved this project");
  await expect(page.locator("#autosave-export")).toBeVisible();
  await kept(page);
  await page.reload();
  await expect(page.locator("#model")).toHaveValue("ling1978");
});
