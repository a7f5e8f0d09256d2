import { describe, expect, it } from "vitest";
import { fitWorld, imageCorners, imageToMap, mapToImage, similarityWorld, type World } from "../../src/crs";

const near = (a: readonly number[], b: readonly number[], tol: number) =>
  a.forEach((v, i) => expect(Math.abs(v - b[i]!), `component ${i}: ${v} vs ${b[i]}`).toBeLessThanOrEqual(tol));

/** A known north-up-ish placement turned 30 degrees, 0.25 units a pixel, rows down, Y up. */
function rotated(deg: number, size: number, C: number, F: number): World {
  const c = Math.cos((deg * Math.PI) / 180) * size,
    s = Math.sin((deg * Math.PI) / 180) * size;
  // X = c u + s v..., Y = s u - c v: a rotation of (u, -v).
  return [c, s, s, -c, C, F];
}

describe("imageToMap / mapToImage", () => {
  it("puts pixel (0,0)'s centre at C, F", () => {
    expect(imageToMap([0.1, 0, 0, -0.1, -15.95, 114.95], 0.5, 0.5)).toEqual([-15.95, 114.95]);
  });
  it("round-trips with shear and rotation terms", () => {
    const w: World = [0.3, -0.05, 0.12, -0.28, 1000, 2000];
    for (const [u, v] of [
      [0, 0],
      [10.5, 3.25],
      [-7, 900],
    ] as const)
      near(mapToImage(w, ...imageToMap(w, u, v)), [u, v], 1e-9);
  });
});

describe("imageCorners", () => {
  it("puts the corners half a pixel out from the corner pixels' centres", () => {
    // 0.1 units a pixel, north up; pixel (0, 0)'s centre at (-15.95, 114.95): the image covers X -16..-15, Y 114.5..115.
    const corners = imageCorners([0.1, 0, 0, -0.1, -15.95, 114.95], 10, 5);
    [
      [-16, 115],
      [-15, 115],
      [-16, 114.5],
      [-15, 114.5],
    ].forEach((c, i) => near(corners[i]!, c, 1e-12));
  });
  it("follows a rotated placement to each corner, and back", () => {
    const w: World = [0.3, -0.05, 0.12, -0.28, 1000, 2000];
    const corners = imageCorners(w, 640, 480);
    [
      [0, 0],
      [640, 0],
      [0, 480],
      [640, 480],
    ].forEach((uv, i) => near(mapToImage(w, ...corners[i]!), uv, 1e-9));
  });
});

describe("similarityWorld", () => {
  it("recovers a known rotated similarity from two of its points", () => {
    const truth = rotated(30, 0.25, 512.5, -88);
    const p = { image: [12.5, 40] as const, map: imageToMap(truth, 12.5, 40) };
    const q = { image: [900, 1210.75] as const, map: imageToMap(truth, 900, 1210.75) };
    const w = similarityWorld(p, q);
    near(w, truth, 1e-9);
    // and so every other pixel lands where the known placement puts it
    near(imageToMap(w, 333, 77), imageToMap(truth, 333, 77), 1e-9);
  });
  it("gives the documented example", () => {
    near(
      similarityWorld({ image: [0, 0], map: [10, 20] }, { image: [100, 0], map: [20, 20] }),
      [0.1, 0, 0, -0.1, 10.05, 19.95],
      1e-12,
    );
  });
  it("refuses two points on the same pixel, or on the same map point", () => {
    expect(() => similarityWorld({ image: [5, 5], map: [0, 0] }, { image: [5, 5], map: [1, 1] })).toThrow("same pixel");
    expect(() => similarityWorld({ image: [5, 5], map: [0, 0] }, { image: [6, 5], map: [0, 0] })).toThrow(
      "map points are the same",
    );
  });
});

describe("fitWorld", () => {
  it("fits the image inside the box, centred, north up", () => {
    const w = fitWorld(200, 100, 0, 10, 0, 10);
    near(imageToMap(w, 0, 0), [0, 7.5], 1e-12);
    near(imageToMap(w, 200, 100), [10, 2.5], 1e-12);
  });
});
