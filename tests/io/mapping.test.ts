import { describe, expect, it } from "vitest";
import { InputError, guessMapping, holdsControls, parseCsv, readMapped, writeTargetsCsv } from "../../src/io";

describe("guessMapping", () => {
  it("recognises common names, pixel x/y versus map X/Y by case", () => {
    expect(guessMapping(["Name", "x_px", "y_px", "Easting", "Northing"], ["id", "col", "row", "X", "Y"])).toEqual({
      mapping: { id: "Name", col: "x_px", row: "y_px", X: "Easting", Y: "Northing" },
      missing: [],
    });
    expect(guessMapping(["label", "x", "y", "Longitude", "LAT"]).mapping).toEqual({
      id: "label",
      col: "x",
      row: "y",
      lon: "Longitude",
      lat: "LAT",
    });
    expect(guessMapping(["id", "label", "pixel_x", "pixel_y", "X", "Y"]).mapping).toEqual({
      id: "id",
      label: "label",
      col: "pixel_x",
      row: "pixel_y",
      X: "X",
      Y: "Y",
    });
    expect(guessMapping(["id", "S", "t", "X", "Y", "enabled"]).mapping).toEqual({
      id: "id",
      S: "S",
      t: "t",
      X: "X",
      Y: "Y",
      enabled: "enabled",
    });
  });
  it("reports which required columns it could not find", () => {
    expect(guessMapping(["id", "col", "notes"], ["id", "col", "row", "lon", "lat"]).missing).toEqual([
      "row",
      "lon",
      "lat",
    ]);
  });
});

describe("readMapped", () => {
  const table = parseCsv("Name,x_px,y_px,E,N,use\nA,1.5,2,100,200,1\nB,3,4e2,101,201,0\n", "c.csv");
  const mapping = { id: "Name", col: "x_px", row: "y_px", X: "E", Y: "N", enabled: "use" };
  it("reads rows through the mapping, numbers parsed, lines kept", () => {
    expect(readMapped(table, mapping, ["id", "col", "row", "X", "Y"])).toEqual([
      { line: 2, id: "A", enabled: true, values: { col: 1.5, row: 2, X: 100, Y: 200 } },
      { line: 3, id: "B", enabled: false, values: { col: 3, row: 400, X: 101, Y: 201 } },
    ]);
  });
  it("is all or nothing: a bad cell anywhere throws, naming file and line", () => {
    const bad = parseCsv("Name,x_px,y_px\nA,1,2\nB,3,four\n", "t.csv");
    expect(() => readMapped(bad, { id: "Name", col: "x_px", row: "y_px" }, ["id", "col", "row"])).toThrow(
      new InputError("t.csv", 3, "column y_px: 'four' is not a number"),
    );
    expect(() => readMapped(table, { id: "Name" }, ["id", "col"])).toThrow(/^c\.csv:1: no column chosen for col/);
    expect(() => readMapped(table, { id: "Name", col: "nope" }, ["id"])).toThrow(
      /^c\.csv:1: column 'nope' \(for col\) is not in the header/,
    );
  });
  it("takes an empty number as no value where the reading does not need it, and refuses it where it does", () => {
    const t = parseCsv("id,col,row,X,Y\nA,1,2,,\n", "t.csv");
    const mapping = guessMapping(t.header).mapping;
    expect(readMapped(t, mapping, ["id", "col", "row"])[0]!.values).toEqual({ col: 1, row: 2 });
    expect(() => readMapped(t, mapping, ["id", "col", "row", "X", "Y"])).toThrow(
      new InputError("t.csv", 2, "column X is empty"),
    );
  });
  it("reads back the targets CSV's target the fit could not place (its X, Y, lon, lat empty) as a target", () => {
    const far = { id: "far", col: 5, row: 6, S: 5, t: -6, X: NaN, Y: NaN, lon: NaN, lat: NaN, extrapolated: true };
    const t = parseCsv(writeTargetsCsv([far], { model: "m", geographic: true }), "out.csv");
    const required = ["id", "col", "row"] as const;
    const [row] = readMapped(t, guessMapping(t.header, required).mapping, required);
    expect(row).toEqual({ line: 2, id: "far", enabled: true, values: { col: 5, row: 6, S: 5, t: -6 } });
  });
});

describe("what a header holds", () => {
  it("control pairs where col, row and a map position are all found; targets otherwise", () => {
    expect(holdsControls(["name", "pixel_x", "pixel_y", "easting", "northing"])).toBe(true);
    expect(holdsControls(["id", "col", "row", "lon", "lat"])).toBe(true);
    // Pixels only, or pixels with a true position: targets.
    expect(holdsControls(["id", "col", "row"])).toBe(false);
    expect(holdsControls(["id", "col", "row", "label", "true_X", "true_Y"])).toBe(false);
    expect(holdsControls(["id", "col", "row", "true_lon", "true_lat"])).toBe(false);
    // A map position without its pixel is no pair either.
    expect(holdsControls(["id", "X", "Y"])).toBe(false);
  });
});
