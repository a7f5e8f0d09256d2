import { readFileSync } from "node:fs";
import { IDBFactory } from "fake-indexeddb";
import { describe, expect, it } from "vitest";
import {
  Autosave,
  autosaveKey,
  copyName,
  distinctName,
  emptyProject,
  moveControl,
  ProjectShelf,
  projectNameProblem,
  readProject,
  renameProject,
  type Project,
} from "../../src/state";
import { readLing1978 } from "../../src/ui/sample";
import { Autosave as AutosaveV1, autosaveKey as slotV1 } from "./fixtures/autosave-v1";
import { MemoryStorage } from "./fixtures/memory-storage";

const ling: Project = readLing1978(
  readFileSync(new URL("../../public/samples/ling1978-table1.csv", import.meta.url), "utf8"),
).project;
const SAMPLES = [
  { id: "ling1978", name: "Ling 1978, Alaska" },
  { id: "chukchi", name: "Synthetic Chukchi strip" },
];
const withImage = (p: Project, key: string): Project => ({
  ...p,
  strip: { ...p.strip, image: { name: "film.png", width: 60, height: 20, key } },
});
const text = async (b: Blob | undefined) => (b ? await b.text() : undefined);

async function shelf(idb: IDBFactory | undefined = new IDBFactory(), ls = new MemoryStorage()) {
  return { s: await ProjectShelf.open(idb, ls, SAMPLES), idb, ls };
}

