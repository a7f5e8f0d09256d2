import { describe, expect, it } from "vitest";
import { fitModel } from "../../src/geometry";
import { loadProjections, resolveCrs } from "../../src/crs";
import {
  GEOLOC_TOLERANCE,
  MAX_STEP,
  defaultStep,
  gdalSrs,
  geolocArrays,
  geolocVrt,
  interpolationError,
} from "../../src/raster/geoloc";
import { stripFrame } from "../../src/strip";
import { DOT_HEIGHT, DOT_WIDTH, dotStrip } from "./dots";

await loadProjections();

const dots = dotStrip();
const curved = { fit: fitModel("flightpath", dots.controls), frame: dots.frame, width: DOT_WIDTH, height: DOT_HEIGHT };

describe("geolocation arrays", () => {
  it("sample (i, j) is the model at strip position (i step, j step), corner origin, with a sample at or past each far edge", () => {
    const a = geolocArrays(curved, 7);
    expect([a.nx, a.ny]).toEqual([Math.ceil(DOT_WIDTH / 7) + 1, Math.ceil(DOT_HEIGHT / 7) + 1]);
    expect((a.nx - 1) * 7).toBeGreaterThanOrEqual(DOT_WIDTH);
    for (const [i, j] of [
      [0, 0],
      [5, 9],
      [a.nx - 1, a.ny - 1],
    ] as const) {
      const p = curved.fit.toMap(...dots.frame.toST(i * 7, j * 7));
      expect(a.X[j * a.nx + i]).toBe(p.X);
      expect(a.Y[j * a.nx + i]).toBe(p.Y);
    }
  });

  it("on an affine fit the interpolation is exact, so the default step is the largest", () => {
    const frame = stripFrame({ p0: [0, 50], p1: [300, 60], mirrored: false, pixelAlong: 2, pixelAcross: 1 });
    const controls = [
      [0, 0],
      [300, 10],
      [50, 90],
      [250, 100],
    ].map(([c, r], i) => {
      const [S, t] = frame.toST(c!, r!);
      return { id: `A${i}`, S, t, X: 3 * S - t + 7, Y: S + 2 * t - 4 };
    });
    const g = { fit: fitModel("affine", controls), frame, width: 300, height: 100 };
    expect(interpolationError(g, 64).clear).toBeLessThan(1e-9);
    expect(defaultStep(g).step).toBe(MAX_STEP);
  });

  it("on a curved flight: the error grows as the step squared clear of the range's ends, and the default step is the last within 0.1 pixel", () => {
    const e8 = interpolationError(curved, 8).clear,
      e16 = interpolationError(curved, 16).clear;
    expect(e16 / e8).toBeGreaterThan(3);
    expect(e16 / e8).toBeLessThan(5);
    const { step, error } = defaultStep(curved);
    expect(error.clear).toBeLessThanOrEqual(0.1);
    expect(interpolationError(curved, step + 1).clear).toBeGreaterThan(0.1);
    // Across the ends of the controls' range too: flightpath's curvature runs down to zero beyond
    // them, so its map has no kink there (straight beyond them, it had: 0.32 pixel at this step).
    expect(error.acrossEnds).toBeLessThanOrEqual(GEOLOC_TOLERANCE);
  });

  it("writes GDAL's SRS and a VRT with the GEOLOCATION keys, its values escaped", () => {
    expect(gdalSrs({ kind: "projected", proj: resolveCrs("EPSG:3413") as string })).toBe("EPSG:3413");
    const aeqd = "+proj=aeqd +lat_0=70 +lon_0=-160 +datum=WGS84 +units=m";
    expect(gdalSrs({ kind: "projected", proj: aeqd })).toBe(aeqd);
    expect(gdalSrs({ kind: "engineering", name: 'Map "A"', unit: "km", metresPerUnit: 1000 })).toBe(
      `LOCAL_CS["Map 'A' (km)",LOCAL_DATUM["unknown",32767],UNIT["km",1000],AXIS["Easting",EAST],AXIS["Northing",NORTH]]`,
    );
    const vrt = geolocVrt({
      width: 10,
      height: 5,
      source: "../scans/a&b.png",
      relative: true,
      bands: [
        { dataType: "UInt16", colorInterp: "Gray" },
        { dataType: "UInt16", colorInterp: "Alpha" },
      ],
      srs: 'LOCAL_CS["x"]',
      xFile: "a.x.tif",
      yFile: "a.y.tif",
      step: 4,
    });
    for (const key of [
      "SRS",
      "X_DATASET",
      "X_BAND",
      "Y_DATASET",
      "Y_BAND",
      "PIXEL_OFFSET",
      "LINE_OFFSET",
      "PIXEL_STEP",
      "LINE_STEP",
    ])
      expect(vrt).toContain(`<MDI key="${key}">`);
    expect(vrt).toContain('<MDI key="PIXEL_STEP">4</MDI>');
    expect(vrt).toContain('<MDI key="SRS">LOCAL_CS[&quot;x&quot;]</MDI>');
    expect(vrt).toContain('<SourceFilename relativeToVRT="1">../scans/a&amp;b.png</SourceFilename>');
    expect(vrt.match(/<VRTRasterBand dataType="UInt16" band="\d">/g)).toHaveLength(2);
  });
});
