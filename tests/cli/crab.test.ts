import { describe, expect, it } from "vitest";
import { HINT, run } from "../../src/cli/run";
import { parseRasterArgs, RasterUsageError } from "../../src/cli/raster-args";
import { fitModel, type FlightpathDetails } from "../../src/geometry";
import { fitProjectFile } from "../../src/cli/project-fit";
import { nearLine130km } from "../../src/sim";
import { deriveFrames, stripsOf, withStrips, writeProject, type Project } from "../../src/state";
import { twoPasses } from "./two-passes";

/**
 * `--crab DEG` and a strip's crabDegrees, in process: the crab from the flight's log, fixed in the
 * fit, over the project's own; its refusals. The fit itself is tested in tests/geometry/given-crab.test.ts.
 */
const files = new Map<string, string>();
const read = (path: string) => {
  const text = files.get(path);
  if (text === undefined) throw Object.assign(new Error("absent"), { code: "ENOENT" });
  return text;
};
const DEG = Math.PI / 180;
const table = (stdout: string) => {
  const [head, ...rows] = stdout.trimEnd().split("\n");
  const cols = head!.split(",");
  return rows.map((r) => Object.fromEntries(r.split(",").map((v, i) => [cols[i]!, v])));
};

// Controls on the flight line in a steady wind: the crab is what the controls cannot show.
const sc = nearLine130km({ seed: 11003, wind: true });
files.set("c.csv", ["id,S,t,X,Y", ...sc.controls.map((c) => [c.id, c.S, c.t, c.X, c.Y].join(","))].join("\n"));
const points = sc.targets.slice(0, 6);
files.set("p.csv", ["id,S,t", ...points.map((p, i) => `T${i},${p.S},${p.t}`)].join("\n"));

describe("unbend transform --crab DEG", () => {
  it("fixes the crab in the fit: the points as fitModel maps them with that crab, not as without it", () => {
    const r = run(["transform", "--controls", "c.csv", "--points", "p.csv", "--crab", "-3.5"], read);
    expect(r.code).toBe(0);
    const given = fitModel("flightpath", sc.controls, { crab: -3.5 * DEG });
    const free = fitModel("flightpath", sc.controls);
    table(r.stdout).forEach((row, i) => {
      const want = given.toMap(points[i]!.S, points[i]!.t),
        other = free.toMap(points[i]!.S, points[i]!.t);
      expect(Number(row.X)).toBeCloseTo(want.X, 9);
      expect(Number(row.Y)).toBeCloseTo(want.Y, 9);
      // 3.5 degrees at 5-25 km of range: 0.3-1.5 km along track.
      expect(Math.hypot(Number(row.X) - other.X, Number(row.Y) - other.Y)).toBeGreaterThan(0.2);
    });
  });

  const go = ["transform", "--controls", "c.csv", "--points", "p.csv"];
  it.each([
    ["45", "--crab: 45° is beyond ±30°: a crab that large needs a wind over half the airspeed"],
    ["abc", "--crab: must be a number of degrees, got 'abc'"],
    ["0x10", "--crab: must be a number of degrees, got '0x10'"],
    ["NaN", "--crab: must be a number of degrees, got 'NaN'"],
  ])("refuses --crab %s in one line and the hint, writing nothing", (value, message) => {
    expect(run([...go, "--crab", value], read)).toEqual({
      code: 2,
      stdout: "",
      stderr: `unbend: ${message}\n${HINT}\n`,
    });
  });

  it("with a model without a crab: the same output as without it, and a warning that it is not used", () => {
    const r = run([...go, "--crab", "3", "--model", "ling1978"], read);
    expect(r.code).toBe(0);
    expect(r.stdout).toBe(run([...go, "--model", "ling1978"], read).stdout);
    expect(r.stderr).toContain(
      "unbend: warning: ling1978 has no crab angle: the crab given (3°) is not used; only flightpath takes one",
    );
  });

  it("is in the usage, with its sign", () => {
    const usage = run(["--help"], read).stdout;
    expect(usage).toContain("[--crab DEG]");
    expect(usage).toContain("+ when the track runs left of the heading");
  });
});

