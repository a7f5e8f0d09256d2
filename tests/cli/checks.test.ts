import { describe, expect, it } from "vitest";
import { run } from "../../src/cli/run";
import { chukchiGeographic, chukchiPlanar, chukchiText } from "./chukchi-globe";
import { writeProject, type Project } from "../../src/state";

/**
 * The command line's checks for nonsense (issue 13, items 9-17), in process: run() is pure apart
 * from reading files, so each case is a file map and an argv.
 */
const files = new Map<string, string>();
const read = (path: string) => {
  const text = files.get(path);
  if (text === undefined) throw Object.assign(new Error("absent"), { code: "ENOENT" });
  return text;
};
const planar = chukchiPlanar,
  geographic = chukchiGeographic;
files.set("chukchi.json", chukchiText);
files.set("geo.json", writeProject(geographic));
files.set(
  "t.csv",
  "id,col,row\n" +
    planar.targets
      .slice(0, 3)
      .map((t) => `${t.id},${t.strip[0]},${t.strip[1]}`)
      .join("\n") +
    "\n",
);
/** A file's text with one JSON value replaced, and the line it is on. */
function edited(name: string, project: Project): string {
  files.set(name, writeProject(project));
  return name;
}
const lineOf = (name: string, needle: string) =>
  files
    .get(name)!
    .split("\n")
    .findIndex((l) => l.includes(needle)) + 1;

describe("a CRS that does not hold at the controls (item 10)", () => {
  it("is refused on the CRS's line, naming the control", () => {
    const P = edited("ortho.json", {
      ...geographic,
      map: { ...geographic.map, crs: "+proj=ortho +lat_0=-60 +lon_0=20" } as Project["map"],
    });
    const r = run(["transform", "--project", P, "--points", "t.csv"], read);
    expect(r).toEqual({
      code: 2,
      stdout: "",
      stderr: `unbend: ${P}:${lineOf(P, '"crs"')}: project.map.crs: the CRS does not hold at control C1 (lon ${geographic.controls[0]!.map[0]}, lat ${geographic.controls[0]!.map[1]}): proj4 gives no finite X, Y there, so it lies outside the CRS's domain; choose a CRS made for this area, or leave it empty for a local one\n`,
    });
  });

  it("refuses latlong and a UTM zone that does not exist, naming the parameter", () => {
    for (const [crs, why] of [
      ["+proj=latlong +datum=WGS84", "+proj=latlong is lon/lat, not a projected CRS"],
      ["+proj=utm +zone=99", "the proj string is not right: +zone=99: should be a UTM zone, a whole number 1 to 60"],
    ]) {
      const P = edited("crs.json", { ...geographic, map: { ...geographic.map, crs } as Project["map"] });
      const r = run(["transform", "--project", P, "--points", "t.csv"], read);
      expect(r.code).toBe(2);
      expect(r.stdout).toBe("");
      expect(r.stderr).toContain(`unbend: ${P}:${lineOf(P, '"crs"')}: project.map.crs: ${why}`);
    }
  });
});

describe("longitudes and latitudes in range (item 11)", () => {
  it("inverse refuses a longitude beyond one turn and a latitude beyond a pole, on their line", () => {
    files.set("q.csv", "id,lon,lat\nA,-166,70\nB,1e308,70\n");
    expect(run(["inverse", "--project", "geo.json", "--points", "q.csv"], read)).toEqual({
      code: 2,
      stdout: "",
      stderr:
        "unbend: q.csv:3: column lon: 1e+308 is not a longitude (-360 to 360: one turn either way of Greenwich, room for one written unwrapped across 180)\n",
    });
    files.set("q.csv", "id,lon,lat\nA,-166,70\nB,-166,-91\n");
    expect(run(["inverse", "--project", "geo.json", "--points", "q.csv"], read).stderr).toBe(
      "unbend: q.csv:3: column lat: -91 is not a latitude (-90 to 90)\n",
    );
  });

  it("a project's control at lat 91 is refused with its JSON path, and nothing is written", () => {
    const P = edited("lat.json", {
      ...geographic,
      controls: geographic.controls.map((c, i) => (i === 2 ? { ...c, map: [c.map[0], 91] as const } : c)),
    });
    const r = run(["transform", "--project", P, "--points", "t.csv"], read);
    expect(r.code).toBe(2);
    expect(r.stdout).toBe("");
    expect(r.stderr).toMatch(
      /^unbend: lat\.json:\d+: project\.strips\[0\]\.controls\[2\]\.map\[1\]: 91 is not a latitude \(-90 to 90\)\n$/,
    );
  });
});

