// Files saved before version 2 (written by main's writer at 5d939a2) open as a project of one strip with nothing lost.
import { readFileSync, readdirSync } from "node:fs";
import { IDBFactory } from "fake-indexeddb";
import { describe, expect, it } from "vitest";
import {
  Autosave,
  autosaveKey,
  currentStripId,
  readProject,
  readProjectFile,
  stripCount,
  writeProject,
  type Project,
} from "../../src/state";
import { MemoryStorage } from "./fixtures/memory-storage";

const dir = new URL("../fixtures/projects-v1/", import.meta.url);
const files = readdirSync(dir).filter((f) => f.endsWith(".json") && !f.endsWith(".read.json"));
const text = (f: string) => readFileSync(new URL(f, dir), "utf8");
/** What main's readProject made of the file. */
const before = (f: string) => JSON.parse(text(f.replace(/\.json$/, ".read.json")));

describe("project files of versions 0 and 1", () => {
  it("are all here: four version 1 files, one repaired, a version 0 autosave", () => {
    expect(files.sort()).toEqual([
      "chukchi-geographic.json",
      "chukchi-planar.json",
      "everything.json",
      "ling1978.json",
      "target-with-control-id.json",
      "v0-autosave.json",
    ]);
  });

  for (const f of files)
    it(`${f} reads as main read it, one strip without an id of its own, and again the same once saved as version 2`, () => {
      const read = readProjectFile(text(f));
      expect(read.version).toBe(f.startsWith("v0") ? 0 : 1);
      // JSON's numbers and main's: the same project, member for member.
      expect(JSON.parse(JSON.stringify(read.project))).toEqual(before(f));
      expect(stripCount(read.project)).toBe(1);
      expect(read.project.strip.id).toBeUndefined();
      expect(currentStripId(read.project)).toBe("S1");
      const saved = writeProject(read.project);
      expect(JSON.parse(saved)).toMatchObject({ format: "unbend-project", version: 2 });
      expect(JSON.parse(saved).project.strips).toHaveLength(1);
      expect(readProject(saved)).toEqual(read.project);
    });

  it("says which ids were repaired on opening (a target named as a control), and none where nothing was", () => {
    expect(readProjectFile(text("target-with-control-id.json")).repaired).toEqual([
      "target A was renamed A_2, as a control has the id A (one id, one point)",
    ]);
    expect(readProjectFile(text("v0-autosave.json")).repaired).toEqual([
      "target A was renamed A_1, as a control has the id A (one id, one point)",
    ]);
    for (const f of ["ling1978.json", "chukchi-planar.json", "everything.json"])
      expect(readProjectFile(text(f)).repaired, f).toEqual([]);
    // Once saved, the file needs no repair.
    const p = readProject(text("target-with-control-id.json"));
    expect(readProjectFile(writeProject(p)).repaired).toEqual([]);
  });

  it("an autosave record written by main's autosave (the version 1 file) reopens, and the next save writes version 2", async () => {
    const idb = new IDBFactory(),
      ls = new MemoryStorage();
    const key = autosaveKey("p-old");
    // What main's Autosave.saveProject left: the file in localStorage with its stamp, and the record.
    ls.setItem(key, text("everything.json"));
    ls.setItem(`${key}:stamp`, "1000");
    const a = await Autosave.open(key, idb, ls);
    const loaded = await a.load();
    expect(JSON.parse(JSON.stringify(loaded.project))).toEqual(before("everything.json"));
    a.saveProject(loaded.project as Project);
    await a.flushed();
    expect(JSON.parse(ls.getItem(key)!).version).toBe(2);
    const again = await (await Autosave.open(key, idb, ls)).load();
    expect(again.project).toEqual(loaded.project);
  });
});