describe("the project list", () => {
  it("starts empty; a new project is listed with its name and times, and its autosave reads it back", async () => {
    const { s, idb, ls } = await shelf();
    expect(await s.list()).toEqual([]);
    const before = Date.now();
    const e = await s.create(emptyProject("Beaufort, strip 3"));
    expect(e).toMatchObject({ name: "Beaufort, strip 3" });
    expect(e.id).toMatch(/^p-[0-9a-f-]{36}$/);
    expect(e.created).toBeGreaterThanOrEqual(before);
    expect(e.modified).toBeGreaterThanOrEqual(e.created);
    expect(e.template).toBeUndefined();
    // Another page of the same browser sees it, and opens exactly the empty project.
    const other = await ProjectShelf.open(idb, ls, SAMPLES);
    expect((await other.list()).map((x) => x.name)).toEqual(["Beaufort, strip 3"]);
    const saved = await other.autosave(e).load();
    expect(saved.project).toEqual(emptyProject("Beaufort, strip 3"));
    expect((saved.project as Project).controls).toEqual([]);
    expect((saved.project as Project).targets).toEqual([]);
    expect((saved.project as Project).strip.image).toBeUndefined();
  });

  it("each project has its own autosave record: saving one never touches another, and its entry follows the name", async () => {
    const { s } = await shelf();
    const a = await s.create(emptyProject("A"));
    const b = await s.create(ling, "ling1978");
    const autosaveA = s.autosave(a);
    await autosaveA.load();
    autosaveA.saveProject(renameProject("A, renamed")(moveControl("x", "map", [1, 1])(emptyProject("A"))));
    await autosaveA.flushed();
    expect(((await s.autosave(b).load()).project as Project).name).toBe("Ling 1978, Alaska");
    const list = await s.list();
    expect(list.map((x) => x.name)).toEqual(["A, renamed", "Ling 1978, Alaska"]);
    expect(list[0]!.modified).toBeGreaterThan(a.modified);
    expect(list.find((x) => x.id === b.id)?.template).toBe("ling1978");
    expect(autosaveKey(a.id)).not.toBe(autosaveKey(b.id));
  });

  it("the two-tab rule holds per project: a tab overtaken on one project still saves another", async () => {
    const { s } = await shelf();
    const a = await s.create(emptyProject("A")),
      b = await s.create(emptyProject("B"));
    const tab1 = s.autosave(a),
      tab2 = s.autosave(a),
      tab1b = s.autosave(b);
    for (const t of [tab1, tab2, tab1b]) await t.load();
    const heard: (string | undefined)[] = [];
    tab1.onOutcome = (e) => heard.push(e?.message);
    tab2.saveProject(renameProject("A by tab 2")(emptyProject("A")));
    await tab2.flushed();
    tab1.saveProject(renameProject("A by tab 1")(emptyProject("A")));
    expect(heard.at(-1)).toMatch(/^another tab saved this project/);
    let refused: Error | undefined;
    tab1b.onOutcome = (e) => (refused = e);
    tab1b.saveProject(renameProject("B by tab 1")(emptyProject("B")));
    await tab1b.flushed();
    expect(refused).toBeUndefined();
    expect((await s.list()).map((x) => x.name).sort()).toEqual(["A by tab 2", "B by tab 1"]);
  });

  it("renames a project that is not open: its file and its entry", async () => {
    const { s } = await shelf();
    const e = await s.create(ling, "ling1978");
    await s.rename(e.id, "My Alaska");
    expect((await s.find(e.id))?.name).toBe("My Alaska");
    const p = (await s.autosave(e).load()).project as Project;
    expect(p).toEqual({ ...ling, name: "My Alaska" });
  });

  it("duplicates a project with its session and images; the copy lives on when the original is deleted", async () => {
    const { s } = await shelf();
    const e = await s.create(withImage(ling, "img-1"), "ling1978");
    const a = s.autosave(e);
    expect(await a.keepImage("img-1", new Blob(["film bytes"]))).toBeUndefined();
    a.saveSession({ tool: "pair", selected: ["B"] });
    await a.flushed();
    const copy = await s.duplicate(
      e.id,
      copyName(
        e.name,
        (await s.list()).map((x) => x.name),
      ),
    );
    expect(copy.name).toBe("Ling 1978, Alaska (copy)");
    expect(copy.id).not.toBe(e.id);
    expect(copy.template).toBe("ling1978");
    const b = s.autosave(copy);
    const saved = await b.load();
    expect(saved.project).toEqual({ ...withImage(ling, "img-1"), name: "Ling 1978, Alaska (copy)" });
    expect(saved.session).toEqual({ tool: "pair", selected: ["B"] });
    expect(await text(await b.image("img-1"))).toBe("film bytes");
    // Deleting and purging the original leaves the copy whole.
    await s.remove(e.id);
    expect(await s.purge()).toEqual([e.id]);
    expect(await text(await s.autosave(copy).image("img-1"))).toBe("film bytes");
    expect((await s.list()).map((x) => x.id)).toEqual([copy.id]);
  });

  it("a project opened from a file becomes one of its own, with its images, beside the project open before", async () => {
    const { s, idb, ls } = await shelf();
    const mine = await s.create(renameProject("Strip 14 geographic")(moveControl("C1", "map", [9, 9])(ling)));
    const before = (await s.autosave(mine).load()).project;
    const read = { ...ling, name: "Strip 12 (1975), Beaufort" };
    const opened = await s.adopt(read, async (p, autosave) => {
      expect(await autosave.keepImage("img-from-file", new Blob(["embedded bytes"]))).toBeUndefined();
      return withImage(p, "img-from-file");
    });
    expect(opened.id).not.toBe(mine.id);
    expect(opened.name).toBe("Strip 12 (1975), Beaufort");
    expect(opened.template).toBeUndefined();
    // Another page of the browser lists both and reads each as it was.
    const other = await ProjectShelf.open(idb, ls, SAMPLES);
    expect((await other.list()).map((x) => x.name).sort()).toEqual([
      "Strip 12 (1975), Beaufort",
      "Strip 14 geographic",
    ]);
    expect((await other.autosave(mine).load()).project).toEqual(before);
    const saved = other.autosave(opened);
    expect((await saved.load()).project).toEqual(withImage(read, "img-from-file"));
    expect(await text(await saved.image("img-from-file"))).toBe("embedded bytes");
  });

  it("a project from a file that cannot be kept leaves nothing behind: no entry, no image", async () => {
    const { s, idb } = await shelf();
    const mine = await s.create(emptyProject("Mine"));
    await expect(
      s.adopt(ling, async (_, autosave) => {
        await autosave.keepImage("img-half", new Blob(["half"]));
        throw new DOMException("The quota has been exceeded.", "QuotaExceededError");
      }),
    ).rejects.toThrow("quota");
    expect((await s.list()).map((x) => x.id)).toEqual([mine.id]);
    const db = await ProjectShelf.open(idb, undefined, SAMPLES);
    expect(await db.stores.db!.images.keys()).toEqual([]);
  });

  it("a deletion is undone until the purge (the next opening); the purge removes everything the project kept", async () => {
    const { s, idb, ls } = await shelf();
    const keep = await s.create(emptyProject("Keep"));
    const e = await s.create(withImage(ling, "img-9"), "ling1978");
    const a = s.autosave(e);
    await a.keepImage("img-9", new Blob(["nine"]));
    a.saveSession({ tool: "target" });
    await a.flushed();
    const gone = await s.remove(e.id);
    expect(gone.deleted).toBeGreaterThan(0);
    expect((await s.list()).map((x) => x.id)).toEqual([keep.id]);
    // Still all there: undo brings it back as it was.
    expect(await s.restore(e.id)).toBe(true);
    expect((await s.list()).map((x) => x.name).sort()).toEqual(["Keep", "Ling 1978, Alaska"]);
    expect((await s.find(e.id))?.deleted).toBeUndefined();
    // Deleted again; a purge that spares it (a page can still undo) keeps it; one that does not removes it.
    await s.remove(e.id);
    expect(await s.purge((id) => id === e.id)).toEqual([]);
    expect(await s.restore(e.id)).toBe(true);
    await s.remove(e.id);
    const next = await ProjectShelf.open(idb, ls, SAMPLES);
    expect(await next.purge()).toEqual([e.id]);
    expect(await next.restore(e.id)).toBe(false);
    expect(await next.find(e.id)).toBeUndefined();
    const after = next.autosave(e);
    expect(await after.load()).toEqual({ project: undefined, session: undefined });
    expect(await after.image("img-9")).toBeUndefined();
    expect([...ls.m.keys()].filter((k) => k.includes(e.id))).toEqual([]);
    expect((await next.list()).map((x) => x.id)).toEqual([keep.id]);
  });

  it("the purge drops kept images no project owns, but not those of a page that has not saved yet", async () => {
    const { s } = await shelf();
    const orphan = new Autosave(autosaveKey("p-orphan"), s.stores);
    const pending = new Autosave(autosaveKey("p-pending"), s.stores);
    await orphan.keepImage("img-o", new Blob(["o"]));
    await pending.keepImage("img-p", new Blob(["p"]));
    await s.purge((id) => id === "p-pending");
    expect(await orphan.image("img-o")).toBeUndefined();
    expect(await text(await pending.image("img-p"))).toBe("p");
  });

  it("without IndexedDB the list lives in localStorage: create, list, delete and purge", async () => {
    const ls = new MemoryStorage();
    const s = await ProjectShelf.open(undefined, ls, SAMPLES);
    expect(s.stores.unavailable).toBe("this browser has no IndexedDB");
    const e = await s.create(emptyProject("Offline"));
    const again = await ProjectShelf.open(undefined, ls, SAMPLES);
    expect((await again.list()).map((x) => x.name)).toEqual(["Offline"]);
    expect((await again.autosave(e).load()).project).toEqual(emptyProject("Offline"));
    await again.remove(e.id);
    expect(await again.list()).toEqual([]);
    await again.purge();
    expect(ls.m.size).toBe(0);
  });

  it("a browser that keeps nothing refuses a new project with the storage's reason", async () => {
    const ls = new MemoryStorage();
    ls.full = true;
    const s = await ProjectShelf.open(undefined, ls, SAMPLES);
    await expect(s.create(emptyProject("Nowhere"))).rejects.toThrow("full");
  });

  it("entries not of the shape written, or with no project saved, are not listed; the project is listed from its record", async () => {
    const { s, ls } = await shelf(undefined);
    const e = await s.create(emptyProject("Real name"));
    await s.stores.db!.meta.put(e.id, { id: e.id, name: 42 });
    ls.setItem("unbend:meta:__proto__", '{"id":"__proto__","name":"x","created":0,"modified":0}');
    const list = await s.list();
    expect(list.map((x) => [x.id, x.name])).toEqual([[e.id, "Real name"]]);
    await s.purge();
    expect(ls.getItem("unbend:meta:__proto__")).toBeNull();
  });
});

