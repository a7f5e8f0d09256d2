import { describe, expect, it } from "vitest";
import { mapSetupProblem, rasterBoundsProblem, withBound, type MapSetup } from "../../src/state";

const raster = { name: "r.png", width: 40, height: 20, key: "img-1", bounds: [-170, 69, -160, 71] as const };
const geo: MapSetup = { kind: "geographic", crs: "", tiles: { url: "", attribution: "" }, raster };

describe("raster bounds", () => {
  it("take finite west < east within ±180 and south < north within web Mercator's ±85.05", () => {
    expect(rasterBoundsProblem([-170, 69, -160, 71])).toBeUndefined();
    expect(rasterBoundsProblem([-180, -85.05, 180, 85.05])).toBeUndefined();
  });
  it("name the bound at fault", () => {
    expect(rasterBoundsProblem([NaN, 69, -160, 71])).toMatchObject({
      bound: "west",
      message: expect.stringContaining("finite"),
    });
    expect(rasterBoundsProblem([-170, 69, Infinity, 71])?.bound).toBe("east");
    expect(rasterBoundsProblem([-170, 69, -160, 86])).toMatchObject({
      bound: "north",
      message: expect.stringContaining("±85.05"),
    });
    expect(rasterBoundsProblem([-170, -85.06, -160, 71])?.bound).toBe("south");
    expect(rasterBoundsProblem([-181, 69, -160, 71])?.bound).toBe("west");
    expect(rasterBoundsProblem([-160, 69, -160, 71])).toMatchObject({
      bound: "east",
      message: expect.stringContaining("east of the west"),
    });
    expect(rasterBoundsProblem([-170, 72, -160, 71])).toMatchObject({
      bound: "north",
      message: expect.stringContaining("north of the south"),
    });
    expect(rasterBoundsProblem([-170, 69, -160])?.bound).toBe("north");
  });
  it("withBound changes one bound, or says why not and leaves the setup alone", () => {
    const next = withBound(geo, "north", 72);
    expect(next).toMatchObject({ kind: "geographic", raster: { bounds: [-170, 69, -160, 72], key: "img-1" } });
    expect(withBound(geo, "north", 60)).toMatchObject({ bound: "north" });
    expect(geo.kind === "geographic" && geo.raster?.bounds).toEqual([-170, 69, -160, 71]);
    expect(withBound({ kind: "planar", kmPerUnit: 1, units: "m" }, "west", 0)).toMatchObject({
      message: expect.stringContaining("no map raster"),
    });
  });
  it("a map setup with bad raster bounds is refused as a whole", () => {
    const p = {
      name: "",
      model: "flightpath",
      strip: { line: { p0: [0, 0], p1: [1, 0], pixelSize: 1, mirrored: false } },
      map: geo,
      controls: [],
      targets: [],
    } as never;
    expect(mapSetupProblem(p, geo)).toBeUndefined();
    expect(mapSetupProblem(p, { ...geo, raster: { ...raster, bounds: [0, 10, 1, 5] } })).toContain(
      "north of the south",
    );
  });
});
