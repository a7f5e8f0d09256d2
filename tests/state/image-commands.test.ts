import { describe, expect, it } from "vitest";
import { emptyProject, History, keepsLine, openStripImage, type Project } from "../../src/state";

const base: Project = {
  name: "p",
  model: "flightpath",
  strip: { line: { p0: [10, 500], p1: [2400, 520], mirrored: true, pixelAlong: 0.05, pixelAcross: 0.04 } },
  map: { kind: "planar", kmPerUnit: 1, units: "km" },
  controls: [{ id: "C1", strip: [150, 464], map: [5, 6], enabled: true }],
  targets: [],
};

describe("openStripImage", () => {
  it("keeps a flight line that lies on the new image, and the controls", () => {
    const p = openStripImage({ name: "a.tif", width: 2500, height: 1000, key: "k1" })(base);
    expect(p.strip.line).toBe(base.strip.line);
    expect(p.strip.image).toEqual({ name: "a.tif", width: 2500, height: 1000, key: "k1" });
    expect(p.controls).toBe(base.controls);
  });
  it("lays the line along the middle row when the old one does not fit, keeping film and pixel sizes", () => {
    const p = openStripImage({ name: "b.png", width: 800, height: 300, key: "k2" })(base);
    expect(p.strip.line).toEqual({ p0: [0, 150], p1: [800, 150], mirrored: true, pixelAlong: 0.05, pixelAcross: 0.04 });
  });
  it("is undoable back to the exact project", () => {
    const h = new History(base);
    h.run("open b.png", openStripImage({ name: "b.png", width: 800, height: 300, key: "k2" }));
    h.undo();
    expect(h.current).toBe(base);
  });
  it("in a new project (no image, no points) the placeholder line gives way to the middle row, though it lies on the image", () => {
    const fresh = emptyProject("mine");
    const image = { name: "film.png", width: 120, height: 40, key: "k3" };
    expect(keepsLine(fresh, image)).toBe(false);
    expect(openStripImage(image)(fresh).strip.line).toMatchObject({ p0: [0, 20], p1: [120, 20] });
    // Once an image is there, a second one that the line lies on keeps it.
    const opened = openStripImage(image)(fresh);
    expect(keepsLine(opened, image)).toBe(true);
  });
});
