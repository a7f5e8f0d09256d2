import fc from "fast-check";
import { describe, expect, it } from "vitest";
import { IDENTITY_LINE, stripFrame } from "../../src/strip";
import { planarFrame, projectedFrame, resolveCrs } from "../../src/crs";
import { fitModel } from "../../src/geometry";
import {
  PLANAR_GEOJSON,
  WGS84_WKT,
  parseCsv,
  projectTargets,
  readPoints,
  writeGeoJson,
  geoJsonPieces,
  pathAndControlFeatures,
  targetFeature,
  writeControlsCsv,
  writePoints,
  writeTargetsCsv,
  type TargetRecord,
} from "../../src/io";
import { table1Controls, table1Tests } from "../fixtures/ling1978";

const fit = fitModel("ling1978", table1Controls);
const strip = stripFrame(IDENTITY_LINE);
const targets = table1Tests.map((q, i) => ({
  id: q.id,
  label: i === 0 ? 'floe "big", west' : `p${i}`,
  ...(i === 1 ? { floe: "F 2" } : {}),
  strip: [q.S, 0 - q.t] as const,
}));

describe("writeTargetsCsv", () => {
  it("writes every frame's coordinates in full precision, RFC 4180 quoting, model and extrapolation", () => {
    const records = projectTargets(targets, strip, fit, planarFrame(20 / 12.6), false);
    const text = writeTargetsCsv(records, {
      model: "ling1978",
      geographic: false,
      errors: records.map((_, i) => i / 3),
      errorName: "error_km",
    });
    const t = parseCsv(text, "out.csv");
    expect(t.header).toEqual([
      "id",
      "label",
      "floe",
      "time",
      "col",
      "row",
      "S",
      "t",
      "X",
      "Y",
      "model",
      "extrapolated",
      "error_km",
    ]);
    expect(text.split("\n")[1]).toMatch(/^1,"floe ""big"", west",,,/);
    t.rows.forEach((r, i) => {
      expect(r.fields[1]).toBe(targets[i]!.label);
      // The floe id, empty for a target that is none.
      expect(r.fields[2]).toBe(i === 1 ? "F 2" : "");
      expect(Number(r.fields[8])).toBe(records[i]!.X); // full precision: the same double back
      expect(Number(r.fields[9])).toBe(records[i]!.Y);
      expect(Number(r.fields[12])).toBe(i / 3);
      expect(r.fields[10]).toBe("ling1978");
      expect(r.fields[11]).toBe(String(records[i]!.extrapolated));
      expect({ X: records[i]!.X, Y: records[i]!.Y }).toBeNearPoint(table1Tests[i]!.calc, 0.015);
    });
  });
  it("names the strip on every row when told it, after the floe", () => {
    const records = projectTargets(targets, strip, fit, planarFrame(20 / 12.6), false);
    const t = parseCsv(writeTargetsCsv(records, { model: "m", geographic: false, strip: "run 7, film 2.tif" }), "f");
    expect(t.header.slice(0, 5)).toEqual(["id", "label", "floe", "strip", "time"]);
    expect(t.rows.map((r) => r.fields[3])).toEqual(records.map(() => "run 7, film 2.tif"));
    expect(t.rows.map((r) => Number(r.fields[9]))).toEqual(records.map((r) => r.X));
  });
  it("adds lon, lat on a geographic map and refuses a mismatched error list", () => {
    const map = projectedFrame(resolveCrs("EPSG:3413") as string);
    const records = projectTargets(targets, strip, fit, map, true);
    expect(parseCsv(writeTargetsCsv(records, { model: "m", geographic: true }), "f").header).toEqual([
      "id",
      "label",
      "floe",
      "time",
      "col",
      "row",
      "S",
      "t",
      "X",
      "Y",
      "lon",
      "lat",
      "model",
      "extrapolated",
    ]);
    expect(() => writeTargetsCsv(records, { model: "m", geographic: true, errors: [1] })).toThrow(RangeError);
    // An estimate not known (no leave-one-out yet) is an empty field, never "NaN".
    const unknown = parseCsv(
      writeTargetsCsv(records, { model: "m", geographic: false, errors: records.map(() => NaN) }),
      "f",
    );
    expect(unknown.rows.map((r) => r.fields.at(-1))).toEqual(records.map(() => ""));
  });
  it("writes a number that is not finite as an empty field, never NaN or Infinity: no value to a spreadsheet, GDAL or the import", () => {
    const unplaced: TargetRecord = {
      id: "far",
      col: 1,
      row: 2,
      S: 3,
      t: 4,
      X: NaN,
      Y: Infinity,
      lon: -Infinity,
      lat: NaN,
      extrapolated: true,
    };
    const t = parseCsv(writeTargetsCsv([unplaced], { model: "m", geographic: true }), "f");
    const field = (name: string) => t.rows[0]!.fields[t.header.indexOf(name)];
    expect(["col", "row", "S", "t"].map(field)).toEqual(["1", "2", "3", "4"]);
    expect(["X", "Y", "lon", "lat"].map(field)).toEqual(["", "", "", ""]);
    // The controls CSV writes through the same formatter.
    const c = parseCsv(
      writeControlsCsv(
        [{ id: "C", enabled: true, col: 1, row: 2, X: NaN, Y: -Infinity, lon: Infinity, lat: NaN, residual: NaN }],
        { geographic: true },
      ),
      "c",
    );
    expect(c.rows[0]!.fields.slice(2)).toEqual(["1", "2", "", "", "", "", "", ""]);
  });
  it("round-trips arbitrary doubles and text exactly (text that would start a formula gains a leading ')", () => {
    const double = fc.double({ noNaN: true, noDefaultInfinity: true });
    const text = fc.string({ unit: fc.constantFrom("a", ",", '"', "\n", " ", "é", "#", "1"), maxLength: 12 });
    fc.assert(
      fc.property(
        fc.array(fc.record({ label: text, floe: text, nums: fc.array(double, { minLength: 6, maxLength: 6 }) }), {
          minLength: 1,
          maxLength: 8,
        }),
        (rows) => {
          const records: TargetRecord[] = rows.map((r, i) => ({
            id: `T${i}`,
            label: r.label,
            floe: r.floe,
            col: r.nums[0]!,
            row: r.nums[1]!,
            S: r.nums[2]!,
            t: r.nums[3]!,
            X: r.nums[4]!,
            Y: r.nums[5]!,
            extrapolated: i % 2 === 0,
          }));
          const back = parseCsv(writeTargetsCsv(records, { model: "m", geographic: false }), "f");
          back.rows.forEach((r, i) => {
            const q = records[i]!;
            // Of the characters drawn, only a line feed starts a formula (OWASP's list).
            expect(r.fields[1]).toBe(q.label!.startsWith("\n") ? `'${q.label}` : q.label);
            expect(r.fields[2]).toBe(q.floe!.startsWith("\n") ? `'${q.floe}` : q.floe);
            expect(r.fields.slice(4, 10).map(Number)).toEqual(
              [q.col, q.row, q.S, q.t, q.X, q.Y].map((x) => (Object.is(x, -0) ? 0 : x)),
            );
          });
        },
      ),
      { numRuns: 300 },
    );
  });
});

