import { describe, expect, it, vi } from "vitest";

/**
 * The CRS field's check before proj4 has loaded (the app fetches it on demand): a proj string
 * that reads right is "loading", said plainly, not a problem; checked to the end once proj4 is
 * here. tests/setup.ts loads proj4 for every test, so these take fresh copies of the modules.
 */
async function fresh() {
  vi.resetModules();
  const crs = await import("../../src/crs");
  const state = await import("../../src/state/map-setup");
  return { crs, state };
}

const STERE = "+proj=stere +lat_0=90 +lat_ts=70 +lon_0=-45 +datum=WGS84 +units=m +no_defs";

describe("a CRS checked while the projection library loads", () => {
  it("a proj string is not judged yet: a neutral note, no 'not loaded' problem; checked once proj4 is here", async () => {
    const { crs, state } = await fresh();
    expect(crs.projectionsLoaded()).toBe(false);
    const loading = state.checkCrs(STERE);
    expect(loading.kind).toBe("loading");
    expect(loading.kind === "loading" && loading.note).toBe(
      "the projection library is loading; this CRS is checked once it is here",
    );
    expect(JSON.stringify(loading)).not.toMatch(/not loaded|loadProjections|could not be read/);
    // A bad datum cannot be told from a good one without proj4: loading too, not wrong.
    expect(state.checkCrs("+proj=stere +lat_0=90 +datum=nonesuch").kind).toBe("loading");
    // What needs no proj4 is judged at once, good or bad.
    expect(state.checkCrs("EPSG:3413")).toEqual({ kind: "ok" });
    expect(state.checkCrs("")).toEqual({ kind: "ok" });
    expect(state.checkCrs("EPSG:4326").kind).toBe("bad");
    expect(state.checkCrs("+proj=longlat +datum=WGS84").kind).toBe("bad");
    expect(state.checkCrs("Mercator").kind).toBe("bad");
    // A setup cannot be taken while its CRS is unchecked (crsProblem refuses it, in the same words).
    expect(state.crsProblem(STERE)).toBe("the projection library is loading; this CRS is checked once it is here");

    await crs.loadProjections();
    expect(state.checkCrs(STERE)).toEqual({ kind: "ok" });
    expect(state.crsProblem(STERE)).toBeUndefined();
    const bad = state.checkCrs("+proj=stere +lat_0=90 +datum=nonesuch");
    expect(bad).toEqual({
      kind: "bad",
      problem: "the proj string is not right: +datum=nonesuch is not a datum proj4 knows",
    });
  });

  it("the projection in use says it waits for the library, not that the CRS is wrong", async () => {
    const { state } = await fresh();
    const map = { kind: "geographic", crs: STERE, tiles: { url: "", attribution: "" } } as const;
    const p = { map, controls: [], targets: [] } as unknown as Parameters<typeof state.projectionInUse>[0];
    expect(state.projectionInUse(p)).toBe(`${STERE} (checked once the projection library has loaded)`);
  });
});

/** A project file on a geographic map in `crs`, read by fresh modules (proj4 not loaded). */
async function freshReader() {
  vi.resetModules();
  const crs = await import("../../src/crs");
  const file = await import("../../src/state");
  const { emptyProject } = await import("../../src/state/new-project");
  const text = (c: string) =>
    file.writeProject(emptyProject("Polar", { kind: "geographic", crs: c, tiles: { url: "", attribution: "" } }));
  return { crs, file, text };
}

describe("a project file read while the projection library loads", () => {
  it("a proj string as its CRS: readProjectFileLoading says it waits, loads proj4 and reads the file", async () => {
    const { crs, file, text } = await freshReader();
    // The reader that cannot wait puts the CRS off, as before.
    expect(() => file.readProjectFile(text(STERE))).toThrow(/project\.map\.crs: the projection library is loading/);
    const waiting = vi.fn();
    const read = await file.readProjectFileLoading(text(STERE), waiting);
    expect(waiting).toHaveBeenCalledTimes(1);
    expect(read.project.map).toEqual({ kind: "geographic", crs: STERE, tiles: { url: "", attribution: "" } });
    expect(crs.projectionsLoaded()).toBe(true);
  });

  it("checks the CRS to the end once proj4 is here: a bad datum is refused with its line", async () => {
    const { file, text } = await freshReader();
    const bad = text("+proj=stere +lat_0=90 +datum=nonesuch");
    await expect(file.readProjectFileLoading(bad)).rejects.toMatchObject({
      path: "project.map.crs",
      what: "the proj string is not right: +datum=nonesuch is not a datum proj4 knows",
      line: bad.split("\n").findIndex((l) => l.includes('"crs"')) + 1,
    });
  });

  it("waits for nothing when the CRS needs no proj4 to be read (EPSG code, none)", async () => {
    const { crs, file, text } = await freshReader();
    const waiting = vi.fn();
    expect((await file.readProjectFileLoading(text("EPSG:3413"), waiting)).project.map).toMatchObject({
      crs: "EPSG:3413",
    });
    expect((await file.readProjectFileLoading(text(""), waiting)).project.name).toBe("Polar");
    expect(waiting).not.toHaveBeenCalled();
    expect(crs.projectionsLoaded()).toBe(false);
  });

  it("proj4 that cannot be loaded: ProjectionsUnavailable, saying why", async () => {
    vi.doMock("proj4", () => {
      throw new Error("Failed to fetch dynamically imported module");
    });
    try {
      const { file, text } = await freshReader();
      const read = file.readProjectFileLoading(text(STERE));
      await expect(read).rejects.toBeInstanceOf(file.ProjectionsUnavailable);
      await expect(read).rejects.toThrow(
        "its map's CRS is a proj string, which is read through the projection library, and the library could not be loaded (",
      );
    } finally {
      vi.doUnmock("proj4");
    }
  });
});
