import { readFileSync } from "node:fs";
import { describe, expect, it } from "vitest";
import { InputError, PLANAR_GEOJSON, guessMapping, parseCsv, readMapped, readPoints } from "../../../src/io";
import { History, readProject, type Project } from "../../../src/state";
import {
  controlsPoints,
  ERROR_COLUMN,
  exportNames,
  fileStem,
  projectFile,
  targetRecords,
  targetsCsv,
  targetsGeoJson,
} from "../../../src/ui/data/exports";
import { solve, type Solution } from "../../../src/ui/fit/fitting";
import {
  addControls,
  addTargets,
  checkFloesJoin,
  controlsFromPoints,
  isWgs84LonLat,
  controlsFromRows,
  joinTargets,
  replaceProject,
  requiredFields,
  targetsFromRows,
} from "../../../src/ui/data/imports";
import { chukchi, geographic, ling } from "../../fixtures/sample-projects";
import { errorEstimates } from "../../../src/ui/panels/targets-table";

function solved(p: typeof ling): Solution {
  const o = solve(p);
  if (!o.ok) throw new Error(o.message);
  return o.solution;
}

describe("file names", () => {
  it("keep letters, digits, . _ -, and make one dash of anything else", () => {
    expect(fileStem("Ling 1978, Alaska")).toBe("Ling-1978-Alaska");
    expect(fileStem("../../etc/passwd")).toBe("etc-passwd");
    expect(fileStem("<img src=x onerror=alert(1)>")).toBe("img-src-x-onerror-alert-1");
    expect(fileStem("")).toBe("unbend");
    expect(fileStem("...")).toBe("unbend");
    expect(fileStem("x".repeat(300))).toHaveLength(64);
    expect(exportNames({ ...ling, name: "a b" })).toEqual({
      csv: "a-b-targets.csv",
      geojson: "a-b-targets.geojson",
      controlsCsv: "a-b-controls.csv",
      points: "a-b-controls.points",
      project: "a-b.unbend.json",
      geotiff: "a-b-rectified.tif",
      world: "a-b-rectified.tfw",
    });
  });
});

describe("exports", () => {
  const s = solved(ling);

  it("targets CSV: the fit's numbers in full precision and the table's error estimate in km", () => {
    const t = parseCsv(targetsCsv(s), "t.csv");
    expect(t.header.at(-3)).toBe(ERROR_COLUMN); // then the true position, as the sample has one
    const records = targetRecords(s),
      errors = errorEstimates(s);
    expect(t.rows).toHaveLength(5);
    t.rows.forEach((r, i) => {
      const f = (name: string) => Number(r.fields[t.header.indexOf(name)]);
      expect(f("X")).toBe(records[i]!.X);
      expect(f("X")).toBe(s.targets[2 * i]);
      expect(f("Y")).toBe(s.targets[2 * i + 1]);
      expect(f(ERROR_COLUMN)).toBe(errors[i]! * s.derived.map.kmPerUnit);
    });
  });

  it("GeoJSON is refused on a planar map with the reason, and written on a geographic one", () => {
    expect(() => targetsGeoJson(s)).toThrow(PLANAR_GEOJSON);
    const g = JSON.parse(targetsGeoJson(solved(geographic))) as {
      features: { geometry: { type: string }; properties: { kind: string } }[];
    };
    const kinds = g.features.map((f) => f.properties.kind);
    expect(kinds.filter((k) => k === "target")).toHaveLength(geographic.targets.length);
    expect(kinds.filter((k) => k === "control")).toHaveLength(geographic.controls.length);
    expect(kinds).toContain("flight-path");
  });

  it("GeoJSON's targets carry the CSV's error estimate in km, target by target", () => {
    const g = solved(geographic);
    const csv = parseCsv(targetsCsv(g), "t.csv");
    const fromCsv = new Map(
      csv.rows.map((r) => [r.fields[csv.header.indexOf("id")], Number(r.fields[csv.header.indexOf(ERROR_COLUMN)])]),
    );
    const targets = (
      JSON.parse(targetsGeoJson(g)) as { features: { properties: Record<string, unknown> }[] }
    ).features.filter((f) => f.properties.kind === "target");
    expect(targets).toHaveLength(geographic.targets.length);
    for (const f of targets) {
      const e = f.properties[ERROR_COLUMN];
      expect(typeof e).toBe("number");
      expect(e).toBeGreaterThan(0);
      expect(e).toBe(fromCsv.get(f.properties.id as string));
    }
  });

  it(".points and the project file read back to the same controls and project", () => {
    for (const p of [ling, chukchi, geographic]) {
      const back = readPoints(controlsPoints(p, solved(p)), "c.points");
      expect(back.crs !== undefined).toBe(p.map.kind === "geographic");
      expect(back.points.map((q) => ({ strip: [q.col, q.row], map: [q.mapX, q.mapY], enabled: q.enabled }))).toEqual(
        p.controls.map((c) => ({ strip: [...c.strip], map: [...c.map], enabled: c.enabled })),
      );
      expect(readProject(projectFile(p))).toEqual(p);
    }
  });
});

