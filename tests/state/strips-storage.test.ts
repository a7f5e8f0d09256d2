// A project of many strips through the autosave and the projects list: exact, images of every strip kept, nothing lost.
import { readFileSync } from "node:fs";
import { IDBFactory } from "fake-indexeddb";
import { describe, expect, it } from "vitest";
import {
  Autosave,
  ProjectShelf,
  addStrip,
  autosaveKey,
  chooseStrip,
  imageKeysOf,
  moveControl,
  readProject,
  stripsOf,
  writeProject,
  type Project,
  type Strip,
} from "../../src/state";
import { MemoryStorage } from "./fixtures/memory-storage";
import { fullFactory } from "./fixtures/refusing";

const chukchi = readProject(
  readFileSync(new URL("../../public/samples/chukchi/project.json", import.meta.url), "utf8"),
);
const KEY = autosaveKey("p-strips");
const image = (key: string) => ({ name: `${key}.png`, width: 2500, height: 1000, key });

/** Three strips, each with an image kept in the browser, the middle one current. */
function threeStrips(): Project {
  const strip = (id: string, dx: number): Strip => ({
    model: "flightpath",
    strip: { ...chukchi.strip, id, name: `pass ${id}`, image: image(`img-${id}`) },
    controls: chukchi.controls.map((c) => ({ ...c, strip: [c.strip[0] + dx, c.strip[1]] as const })),
    targets: chukchi.targets.slice(0, 3).map((t, i) => ({ ...t, floe: `F${i + 1}` })),
  });
  const first = { ...chukchi, strip: { ...chukchi.strip, image: image("img-S1") } };
  return chooseStrip("B")(addStrip(strip("C", 20))(addStrip(strip("B", 10))(first)));
}

describe("many strips in the browser's storage", () => {
  it("the autosave keeps every strip exactly, and forgets no strip's image", async () => {
    const idb = new IDBFactory(),
      ls = new MemoryStorage();
    const a = await Autosave.open(KEY, idb, ls);
    for (const id of ["img-S1", "img-B", "img-C", "img-gone"]) await a.keepImage(id, new Blob([id]));
    const p = threeStrips();
    expect(imageKeysOf(p)).toEqual(new Set(["img-S1", "img-B", "img-C"]));
    a.saveProject(moveControl("C2", "map", [1, 1])(p));
    await a.flushed();
    const b = await Autosave.open(KEY, idb, ls);
    const back = (await b.load()).project as Project;
    expect(back).toEqual(moveControl("C2", "map", [1, 1])(p));
    expect(await b.forgetImagesBut(imageKeysOf(back))).toBe(1);
    for (const id of ["img-S1", "img-B", "img-C"]) expect(await (await b.image(id))?.text()).toBe(id);
    // localStorage's copy alone (IndexedDB's write never finished) holds all of it too.
    expect(readProject(ls.getItem(KEY)!)).toEqual(back);
  });

  it("a full disk loses nothing: the last project kept is still whole, and the save says why it failed", async () => {
    const ls = new MemoryStorage(),
      idb = new IDBFactory();
    const a = await Autosave.open(KEY, idb, ls);
    const p = threeStrips();
    a.saveProject(p);
    await a.flushed();
    ls.full = true;
    const full = await Autosave.open(KEY, fullFactory(), ls);
    await full.load();
    const outcomes: (Error | undefined)[] = [];
    full.onOutcome = (e) => outcomes.push(e);
    full.saveProject(addStrip()(p));
    await full.flushed();
    expect(outcomes.at(-1)?.name).toBe("QuotaExceededError");
    ls.full = false;
    expect((await (await Autosave.open(KEY, idb, ls)).load()).project).toEqual(p);
  });

  it("a saved file of many strips that cannot be used is set aside, with every strip's image", async () => {
    const idb = new IDBFactory(),
      ls = new MemoryStorage();
    const a = await Autosave.open(KEY, idb, ls);
    for (const id of ["img-S1", "img-B", "img-C"]) await a.keepImage(id, new Blob([id]));
    const d = JSON.parse(writeProject(threeStrips()));
    d.project.strips[2].id = "B"; // two strips with one id
    const bad = JSON.stringify(d);
    ls.setItem(KEY, bad);
    ls.setItem(`${KEY}:stamp`, String(Date.now()));
    const saved = await a.load();
    expect((saved.project as Error).message).toBe("project.strips[2].id: 'B' is used twice");
    a.saveProject(chukchi);
    await a.flushed();
    const b = await Autosave.open(KEY, idb, ls);
    expect(await b.setAside()).toBe(bad);
    expect(await b.forgetImagesBut(imageKeysOf(chukchi))).toBe(0);
  });

  it("says which ids it repaired on opening", async () => {
    const ls = new MemoryStorage();
    const d = JSON.parse(writeProject(threeStrips()));
    d.project.strips[1].targets[0].id = "C1";
    ls.setItem(KEY, JSON.stringify(d));
    const saved = await (await Autosave.open(KEY, undefined, ls)).load();
    expect(saved.repaired).toEqual([
      "on strip B, target C1 was renamed C1_1, as a control has the id C1 (one id, one point)",
    ]);
    expect((saved.project as Project).targets[0]!.id).toBe("C1_1");
    expect((await (await Autosave.open(KEY, undefined, new MemoryStorage())).load()).repaired).toBeUndefined();
  });

  it("duplicating a project copies its strips and every strip's image", async () => {
    const s = await ProjectShelf.open(new IDBFactory(), new MemoryStorage(), []);
    const p = threeStrips();
    const e = await s.create(p);
    const a = s.autosave(e);
    for (const id of ["img-S1", "img-B", "img-C"]) await a.keepImage(id, new Blob([id]));
    await a.flushed();
    const copy = await s.duplicate(e.id, "copy");
    const b = s.autosave(copy);
    const back = (await b.load()).project as Project;
    expect(back).toEqual({ ...p, name: "copy" });
    expect(stripsOf(back)).toHaveLength(3);
    for (const id of ["img-S1", "img-B", "img-C"]) expect(await (await b.image(id))?.text()).toBe(id);
  });
});