describe("the slots version 1 kept per sample", () => {
  it("open as a project of the person's, nothing lost: the file, its localStorage copy, the session and the images", async () => {
    const idb = new IDBFactory(),
      ls = new MemoryStorage();
    // Written by version 1's own autosave: database version 1, one slot per sample.
    const old = await AutosaveV1.open(slotV1("Ling 1978, Alaska"), idb, ls);
    const edited = withImage(moveControl("D", "map", [80, 2])(ling), "img-old");
    expect(await old.keepImage("img-old", new Blob(["old film"]))).toBeUndefined();
    old.saveSession({ tool: "pair", selected: ["D"], layers: { envelope: true } });
    old.saveProject(edited);
    await old.flushed();
    // The new page (database version 2) lists it, from the Ling sample, named as its file names it.
    const s = await ProjectShelf.open(idb, ls, SAMPLES);
    expect(s.stores.unavailable).toBeUndefined();
    const list = await s.list();
    expect(list).toHaveLength(1);
    expect(list[0]).toMatchObject({ id: "Ling 1978, Alaska", name: "Ling 1978, Alaska", template: "ling1978" });
    expect(list[0]!.created).toBeGreaterThan(0);
    const a = s.autosave(list[0]!);
    expect(a.key).toBe("unbend:project:Ling 1978, Alaska");
    const saved = await a.load();
    expect(saved.project).toEqual(edited);
    expect(saved.session).toEqual({ tool: "pair", selected: ["D"], layers: { envelope: true } });
    expect(await text(await a.image("img-old"))).toBe("old film");
    // Its entry is written now: the next listing needs no record read, and saves keep the one project.
    a.saveProject(renameProject("Alaska, my work")(edited));
    await a.flushed();
    const later = await (await ProjectShelf.open(idb, ls, SAMPLES)).list();
    expect(later.map((x) => [x.id, x.name, x.template])).toEqual([
      ["Ling 1978, Alaska", "Alaska, my work", "ling1978"],
    ]);
    // The purge leaves its images: the project owns them.
    await s.purge();
    expect(await text(await a.image("img-old"))).toBe("old film");
  });

  it("a slot in localStorage only (IndexedDB's write never finished) is listed too; an unusable one by its id", async () => {
    const idb = new IDBFactory(),
      ls = new MemoryStorage();
    ls.setItem("unbend:project:Synthetic Chukchi strip", JSON.stringify({ format: "nope" }));
    ls.setItem("unbend:project:Ling 1978, Alaska", (await import("../../src/state")).writeProject(ling));
    ls.setItem("unbend:project:Ling 1978, Alaska:stamp", "1700000000000");
    const list = await (await ProjectShelf.open(idb, ls, SAMPLES)).list();
    expect(list.map((x) => [x.id, x.name, x.template, x.modified])).toEqual([
      ["Ling 1978, Alaska", "Ling 1978, Alaska", "ling1978", 1700000000000],
      ["Synthetic Chukchi strip", "Synthetic Chukchi strip", "chukchi", 0],
    ]);
    expect(readProject(ls.getItem("unbend:project:Ling 1978, Alaska")!)).toEqual(ling);
  });
});