describe("a project strip's crabDegrees, and --crab over it", () => {
  const { project } = twoPasses();
  /** The project with every strip's crab set to `deg`. */
  const crabbed = (p: Project, deg: number): Project =>
    withStrips(
      p,
      stripsOf(p).map((s) => ({ ...s, crabDegrees: deg })),
      1,
    );
  files.set("plain.json", writeProject(project));
  files.set("crab.json", writeProject(crabbed(project, 2)));
  const strip = stripsOf(project)[1]!;
  const pix = strip.targets.slice(0, 4);
  files.set("t.csv", ["id,col,row", ...pix.map((t) => `${t.id},${t.strip[0]},${t.strip[1]}`)].join("\n"));
  const transform = (file: string, ...more: string[]) =>
    table(run(["transform", "--project", file, "--points", "t.csv", "--strip-id", "B", ...more], read).stdout);

  it("transform --project fits with the strip's own crab; --crab replaces it", () => {
    const frames = deriveFrames(withStrips(project, stripsOf(project), 1));
    const withCrab = (deg: number) => fitModel(project.model, frames.controls, { crab: deg * DEG });
    const own = transform("crab.json");
    own.forEach((row) => {
      const q = withCrab(2).toMap(Number(row.S), Number(row.t));
      expect(Number(row.X)).toBeCloseTo(q.X, 9);
      expect(Number(row.Y)).toBeCloseTo(q.Y, 9);
    });
    const over = transform("crab.json", "--crab", "-1");
    over.forEach((row) => {
      const q = withCrab(-1).toMap(Number(row.S), Number(row.t));
      expect(Number(row.X)).toBeCloseTo(q.X, 9);
    });
    expect(transform("plain.json", "--crab", "-1")).toEqual(over);
    // The strip's crab under a model without one: said, beside the fit's other warnings.
    const affine = run(
      ["transform", "--project", "crab.json", "--points", "t.csv", "--strip-id", "B", "--model", "affine"],
      read,
    );
    expect(affine.code).toBe(0);
    expect(affine.stderr).toContain("unbend: warning: affine has no crab angle: the crab given (2°) is not used");
  });

  it("tracks fits each strip with its own crab", () => {
    const plain = run(["tracks", "--project", "plain.json"], read),
      crab = run(["tracks", "--project", "crab.json"], read);
    expect(plain.code).toBe(0);
    expect(crab.code).toBe(0);
    expect(table(crab.stdout).map((r) => r.floe)).toEqual(table(plain.stdout).map((r) => r.floe));
    expect(crab.stdout).not.toBe(plain.stdout);
  });
});

describe("rectify and geoloc: the fit they draw from", () => {
  const { project } = twoPasses();
  const text = writeProject(project);
  it("takes --crab over the strip's own, and warns of a crab the controls contradict or the model has no use for", () => {
    const own = fitProjectFile("p.json", text, undefined, {}, "B");
    expect(own.cautions).toEqual([]);
    const frames = deriveFrames(withStrips(project, stripsOf(project), 1));
    const shown = fitModel("flightpath", frames.controls).diagnostics.details as FlightpathDetails;
    // The crab the controls show, turned: the fit holds it, and the command line says so.
    const turned = fitProjectFile("p.json", text, undefined, { crabDegrees: -shown.crab.degrees }, "B");
    expect((turned.fit.diagnostics.details as FlightpathDetails).crab.source).toBe("given");
    // Strip B's controls show -5.91 deg.
    expect(shown.crab.degrees).toBeLessThan(-1.5);
    expect(turned.cautions.join(" ")).toMatch(/a crab of 5\.91°, as given, contradicts the controls/);
    const affine = fitProjectFile("p.json", text, "affine", { crabDegrees: 2 }, "B");
    expect(affine.cautions).toEqual([
      "affine has no crab angle: the crab given (2°) is not used; only flightpath takes one",
    ]);
  });
});

describe("rectify and geoloc take --crab", () => {
  const base = ["--project", "p.json", "--strip", "s.tif", "--out", "o.tif"];
  it("as a number of degrees within the bound", () => {
    expect(parseRasterArgs(["rectify", ...base, "--crab", "2.5"]).crab).toBe(2.5);
    expect(parseRasterArgs(["geoloc", ...base, "--crab", "-1"]).crab).toBe(-1);
    expect(parseRasterArgs(["rectify", ...base]).crab).toBeUndefined();
  });
  it("and refuses the rest", () => {
    expect(() => parseRasterArgs(["rectify", ...base, "--crab", "31"])).toThrow(RasterUsageError);
    for (const bad of ["", "0x10", " 2", "abc"])
      expect(() => parseRasterArgs(["rectify", ...base, "--crab", bad])).toThrow(/--crab must be a number of degrees/);
  });
});