describe("--k (item 9)", () => {
  files.set("line.csv", "id,S,t,X,Y\nA,0,0.1,0,0\nB,10,-0.2,10,0.5\nC,20,0.3,20,1.5\nD,30,-0.1,30,3\n");
  files.set("p.csv", "id,S,t\nP,15,2\n");
  const k = (value: string) => run(["transform", "--controls", "line.csv", "--points", "p.csv", "--k", value], read);

  it("takes only a decimal number, as the CSV reader does: not hex, padding, or a denormal", () => {
    for (const bad of ["0x10", " 2 ", "2 ", "1_000", "Infinity", "0b11", ""])
      expect(k(bad).stderr, `'${bad}'`).toMatch(new RegExp(`^unbend: --k: must be a positive number, got '${bad}'\\n`));
    for (const tiny of ["1e-320", "1e-300", "1e101"]) {
      const r = k(tiny);
      expect(r.code).toBe(2);
      expect(r.stdout).toBe("");
      expect(r.stderr).toMatch(
        new RegExp(`^unbend: --k: ${tiny} is outside 1e-100 to 1e100, the magnitudes the fit can carry`),
      );
    }
    expect(k("2.5").code).toBe(0);
    expect(k("+1e0").code).toBe(0);
  });

  it("warns when the k given leaves the controls' residuals far above the free fit's, saying by how much and why", () => {
    const free = run(["transform", "--project", "chukchi.json", "--points", "t.csv"], read);
    expect(free.stderr).toBe("");
    const r = run(["transform", "--project", "chukchi.json", "--points", "t.csv", "--k", "100"], read);
    expect(r.code).toBe(0);
    const line = r.stderr.split("\n").find((l) => l.includes("contradicts"));
    expect(line).toMatch(
      /^unbend: warning: k = 100, as given, contradicts the controls: with it their residuals are (\d+)-(\d+) map units \(RMS \d+\), (\d+) times the RMS of 0\.0\d+ that flightpath gets when it is given neither \(k = (0\.99|1\.00)\d+\); warned above 10 times that and 1% of the controls' extent, which a k measured a few percent off stays below: check the value given, or leave it to the model$/,
    );
    const [, lo, hi, times] = /are (\d+)-(\d+) map units.*, (\d+) times/.exec(line!)!;
    // The issue's figures: 260-1,890 km at k = 100.
    expect(Number(lo)).toBeGreaterThan(200);
    expect(Number(hi)).toBeGreaterThan(1500);
    expect(Number(times)).toBeGreaterThan(1000);
    // A small k (0.01) contradicts them too; a k a few percent off does not.
    expect(run(["transform", "--project", "chukchi.json", "--points", "t.csv", "--k", "0.01"], read).stderr).toMatch(
      /k = 0\.01, as given, contradicts the controls/,
    );
    expect(
      run(["transform", "--project", "chukchi.json", "--points", "t.csv", "--k", "1.03"], read).stderr,
    ).not.toMatch(/contradicts/);
    // The project's own k is checked the same way, and the inverse says it too.
    const P = edited("k100.json", { ...planar, k: 100 });
    files.set("xy.csv", "id,X,Y\nA,30,20\n");
    expect(run(["inverse", "--project", P, "--points", "xy.csv"], read).stderr).toMatch(
      /k = 100, as given, contradicts/,
    );
  });

  it("does not warn where the controls cannot see k (all on the flight line)", () => {
    expect(k("3").stderr).not.toMatch(/contradicts/);
  });
});