describe("writeGeoJson", () => {
  it("refuses a planar map, saying why and suggesting CSV", () => {
    expect(() => writeGeoJson({ model: "m", targets: [], controls: [] }, false)).toThrow(PLANAR_GEOJSON);
    expect(PLANAR_GEOJSON).toMatch(/no geographic reference.*CSV/);
  });
  it("writes Points for targets and controls and a LineString path, lon first", () => {
    const rec: TargetRecord = {
      id: "a",
      col: 1,
      row: 2,
      S: 3,
      t: 4,
      X: 5,
      Y: 6,
      lon: -166.5,
      lat: 70.25,
      extrapolated: true,
    };
    const out = JSON.parse(
      writeGeoJson(
        {
          model: "m",
          targets: [rec],
          controls: [{ id: "C", enabled: false, col: 0, row: 0, lon: -165, lat: 71 }],
          path: [-166, 70, -165, 71],
        },
        true,
      ),
    );
    expect(out.features).toEqual([
      {
        type: "Feature",
        geometry: { type: "Point", coordinates: [-166.5, 70.25] },
        properties: { kind: "target", id: "a", col: 1, row: 2, S: 3, t: 4, X: 5, Y: 6, extrapolated: true, model: "m" },
      },
      {
        type: "Feature",
        geometry: {
          type: "LineString",
          coordinates: [
            [-166, 70],
            [-165, 71],
          ],
        },
        properties: { kind: "flight-path", model: "m" },
      },
      {
        type: "Feature",
        geometry: { type: "Point", coordinates: [-165, 71] },
        properties: { kind: "control", id: "C", enabled: false, col: 0, row: 0 },
      },
    ]);
  });
});