describe("project names", () => {
  it("a copy's name is new to the list", () => {
    expect(copyName("Beaufort", [])).toBe("Beaufort (copy)");
    expect(copyName("Beaufort", ["Beaufort (copy)", "Beaufort (copy 2)"])).toBe("Beaufort (copy 3)");
    expect(copyName("Beaufort (copy)", ["Beaufort (copy)"])).toBe("Beaufort (copy 2)");
    expect(copyName("x".repeat(200), []).length).toBeLessThanOrEqual(200);
  });
  it("a project opened from a file keeps its name where it is free, else takes the next (2), (3)", () => {
    expect(distinctName("Strip 12 (1975), Beaufort", ["Strip 14 geographic"])).toBe("Strip 12 (1975), Beaufort");
    expect(distinctName(" Beaufort ", ["Beaufort"])).toBe("Beaufort (2)");
    expect(distinctName("Beaufort", ["Beaufort", "Beaufort (2)", "Beaufort (3)"])).toBe("Beaufort (4)");
    const long = "x".repeat(200);
    const next = distinctName(long, [long]);
    expect(next).toMatch(/^x+ \(2\)$/);
    expect(next.length).toBeLessThanOrEqual(200);
  });
  it("a name is trimmed, never empty, at most 200 characters", () => {
    expect(projectNameProblem("  ")).toBe("A project needs a name.");
    expect(projectNameProblem("x".repeat(201))).toMatch(/at most 200/);
    expect(projectNameProblem(" Beaufort ")).toBeUndefined();
    const p = emptyProject("A");
    expect(renameProject("  B  ")(p).name).toBe("B");
    expect(renameProject("   ")(p)).toBe(p);
    expect(renameProject("A")(p)).toBe(p);
  });
});
