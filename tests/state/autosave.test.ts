import { readFileSync } from "node:fs";
import { IDBFactory } from "fake-indexeddb";
import { describe, expect, it } from "vitest";
import {
  Autosave,
  autosaveKey,
  imageKeysOf,
  moveControl,
  readSession,
  writeProject,
  type Project,
} from "../../src/state";
import { readLing1978 } from "../../src/ui/sample";
import { MemoryStorage } from "./fixtures/memory-storage";
import { fullFactory, refusing } from "./fixtures/refusing";

const project: Project = readLing1978(
  readFileSync(new URL("../../public/samples/ling1978-table1.csv", import.meta.url), "utf8"),
).project;
const KEY = autosaveKey("Ling 1978, Alaska");

const moved = (p: Project, dx: number) =>
  moveControl(p.controls[1]!.id, "map", [p.controls[1]!.map[0] + dx, p.controls[1]!.map[1]])(p);

describe("autosave", () => {
  it("keeps the latest project and session in IndexedDB and reads them back exactly", async () => {
    const idb = new IDBFactory(),
      ls = new MemoryStorage();
    const a = await Autosave.open(KEY, idb, ls);
    expect(a.unavailable).toBeUndefined();
    expect(await a.load()).toEqual({ project: undefined, session: undefined });
    const outcomes: (Error | undefined)[] = [];
    a.onOutcome = (e) => outcomes.push(e);
    // Many saves in a row: each is kept in order, and the last one is what reopens.
    let p = project;
    for (let i = 1; i <= 20; i++) a.saveProject((p = moved(p, 0.125 * i)));
    const session = {
      strip: { centre: [-12.5, 40] as const, zoom: 2 },
      map: { centre: [3, 4] as const, zoom: 1.5, kind: "planar" as const },
      tool: "pair",
      selected: ["B", "T3"],
      layers: { envelope: true },
    };
    a.saveSession(session);
    await a.flushed();
    expect(outcomes.length).toBeGreaterThan(0);
    expect(outcomes.every((e) => e === undefined)).toBe(true);
    // A new page: only IndexedDB (localStorage cleared) still gives the last project.
    ls.clear();
    const b = await (await Autosave.open(KEY, idb, ls)).load();
    expect(b.project).toEqual(p);
    expect(b.project).not.toEqual(project);
    expect(b.session).toEqual(session);
  });

  it("a tab closed before IndexedDB's write finished loses nothing: localStorage's newer copy wins", async () => {
    const idb = new IDBFactory(),
      ls = new MemoryStorage();
    const a = await Autosave.open(KEY, idb, ls);
    a.saveProject(moved(project, 1));
    await a.flushed();
    const last = moved(project, 2);
    a.saveProject(last); // no flush: as if the page went away now
    const b = await (await Autosave.open(KEY, idb, ls)).load();
    expect(b.project).toEqual(last);
  });

  it("an older copy in localStorage (an earlier version's autosave, no stamp) does not win over IndexedDB", async () => {
    const idb = new IDBFactory(),
      ls = new MemoryStorage();
    const a = await Autosave.open(KEY, idb, ls);
    const newer = moved(project, 3);
    a.saveProject(newer);
    await a.flushed();
    ls.m.set(KEY, writeProject(project));
    ls.m.delete(`${KEY}:stamp`);
    expect((await (await Autosave.open(KEY, idb, ls)).load()).project).toEqual(newer);
    // And with IndexedDB empty, that old copy is read (upgrading from localStorage-only saves).
    expect((await (await Autosave.open(KEY, new IDBFactory(), ls)).load()).project).toEqual(project);
  });

  it("a saved project IndexedDB cannot read back is an Error, not 'nothing saved' (so the images it names are not forgotten)", async () => {
    const idb = new IDBFactory();
    const a = await Autosave.open(KEY, idb, undefined);
    a.saveProject(moved(project, 1));
    a.saveSession({ tool: "pair" });
    await a.flushed();
    // Reading the session fails: the project is still read.
    const s = await (await Autosave.open(KEY, refusing("get", "sessions", idb), undefined)).load();
    expect(s.project).toEqual(moved(project, 1));
    // Reading the project fails (and there is no localStorage copy): not the same as none saved.
    const r = await (await Autosave.open(KEY, refusing("get", "projects", idb), undefined)).load();
    expect(r.project).toBeInstanceOf(Error);
  });

  it("a saved project that cannot be used is set aside, not overwritten by the next save, and its images are not forgotten", async () => {
    const idb = new IDBFactory(),
      ls = new MemoryStorage();
    // As a newer version of the app might have written it: not readable here, but a person's work.
    const theirs =
      '{"format":"unbend-project","version":99,"project":{"strip":{"image":{"name":"s.png","key":"img-theirs"}}}}';
    const a = await Autosave.open(KEY, idb, ls);
    await a.keepImage("img-theirs", new Blob(["film"]));
    ls.m.set(KEY, theirs);
    ls.m.set(`${KEY}:stamp`, String(Date.now()));
    expect((await a.load()).project).toBeInstanceOf(Error);
    // The sample opens instead, and the person edits it: the edit is saved...
    a.saveProject(moved(project, 1));
    await a.flushed();
    const b = await Autosave.open(KEY, idb, ls);
    expect((await b.load()).project).toEqual(moved(project, 1));
    // ...but the unusable file is still there, and the next opening's clean-up keeps its image.
    expect(await b.setAside()).toBe(theirs);
    expect(await b.forgetImagesBut(imageKeysOf(moved(project, 1)))).toBe(0);
    expect(await b.image("img-theirs")).toBeInstanceOf(Blob);
  });

  it("a tab left open does not overwrite what another tab saved since: it stops autosaving and says why", async () => {
    const idb = new IDBFactory(),
      ls = new MemoryStorage();
    const first = await Autosave.open(KEY, idb, ls),
      second = await Autosave.open(KEY, idb, ls);
    await first.load();
    await second.load();
    const outcomes: (Error | undefined)[] = [];
    first.onOutcome = (e) => outcomes.push(e);
    second.saveProject(moved(project, 2)); // the newer tab's work
    await second.flushed();
    first.saveProject(moved(project, 1)); // the older tab, touched again
    await first.flushed();
    expect(outcomes.at(-1)?.message).toMatch(/another tab/);
    expect((await (await Autosave.open(KEY, idb, ls)).load()).project).toEqual(moved(project, 2));
    // The newer tab goes on saving.
    second.saveProject(moved(project, 3));
    await second.flushed();
    expect((await (await Autosave.open(KEY, idb, ls)).load()).project).toEqual(moved(project, 3));
  });

  it("says when neither copy could be kept, and recovers once storage takes writes again", async () => {
    const ls = new MemoryStorage();
    ls.full = true;
    const a = await Autosave.open(KEY, fullFactory(), ls);
    const outcomes: (Error | undefined)[] = [];
    a.onOutcome = (e) => outcomes.push(e);
    a.saveProject(moved(project, 1));
    await a.flushed();
    expect(outcomes.at(-1)?.name).toBe("QuotaExceededError");
    // IndexedDB full but localStorage taking it: kept, so no warning.
    ls.full = false;
    a.saveProject(moved(project, 2));
    await a.flushed();
    expect(outcomes.at(-1)).toBeUndefined();
  });

  it("without IndexedDB keeps the project in localStorage and says why images are not kept", async () => {
    const ls = new MemoryStorage();
    const a = await Autosave.open(KEY, undefined, ls);
    expect(a.unavailable).toMatch(/no IndexedDB/);
    const outcomes: (Error | undefined)[] = [];
    a.onOutcome = (e) => outcomes.push(e);
    a.saveProject(moved(project, 1));
    expect(outcomes).toEqual([undefined]);
    expect((await (await Autosave.open(KEY, undefined, ls)).load()).project).toEqual(moved(project, 1));
    expect(await a.keepImage("img-1", new Blob(["x"]))).toBeInstanceOf(Error);
    ls.full = true;
    a.saveProject(moved(project, 2));
    expect(outcomes.at(-1)?.name).toBe("QuotaExceededError");
  });

  it("a saved project that cannot be used comes back as an Error; a malformed session as none", async () => {
    const idb = new IDBFactory(),
      ls = new MemoryStorage();
    ls.m.set(KEY, '{"version":1,"project":{"model":"flightpath"}}');
    const a = await Autosave.open(KEY, idb, ls);
    a.saveSession({ tool: "pair" });
    await a.flushed();
    const r = await a.load();
    expect(r.project).toBeInstanceOf(Error);
    expect(r.session).toEqual({ tool: "pair" });
    // A record of the wrong shape in IndexedDB (another program's, a damaged disk) is reported too.
    const db = await new Promise<IDBDatabase>((resolve) => {
      const req = idb.open("unbend");
      req.onsuccess = () => resolve(req.result);
    });
    await new Promise<void>((resolve) => {
      const tx = db.transaction("projects", "readwrite");
      tx.objectStore("projects").put({ stamp: Date.now() + 1e6, file: { not: "text" } }, KEY);
      tx.oncomplete = () => resolve();
    });
    db.close();
    const odd = await (await Autosave.open(KEY, idb, ls)).load();
    expect(odd.project).toBeInstanceOf(Error);
    expect((odd.project as Error).message).toMatch(/not a project file/);
    expect(readSession({ strip: { centre: [1, "2"], zoom: 1 } })).toBeUndefined();
    expect(readSession({ map: { centre: [1, 2], zoom: 1, kind: "globe" } })).toBeUndefined();
    expect(readSession({ selected: "B" })).toBeUndefined();
    expect(readSession(null)).toBeUndefined();
    expect(readSession({ strip: { centre: [1, 2], zoom: Infinity } })).toBeUndefined();
    // The strips hidden on the map: ids, as a strip's may be (MAX_ID characters).
    expect(readSession({ hiddenStrips: ["B", "pass 2"] })).toEqual({ hiddenStrips: ["B", "pass 2"] });
    expect(readSession({ hiddenStrips: "B" })).toBeUndefined();
    expect(readSession({ hiddenStrips: ["x".repeat(65)] })).toBeUndefined();
  });

  it("keeps images by key, per sample, and forgets only this sample's images the project no longer names", async () => {
    const idb = new IDBFactory();
    const a = await Autosave.open(KEY, idb, undefined),
      other = await Autosave.open(autosaveKey("Synthetic Chukchi strip"), idb, undefined);
    const bytes = new Uint8Array([137, 80, 78, 71, 1, 2, 3]);
    expect(await a.keepImage("img-a", new Blob([bytes], { type: "image/png" }))).toBeUndefined();
    expect(await a.keepImage("img-old", new Blob(["old"]))).toBeUndefined();
    expect(await other.keepImage("img-old", new Blob(["theirs"]))).toBeUndefined();
    const back = await a.image("img-a");
    expect(back).toBeInstanceOf(Blob);
    expect(new Uint8Array(await back!.arrayBuffer())).toEqual(bytes);
    expect(back!.type).toBe("image/png");
    expect(await a.image("img-missing")).toBeUndefined();

    const p: Project = {
      ...project,
      strip: { ...project.strip, image: { name: "a.png", width: 4, height: 2, key: "img-a" } },
    };
    expect(imageKeysOf(p)).toEqual(new Set(["img-a"]));
    expect(await a.forgetImagesBut(imageKeysOf(p))).toBe(1);
    expect(await a.image("img-old")).toBeUndefined();
    expect(await a.image("img-a")).toBeInstanceOf(Blob);
    expect(await (await other.image("img-old"))?.text()).toBe("theirs");
  });

  it("names the images a project holds: strip, planar map image, geographic raster; not bundled ones", () => {
    const strip = { name: "s.png", width: 1, height: 1, key: "img-s" };
    expect(imageKeysOf(project)).toEqual(new Set());
    expect(
      imageKeysOf({
        ...project,
        strip: { ...project.strip, image: { name: "x", width: 1, height: 1, src: "samples/x.png" } },
      }),
    ).toEqual(new Set());
    const planar = {
      ...project,
      strip: { ...project.strip, image: strip },
      map: {
        kind: "planar" as const,
        kmPerUnit: 1,
        units: "km",
        image: { name: "m", width: 1, height: 1, key: "img-m", world: [1, 0, 0, -1, 0, 0] as const },
      },
    };
    expect(imageKeysOf(planar)).toEqual(new Set(["img-s", "img-m"]));
    const geo: Project = {
      ...project,
      map: {
        kind: "geographic",
        crs: "",
        tiles: { url: "", attribution: "" },
        raster: { name: "r", width: 1, height: 1, key: "img-r", bounds: [0, 0, 1, 1] },
      },
    };
    expect(imageKeysOf(geo)).toEqual(new Set(["img-r"]));
  });
});