describe("geoJsonPieces", () => {
  it("write, a feature at a time, the same bytes as writeGeoJson (JSON.stringify of the whole, indent 1)", () => {
    const rec = (id: string, lon: number): TargetRecord => ({
      id,
      col: 1.5,
      row: -2,
      S: 3,
      t: 4e-9,
      X: 5,
      Y: 6,
      lon,
      lat: 70.25,
      extrapolated: false,
    });
    const input = {
      model: "m",
      targets: [rec("a", -166.5), rec('b "x"\n', 181)],
      targetProperties: [{ id: " a", note: "n, 1" }, {}],
      controls: [{ id: "C", enabled: false, col: 0, row: 0, lon: -165, lat: 71 }],
      path: [179, 70, -179, 71],
    };
    const features = [
      ...input.targets.map((r, i) => targetFeature(r, "m", input.targetProperties[i])),
      ...pathAndControlFeatures(input),
    ];
    const pieces =
      geoJsonPieces.head + features.map(geoJsonPieces.feature).join("") + geoJsonPieces.tail(features.length);
    expect(pieces).toBe(writeGeoJson(input, true));
    const none = { model: "m", targets: [], controls: [] };
    expect(geoJsonPieces.head + geoJsonPieces.tail(0)).toBe(writeGeoJson(none, true));
  });
});

describe(".points", () => {
  it("writes QGIS 3's form: #CRS line (geographic only), header, sourceY = -row", () => {
    const text = writePoints(
      [
        { mapX: -166.1, mapY: 70.2, col: 10.5, row: 20.25, enabled: true },
        { mapX: 1, mapY: 2, col: 3, row: 0, enabled: false, dX: 0.1, dY: -0.2, residual: 0.3 },
      ],
      WGS84_WKT,
    );
    const lines = text.split("\n");
    expect(lines[0]).toBe(`#CRS: ${WGS84_WKT}`);
    expect(lines[1]).toBe("mapX,mapY,sourceX,sourceY,enable,dX,dY,residual");
    expect(lines[2]).toBe("-166.1,70.2,10.5,-20.25,1,0,0,0");
    expect(lines[3]).toBe("1,2,3,0,0,0.1,-0.2,0.3");
    expect(writePoints([]).split("\n")[0]).toBe("mapX,mapY,sourceX,sourceY,enable,dX,dY,residual");
    const back = readPoints(text, "f.points");
    expect(back.crs).toBe(WGS84_WKT);
    expect(back.points.map((p) => [p.mapX, p.mapY, p.col, p.row, p.enabled])).toEqual([
      [-166.1, 70.2, 10.5, 20.25, true],
      [1, 2, 3, 0, false],
    ]);
  });
  it("reads the old tab form without a header, and comma files without #CRS", () => {
    const old = readPoints("-166.1\t70.2\t10\t-20\t1\n-165\t71\t30\t-40\t0\n", "old.points");
    expect(old.crs).toBeUndefined();
    expect(old.points.map((p) => [p.line, p.col, p.row, p.enabled])).toEqual([
      [1, 10, 20, true],
      [2, 30, 40, false],
    ]);
    expect(readPoints("mapX\tmapY\tpixelX\tpixelY\n1\t2\t3\t-4\n", "h.points").points[0]).toMatchObject({
      line: 2,
      col: 3,
      row: 4,
      enabled: true,
    });
    expect(readPoints("\ufeffmapX,mapY,sourceX,sourceY\r\n1,2,3,4\r\n", "c.points").points[0]).toMatchObject({
      line: 2,
      row: -4,
    });
  });
  it("round-trips doubles exactly", () => {
    const d = fc.double({ noNaN: true, noDefaultInfinity: true }).map((x) => (Object.is(x, -0) ? 0 : x));
    fc.assert(
      fc.property(fc.array(fc.tuple(d, d, d, d, fc.boolean()), { minLength: 1, maxLength: 10 }), (rows) => {
        const back = readPoints(
          writePoints(rows.map(([mapX, mapY, col, row, enabled]) => ({ mapX, mapY, col, row, enabled }))),
          "f",
        ).points;
        expect(back.map((p) => [p.mapX, p.mapY, p.col, p.row, p.enabled])).toEqual(rows);
      }),
      { numRuns: 300 },
    );
  });
});