describe("points far across track (item 12)", () => {
  it("inverse names a map point whose strip position lies far beyond the controls' swath", () => {
    files.set("far-q.csv", "id,X,Y\nnear,30,20\nfar,1e7,-1e7\n");
    const r = run(["inverse", "--project", "chukchi.json", "--points", "far-q.csv"], read);
    expect(r.code).toBe(0);
    expect(r.stderr).toMatch(
      /^unbend: warning: 1 of 2 points lie beyond \|t\| = \d+ across track, 2 times what the controls reach \(\|t\| up to 19, \d+ along track\), where flightpath extrapolates far: far$/m,
    );
    expect(r.stderr).not.toMatch(/far: near/);
  });

  it("transform names targets far across track, from pixels and from S, t", () => {
    // Pixel size 0.05 across track, flight line on row 500: row -2e7 is t = 1e6.
    files.set("far-t.csv", "id,col,row\nok,1000,100\nwide,1000,-20000000\n");
    const r = run(["transform", "--project", "chukchi.json", "--points", "far-t.csv"], read);
    expect(r.stderr).toMatch(/1 of 2 points lie beyond \|t\| = \d+ across track.*: wide$/m);
    files.set("far-st.csv", "id,S,t\nin,15,2\nout,15,1e6\n");
    const c = run(["transform", "--controls", "line.csv", "--points", "far-st.csv"], read);
    expect(c.code).toBe(0);
    expect(c.stderr).toContain(
      "unbend: warning: 1 of 2 points lie beyond |t| = 60 across track, 2 times what the controls reach (|t| up to 0.3, 30 along track), where flightpath extrapolates far: out\n",
    );
    // Within the swath a strip of controls on the line covers (t = 25 against 30 along track): nothing.
    files.set("swath.csv", "id,S,t\nP,15,25\nQ,15,-25\n");
    expect(run(["transform", "--controls", "line.csv", "--points", "swath.csv"], read).stderr).not.toMatch(
      /across track/,
    );
  });
});

describe("controls far outside the strip image (item 13)", () => {
  it("are named, with the image's size", () => {
    const P = edited("off.json", {
      ...planar,
      controls: planar.controls.map((c, i) => (i === 1 ? { ...c, strip: [1e6, -5e5] as const } : c)),
    });
    const r = run(["transform", "--project", P, "--points", "t.csv"], read);
    expect(r.code).toBe(0);
    expect(r.stderr).toContain(
      `unbend: warning: 1 of ${planar.controls.length} controls lie outside the strip image (2500 x 1000 pixels) by more than 10% of its size, so they were not picked on it: ${planar.controls[1]!.id} at pixel (1000000, -500000); check their strip positions\n`,
    );
    // The sample's own controls are all on its image.
    expect(run(["transform", "--project", "chukchi.json", "--points", "t.csv"], read).stderr).toBe("");
  });
});

describe("longitudes near 180 (item 16)", () => {
  // The geographic Chukchi sample moved east by 346.5 degrees: its controls straddle the antimeridian.
  const wrap = (lon: number) => ((((lon + 180) % 360) + 360) % 360) - 180;
  const across: Project = {
    ...geographic,
    map: { kind: "geographic", crs: "", tiles: { url: "", attribution: "" } },
    controls: geographic.controls.map((c) => ({ ...c, map: [wrap(c.map[0] + 346.5), c.map[1]] as const })),
    targets: [],
  };
  files.set("across.json", writeProject(across));
  files.set(
    "all.csv",
    "id,col,row\n" + planar.targets.map((t) => `${t.id},${t.strip[0]},${t.strip[1]}`).join("\n") + "\n",
  );

  it("the CSV and the GeoJSON give every target the same longitude, in [-180, 180]", () => {
    const csv = run(["transform", "--project", "across.json", "--points", "all.csv"], read);
    const geo = run(["transform", "--project", "across.json", "--points", "all.csv", "--format", "geojson"], read);
    expect(csv.code).toBe(0);
    expect(geo.code).toBe(0);
    const [head, ...rows] = csv.stdout.trimEnd().split("\n");
    const lonAt = head!.split(",").indexOf("lon");
    const lons = rows.map((r) => Number(r.split(",")[lonAt]));
    const points = (JSON.parse(geo.stdout) as { features: { geometry: { coordinates: number[] } }[] }).features
      .slice(0, rows.length)
      .map((f) => f.geometry.coordinates[0]!);
    expect(lons).toEqual(points);
    expect(lons.every((l) => l >= -180 && l <= 180)).toBe(true);
    // Both sides of the meridian are there: the case the writers used to disagree on.
    expect(lons.some((l) => l > 179.9)).toBe(true);
    expect(lons.some((l) => l < -179.9)).toBe(true);
  });
});

