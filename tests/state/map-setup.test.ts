import { readFileSync } from "node:fs";
import { describe, expect, it } from "vitest";
import {
  derive,
  History,
  kindSwitchProblem,
  mapSetupProblem,
  OSM_TILES,
  projectionInUse,
  readProject,
  sameMapFrame,
  setMap,
  switchMapClearing,
  tileUrlProblem,
  kmPerUnitProblem,
  crsProblem,
  writeProject,
  type MapSetup,
  type Project,
} from "../../src/state";
import { readLing1978 } from "../../src/ui/sample";
import { IDENTITY_LINE } from "../../src/strip";

const ling = readLing1978(
  readFileSync(new URL("../../public/samples/ling1978-table1.csv", import.meta.url), "utf8"),
).project;
const geo = (crs: string, url: string = OSM_TILES.url): MapSetup => ({
  kind: "geographic",
  crs,
  tiles: { url, attribution: OSM_TILES.attribution },
});

describe("tile URL templates", () => {
  it("accept http(s) XYZ templates and no tiles", () => {
    expect(tileUrlProblem(OSM_TILES.url)).toBeUndefined();
    expect(tileUrlProblem("http://127.0.0.1:8080/tiles/{z}/{x}/{y}.png")).toBeUndefined();
    expect(tileUrlProblem("https://{s}.tile.example.org/{z}/{x}/{y}{r}.png")).toBeUndefined();
    expect(tileUrlProblem("")).toBeUndefined();
  });

  it("refuse other schemes, missing placeholders, credentials", () => {
    expect(tileUrlProblem("javascript:alert(1)//{z}/{x}/{y}")).toMatch(/should start with http:\/\/ or https:\/\//);
    expect(tileUrlProblem("data:image/png;base64,{z}{x}{y}")).toMatch(/should start with http:\/\/ or https:\/\//);
    expect(tileUrlProblem("file:///tiles/{z}/{x}/{y}.png")).toMatch(/should start with http:\/\/ or https:\/\//);
    expect(tileUrlProblem("https://tile.openstreetmap.org/{z}/{x}.png")).toMatch(/\{y\}/);
    expect(tileUrlProblem("tile.openstreetmap.org/{z}/{x}/{y}.png")).toMatch(
      /should start with http:\/\/ or https:\/\//,
    );
    expect(tileUrlProblem("https://tiles.example.org/{z}/{x}/{y}.png?key={apikey}")).toMatch(/placeholder \{apikey\}/);
    // TMS rows ({-y}), which Leaflet fills in, are fine as the file format has them.
    expect(tileUrlProblem("https://tiles.example.org/{z}/{x}/{-y}.png")).toBeUndefined();
    expect(tileUrlProblem("https://me:secret@example.org/{z}/{x}/{y}.png")).toMatch(/password/);
  });

  it("a project file with a javascript: tile URL is refused, naming the field", () => {
    const p: Project = { ...ling, controls: [], targets: [], map: geo("", "javascript:x/{z}/{x}/{y}") };
    expect(() => readProject(writeProject(p))).toThrow(/project\.map\.tiles\.url/);
    const ok: Project = { ...p, map: geo("EPSG:3413") };
    expect(readProject(writeProject(ok)).map).toEqual(ok.map);
  });
});

describe("map setup rules", () => {
  it("km per unit and the CRS are checked as typed", () => {
    expect(kmPerUnitProblem("1.5")).toBeUndefined();
    for (const bad of ["0", "-2", "", "abc", "Infinity"]) expect(kmPerUnitProblem(bad)).toMatch(/positive/);
    expect(crsProblem("")).toBeUndefined();
    expect(crsProblem("EPSG:3413")).toBeUndefined();
    expect(crsProblem("EPSG:4326")).toMatch(/lon\/lat, not a projected CRS/);
    // The field refuses what a project file's map.crs refuses, with the same sentence.
    expect(crsProblem("+proj=latlong +datum=WGS84")).toMatch(/^\+proj=latlong is lon\/lat, not a projected CRS/);
    expect(crsProblem("+proj=geocent")).toMatch(/^\+proj=geocent is Earth-centred X, Y, Z/);
    expect(crsProblem("+proj=utm +zone=99")).toBe(
      "the proj string is not right: +zone=99: should be a UTM zone, a whole number 1 to 60",
    );
    expect(crsProblem("+proj=stere +lat_0=90 +lat_ts=95")).toMatch(/\+lat_ts=95: should be a latitude/);
  });

  it("switching planar -> geographic with controls or truths is refused; an empty project may switch", () => {
    expect(mapSetupProblem(ling, geo("EPSG:3413"))).toMatch(/5 controls and 5 true positions in 1\/4 inch/);
    const empty: Project = { ...ling, controls: [], targets: ling.targets.map(({ truth: _t, ...t }) => t) };
    expect(mapSetupProblem(empty, geo("EPSG:3413"))).toBeUndefined();
    expect(mapSetupProblem(empty, geo("EPSG:4326"))).toMatch(/not a projected CRS/);
    expect(mapSetupProblem(empty, geo("", "ftp://x/{z}/{x}/{y}"))).toMatch(/https/);
    // Same kind: a new km per unit is no change of meaning, the controls stay.
    expect(mapSetupProblem(ling, { ...ling.map, kind: "planar", kmPerUnit: 2, units: "1/4 inch" })).toBeUndefined();
    expect(mapSetupProblem(ling, { kind: "planar", kmPerUnit: 0, units: "m" })).toMatch(/positive/);
  });

  it("the kind-switch rule alone reads only the controls and truths, not the fields (no CRS read)", () => {
    expect(kindSwitchProblem(ling, geo("EPSG:4326"))).toMatch(
      /^The project has 5 controls and 5 true positions in 1\/4 inch/,
    );
    const noTruths: Project = { ...ling, targets: ling.targets.map(({ truth: _t, ...t }) => t) };
    expect(kindSwitchProblem(noTruths, geo("EPSG:3413"))).toMatch(/^The project has 5 controls in 1\/4 inch: /);
    expect(kindSwitchProblem(ling, { ...ling.map, kind: "planar", kmPerUnit: 0, units: "" })).toBeUndefined();
  });

  it("switch and remove them is one undoable step that keeps the targets' pixels", () => {
    const h = new History<Project>(ling);
    h.run("geographic", switchMapClearing(geo("EPSG:3413")));
    expect(h.current.controls).toEqual([]);
    expect(h.current.targets.map((t) => t.strip)).toEqual(ling.targets.map((t) => t.strip));
    expect(h.current.targets.every((t) => t.truth === undefined)).toBe(true);
    h.undo();
    expect(h.current).toBe(ling);
    // Within a kind nothing is removed.
    expect(switchMapClearing({ kind: "planar", kmPerUnit: 2, units: "u" })(ling).controls).toBe(ling.controls);
  });

  it("says which projection is in use", () => {
    expect(projectionInUse(ling)).toMatch(/planar: 1\/4 inch, 1 unit = 1.5873\d* km/);
    const p: Project = { ...ling, map: geo("EPSG:3413") };
    expect(projectionInUse(p)).toMatch(/^EPSG:3413 \(\+proj=stere .*\+lat_ts=70 .*\+lon_0=-45/);
    const local: Project = {
      ...ling,
      map: geo(""),
      controls: [
        { id: "A", strip: [0, 0], map: [-160, 70], enabled: true },
        { id: "B", strip: [1, 0], map: [-150, 72], enabled: true },
      ],
    };
    expect(projectionInUse(local)).toMatch(/local azimuthal equidistant .*lon -155\.0000, lat 71\.0000/);
  });
});

describe("a geographic project in EPSG:3413", () => {
  // cs2cs (PROJ 9.1.1), EPSG:4326 takes lat, lon:
  //   printf -- "70.2 -163.5\n71.1 -160.25\n70.6 -157\n" | cs2cs -f %.4f EPSG:4326 EPSG:3413
  const reference = [
    { lon: -163.5, lat: 70.2, X: -1903185.5226, Y: 1033345.427 },
    { lon: -160.25, lat: 71.1, X: -1868066.5045, Y: 881037.3614 },
    { lon: -157, lat: 70.6, X: -1966602.6332, Y: 794559.0396 },
  ];
  const project: Project = {
    name: "geo",
    model: "flightpath",
    strip: { line: IDENTITY_LINE },
    map: geo("EPSG:3413"),
    targets: [],
    controls: reference.map((r, i) => ({ id: `C${i + 1}`, strip: [i * 100, 0], map: [r.lon, r.lat], enabled: true })),
  };

  it("derives the controls' planar X, Y as PROJ does, to a millimetre", () => {
    const d = derive(project);
    expect(d.map.kmPerUnit).toBe(0.001);
    d.controls.forEach((c, i) => expect(c).toBeNearPoint(reference[i]!, 1e-3));
  });

  it("an undone map switch gives back the planar frame exactly", () => {
    const h = new History<Project>({ ...ling, controls: [], targets: [] });
    h.run("geo", setMap(geo("EPSG:3413")));
    expect(derive(h.current).map.definition).toMatch(/stere/);
    h.undo();
    expect(derive(h.current).map.definition).toBe("planar");
  });

  it("sameMapFrame: setups alike in what mapFrameOf reads make the same planar X, Y; another km per unit or CRS does not", () => {
    const at = [-163.5, 70.2] as const;
    const planarOf = (m: MapSetup) => derive({ ...project, map: m, controls: [] }).map.toPlanar(at);
    const base = { kind: "geographic", crs: "EPSG:3413", tiles: OSM_TILES } as const;
    const raster = { name: "r.png", width: 10, height: 10, bounds: [-170, 65, -150, 75] as const };
    const alike: MapSetup[] = [
      { ...base, tiles: { url: "", attribution: "" } },
      { ...base, raster },
    ];
    for (const m of alike) {
      expect(sameMapFrame(base, m)).toBe(true);
      expect(planarOf(m)).toEqual(planarOf(base));
    }
    const other = geo("EPSG:3338");
    expect(sameMapFrame(base, other)).toBe(false);
    expect(planarOf(other)).not.toEqual(planarOf(base));
    if (ling.map.kind !== "planar") throw new Error("a planar map expected");
    const image = { name: "m.png", width: 10, height: 10, world: [1, 0, 0, -1, 0, 10] as const };
    expect(sameMapFrame(ling.map, { ...ling.map, units: "quarter inch", image })).toBe(true);
    expect(sameMapFrame(ling.map, { ...ling.map, kmPerUnit: 2 * ling.map.kmPerUnit })).toBe(false);
    expect(sameMapFrame(ling.map, base)).toBe(false);
    expect(sameMapFrame(base, ling.map)).toBe(false);
  });
});