describe("imports", () => {
  it("a .points file adds controls with new ids, in one undoable step", () => {
    const file = readPoints("mapX,mapY,sourceX,sourceY,enable\n10,2,5,-1,1\n11,3,6,-2,0\n", "a.points");
    const got = controlsFromPoints(ling, file, "a.points");
    expect(got.controls.map((c) => c.id)).toEqual(["P1", "P2"]);
    expect(got.controls[1]).toEqual({ id: "P2", strip: [6, 2], map: [11, 3], enabled: false });
    const h = new History(ling);
    h.run("add", addControls(got.controls));
    expect(h.current.controls).toHaveLength(7);
    h.undo();
    expect(h.current).toBe(ling);
  });

  it("a geographic map refuses a .points file in another CRS and coordinates that are not lon, lat", () => {
    const projected = readPoints(
      '#CRS: PROJCS["WGS 84 / UTM zone 3N",GEOGCS["WGS 84"],AUTHORITY["EPSG","32603"]]\nmapX,mapY,sourceX,sourceY\n500000,7000000,1,-1\n',
      "u.points",
    );
    // Its datum is WGS 84, but its coordinates are UTM metres.
    expect(() => controlsFromPoints(geographic, projected, "u.points")).toThrow(InputError);
    expect(isWgs84LonLat('GEOGCS["WGS 84",DATUM["WGS_1984"],AUTHORITY["EPSG","4326"]]')).toBe(true);
    expect(isWgs84LonLat("EPSG:4326")).toBe(true);
    expect(isWgs84LonLat("+proj=longlat +datum=WGS84")).toBe(true);
    expect(isWgs84LonLat("+proj=utm +zone=3 +datum=WGS84")).toBe(false);
    const plain = readPoints("mapX,mapY,sourceX,sourceY\n500000,7000000,1,-1\n", "v.points");
    expect(() => controlsFromPoints(geographic, plain, "v.points")).toThrow(/v.points:2: .*latitude/);
  });

  it("CSV controls keep their ids where free and rename clashes; targets replace", () => {
    const table = parseCsv("id,col,row,X,Y\nA,1,2,3,4\nZ,5,6,7,8\n", "c.csv");
    const required = requiredFields("controls", ling);
    const rows = readMapped(table, guessMapping(table.header, required).mapping, required);
    const got = controlsFromRows(ling, rows, "c.csv");
    expect(got.controls.map((c) => c.id)).toEqual(["A_1", "Z"]);
    expect(got.renamed).toEqual([["A", "A_1"]]);
    const t = parseCsv("name,pixel_x,pixel_y,label\nq1,1,2,<b>x</b>\n", "t.csv");
    const targets = targetsFromRows(
      ling,
      readMapped(t, guessMapping(t.header, ["id", "col", "row"]).mapping, ["id", "col", "row"]),
      "t.csv",
    );
    expect(targets).toEqual([{ id: "q1", label: "<b>x</b>", strip: [1, 2] }]);
  });

  it("targets' true positions come in where a CSV has them (planar true_X/Y, geographic true_lon/lat), half of one is refused", () => {
    const read = (p: Project, text: string) => {
      const t = parseCsv(text, "t.csv");
      return targetsFromRows(
        p,
        readMapped(t, guessMapping(t.header, ["id", "col", "row"]).mapping, ["id", "col", "row"]),
        "t.csv",
      );
    };
    // X, Y (a model's projections, as an export has them) are not truth; true_X, true_Y are.
    expect(read(ling, "id,col,row,X,Y,true_X,true_Y\nq1,1,2,9,9,0.1,-0.2\nq2,3,4,9,9,,\n")).toEqual([
      { id: "q1", strip: [1, 2], truth: [0.1, -0.2] },
      { id: "q2", strip: [3, 4] },
    ]);
    expect(() => read(ling, "id,col,row,true_X,true_Y\nq1,1,2,0.1,\n")).toThrow(
      /t.csv:2: a true position needs both true_X and true_Y; this row has only trueX/,
    );
    expect(() => read(ling, "id,col,row,true_X,true_Y\nq1,1,2,abc,1\n")).toThrow(/t.csv:2: .*true_X/);
    expect(read(geographic, "id,col,row,true_lon,true_lat\nq1,1,2,-150.5,65.25\n")).toEqual([
      { id: "q1", strip: [1, 2], truth: [-150.5, 65.25] },
    ]);
    expect(() => read(geographic, "id,col,row,true_lon,true_lat\nq1,1,2,65.25,-150.5\n")).toThrow(
      /t.csv:2: -150.5 is not a latitude/,
    );
    // A planar map does not take lon/lat truth columns as its X, Y.
    expect(read(ling, "id,col,row,true_lon,true_lat\nq1,1,2,-150.5,65.25\n")).toEqual([{ id: "q1", strip: [1, 2] }]);
  });

  it("a targets CSV's floe column: read, one row per floe in a file, and not a floe the strip has already", () => {
    const rowsOf = (text: string) => {
      const t = parseCsv(text, "t.csv");
      return readMapped(t, guessMapping(t.header, ["id", "col", "row"]).mapping, ["id", "col", "row"]);
    };
    const rows = rowsOf("id,col,row,floe_id\nq1,1,2,F1\nq2,3,4,\n");
    const read = targetsFromRows(ling, rows, "t.csv");
    expect(read).toEqual([
      { id: "q1", floe: "F1", strip: [1, 2] },
      { id: "q2", strip: [3, 4] },
    ]);
    expect(() => rowsOf("id,col,row,floe\nq1,1,2,F1\nq2,3,4,F1\n")).toThrow(
      "t.csv:3: floe 'F1' is on line 2 already: a floe is one point on a strip",
    );
    // Added to a strip that has F1: refused on the row's line; in place of its targets: fine.
    const withF1: Project = { ...ling, targets: [{ ...ling.targets[0]!, floe: "F1" }, ...ling.targets.slice(1)] };
    expect(() => checkFloesJoin(withF1, read, rows, "t.csv")).toThrow(
      `t.csv:2: floe 'F1' is target ${ling.targets[0]!.id} on this strip already: a floe is one point on a strip`,
    );
    expect(() => checkFloesJoin({ ...withF1, targets: [] }, read, rows, "t.csv")).not.toThrow();
  });

  it("added targets keep their ids where free, and taken ones (a target's or a control's) are renamed", () => {
    const { targets, renamed } = joinTargets(ling, [
      { id: "2", strip: [1, 1] },
      { id: "new", strip: [2, 2] },
      { id: "A", strip: [3, 3] },
      { id: "2_1", strip: [4, 4] },
    ]);
    expect(targets.map((t) => t.id)).toEqual(["2_1", "new", "A_1", "2_1_1"]);
    expect(renamed).toEqual([
      ["2", "2_1"],
      ["A", "A_1"],
      ["2_1", "2_1_1"],
    ]);
    const after = addTargets(targets)(ling);
    expect(after.targets.map((t) => t.id)).toEqual([...ling.targets.map((t) => t.id), "2_1", "new", "A_1", "2_1_1"]);
    expect(new Set(after.targets.map((t) => t.id)).size).toBe(after.targets.length);
    expect(addTargets([])(ling)).toBe(ling);
  });

  it("the targets CSV carries the true positions, and reading it back gives them to full precision", () => {
    const s = solved(ling);
    const text = targetsCsv(s);
    const table = parseCsv(text, "out.csv");
    expect(table.header.slice(-2)).toEqual(["true_X", "true_Y"]);
    const back = targetsFromRows(
      ling,
      readMapped(table, guessMapping(table.header, ["id", "col", "row"]).mapping, ["id", "col", "row"]),
      "out.csv",
    );
    expect(back.map((t) => t.truth)).toEqual(ling.targets.map((t) => t.truth));
    expect(back.map((t) => t.strip)).toEqual(ling.targets.map((t) => t.strip));
    // No truth anywhere: no truth columns.
    const none = { ...ling, targets: ling.targets.map(({ truth: _t, ...t }) => t) };
    expect(parseCsv(targetsCsv(solved(none)), "f").header).not.toContain("true_X");
  });

  it("the targets CSV carries each target's floe id (empty where none); read back, the floes are kept", () => {
    // Floe ids that need quoting, one that would start a formula, and a target that is no floe.
    const floes = ['F,1 "big"', "=F2", undefined, "F4", "F5"];
    const withFloes: Project = {
      ...ling,
      targets: ling.targets.map((t, i) => (floes[i] === undefined ? t : { ...t, floe: floes[i] })),
    };
    const table = parseCsv(targetsCsv(solved(withFloes)), "out.csv");
    expect(table.header.slice(0, 3)).toEqual(["id", "label", "floe"]);
    expect(table.rows.map((r) => r.fields[2])).toEqual(['F,1 "big"', "'=F2", "", "F4", "F5"]);
    const back = targetsFromRows(
      withFloes,
      readMapped(table, guessMapping(table.header, ["id", "col", "row"]).mapping, ["id", "col", "row"]),
      "out.csv",
    );
    // The formula guard's quote is taken off as the file is read: the floe as it was.
    expect(back.map((t) => t.floe)).toEqual(floes);
    expect(back.map((t) => t.strip)).toEqual(ling.targets.map((t) => t.strip));
    expect(back.map((t) => t.truth)).toEqual(ling.targets.map((t) => t.truth));
  });

  it("a targets CSV written before the floe column (tests/fixtures/targets-csv) still reads, with no floes", () => {
    const text = readFileSync(new URL("../../fixtures/targets-csv/ling1978-before-floe.csv", import.meta.url), "utf8");
    const table = parseCsv(text, "old.csv");
    expect(table.header).not.toContain("floe");
    const back = targetsFromRows(
      ling,
      readMapped(table, guessMapping(table.header, ["id", "col", "row"]).mapping, ["id", "col", "row"]),
      "old.csv",
    );
    expect(back).toEqual(ling.targets);
  });

  it("a project file replaces the project as one step", () => {
    const h = new History(ling);
    h.run("open", replaceProject(chukchi));
    expect(h.current).toBe(chukchi);
    h.undo();
    expect(h.current).toBe(ling);
  });
});