describe("small ones (item 17)", () => {
  it("a header-only points file gives the header alone, with no blank line after it", () => {
    files.set("empty-p.csv", "id,S,t\n");
    const r = run(["transform", "--controls", "line.csv", "--points", "empty-p.csv"], read);
    expect(r.code).toBe(0);
    expect(r.stdout).toBe("id,S,t,X,Y\n");
  });

  it("refuses an input that already has a column the output adds, on its header", () => {
    files.set("xy-p.csv", "id,S,t,X,Y\nP,15,2,0,0\n");
    expect(run(["transform", "--controls", "line.csv", "--points", "xy-p.csv"], read)).toEqual({
      code: 2,
      stdout: "",
      stderr:
        "unbend: xy-p.csv:1: the file already has a column 'X', and the output adds X, Y after the input's columns: rename or drop it (the output would have two)\n",
    });
    files.set("st-q.csv", "id,X,Y,s\nQ,1,2,3\n");
    expect(run(["inverse", "--controls", "line.csv", "--points", "st-q.csv"], read).stderr).toMatch(
      /^unbend: st-q\.csv:1: the file already has a column 's', and the output adds S, t after/,
    );
    files.set("t-xy.csv", "id,col,row,X\nF,10,20,5\n");
    expect(run(["transform", "--project", "chukchi.json", "--points", "t-xy.csv"], read).stderr).toMatch(
      /^unbend: t-xy\.csv:1: the file already has a column 'X', and the output adds S, t, X, Y after/,
    );
  });

  it("counts rows skipped as # comments in a warning, naming their lines", () => {
    files.set("hash-p.csv", "id,S,t\nA,15,2\n#12,16,2\n#13,17,2\n");
    const r = run(["transform", "--controls", "line.csv", "--points", "hash-p.csv"], read);
    expect(r.code).toBe(0);
    expect(r.stdout.trimEnd().split("\n")).toHaveLength(2);
    expect(r.stderr).toContain(
      'unbend: warning: hash-p.csv: 2 lines after the header start with # and were skipped as comments (line 3, 4): quote an id that starts with # ("#12") to read it as a row\n',
    );
    files.set("hash-t.csv", "id,col,row\n#F1,222,130\n");
    expect(run(["transform", "--project", "chukchi.json", "--points", "hash-t.csv"], read).stderr).toContain(
      "hash-t.csv: 1 line after the header starts with # and was skipped",
    );
  });
});

describe("CSV formula injection (item 18)", () => {
  it("transform and inverse put a ' before passed-through text that would start a formula, numbers untouched", () => {
    files.set("inj-p.csv", 'id,S,t,note\n=1+1,15,-2,"@SUM(1)"\n-x,16,2,-3.5\n');
    const r = run(["transform", "--controls", "line.csv", "--points", "inj-p.csv"], read);
    expect(r.code).toBe(0);
    const lines = r.stdout.trimEnd().split("\n");
    expect(lines[1]).toMatch(/^'=1\+1,15,-2,'@SUM\(1\),-?\d/);
    expect(lines[2]).toMatch(/^'-x,16,2,-3\.5,/);
    files.set("inj-t.csv", "id,col,row,note\n@F1,222.45,130.97,+cmd\n");
    const p = run(["transform", "--project", "chukchi.json", "--points", "inj-t.csv"], read);
    expect(p.stdout.split("\n")[1]).toMatch(/^'@F1,222\.45,130\.97,'\+cmd,/);
    files.set("inj-q.csv", "id,X,Y\n=A,30,-20\n");
    const q = run(["inverse", "--project", "chukchi.json", "--points", "inj-q.csv"], read);
    expect(q.stdout.split("\n")[1]).toMatch(/^'=A,30,-20,/);
  });
});
