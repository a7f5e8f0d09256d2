import { describe, expect, it } from "vitest";
import { readFileSync } from "node:fs";
import { HINT, USAGE, run } from "../../src/cli/run";
import { MODELS } from "../../src/geometry";
import { spread12 } from "../fixtures/gdal";

/**
 * The command line in process (run() is pure apart from reading files): every model by --model,
 * GDAL's answers through it, and the warnings on stderr. cli.test.ts spawns it as users do.
 */
const files = new Map<string, string>();
const read = (path: string) => {
  const text = files.get(path);
  if (text === undefined) throw Object.assign(new Error("absent"), { code: "ENOENT" });
  return text;
};
files.set(
  "spread.csv",
  ["id,S,t,X,Y", ...spread12.controls.map((c) => [c.id, c.S, c.t, c.X, c.Y].join(","))].join("\n"),
);
files.set("points.csv", ["id,S,t", ...spread12.points.map(([S, t], i) => `P${i + 1},${S},${t}`)].join("\n"));

const rows = (stdout: string) =>
  stdout
    .trimEnd()
    .split("\n")
    .slice(1)
    .map((r) => r.split(","));

describe("unbend transform --model M, in process", () => {
  it("runs every model by name on twelve spread controls, the GDAL-checked ones to GDAL's answers", () => {
    for (const model of Object.keys(MODELS)) {
      const r = run(["transform", "--controls", "spread.csv", "--points", "points.csv", "--model", model], read);
      expect(r.code, `${model}: ${r.stderr}`).toBe(0);
      const out = rows(r.stdout);
      expect(out, model).toHaveLength(spread12.points.length);
      for (const row of out) expect(row.slice(3).map(Number).every(Number.isFinite), model).toBe(true);
      const gdal = spread12.results[model as keyof typeof spread12.results];
      if (gdal)
        out.forEach((row, i) =>
          expect(
            Math.hypot(Number(row[3]) - gdal.output[i]![0], Number(row[4]) - gdal.output[i]![1]),
            `${model} ${row[0]}`,
          ).toBeLessThan(1e-8),
        );
    }
  });

  it("says the fit's warnings and the extrapolated points on stderr, a line each", () => {
    // Five controls near one line: flightpath cannot see k or the crab there, and says so.
    files.set(
      "line.csv",
      "id,S,t,X,Y\nA,0,0.1,0,0\nB,10,-0.2,10,0.5\nC,20,0.3,20,1.5\nD,30,-0.1,30,3\nE,40,0.2,40,5\n",
    );
    files.set("far.csv", "id,S,t\nin,15,2\nbefore,-30,1\nafter,80,0\n");
    const r = run(["transform", "--controls", "line.csv", "--points", "far.csv"], read);
    expect(r.code).toBe(0);
    expect(rows(r.stdout).map((x) => x[0])).toEqual(["in", "before", "after"]);
    const lines = r.stderr.trimEnd().split("\n");
    expect(lines.every((l) => l.startsWith("unbend: warning: "))).toBe(true);
    expect(r.stderr).toMatch(/k and the crab angle are not constrained/);
    expect(r.stderr).toContain(
      "unbend: warning: 2 of 3 points lie beyond the controls (flightpath extrapolates there): before, after\n",
    );
    // The inverse says it too, of map points whose strip position lies beyond the controls.
    files.set("map.csv", "id,X,Y\nnear,15,1\nfar,90,12\n");
    const inverse = run(["inverse", "--controls", "line.csv", "--points", "map.csv"], read);
    expect(inverse.code).toBe(0);
    expect(inverse.stderr).toContain(
      "unbend: warning: 1 of 2 points lie beyond the controls (flightpath extrapolates there): far\n",
    );
  });

  it("names at most ten extrapolated points, then counts the rest", () => {
    files.set("many.csv", ["id,S,t", ...Array.from({ length: 13 }, (_, i) => `Q${i},${200 + i},0`)].join("\n"));
    const r = run(["transform", "--controls", "spread.csv", "--points", "many.csv", "--model", "helmert"], read);
    expect(r.code).toBe(0);
    expect(r.stderr).toContain(
      "13 of 13 points lie beyond the controls (helmert extrapolates there): Q0, Q1, Q2, Q3, Q4, Q5, Q6, Q7, Q8, Q9 and 3 more\n",
    );
  });

  it("keeps stdout empty and says one line when the fit is refused", () => {
    files.set("collinear.csv", "id,S,t,X,Y\nA,0,0,0,0\nB,10,0,10,0.5\nC,20,0,20,1.5\nD,30,0,30,3\n");
    const r = run(["transform", "--controls", "collinear.csv", "--points", "far.csv", "--model", "tps"], read);
    expect(r.code).toBe(2);
    expect(r.stdout).toBe("");
    expect(r.stderr).toMatch(/^unbend: collinear\.csv:1: tps: the system is singular[^\n]*\n$/);
  });
});

describe("unbend --help, -h, --version, in process", () => {
  const version = JSON.parse(readFileSync(new URL("../../package.json", import.meta.url), "utf8")).version as string;

  it("prints the usage on stdout and exits 0, as the command or in place of an option", () => {
    for (const argv of [["--help"], ["-h"], ["transform", "--controls", "spread.csv", "-h"], ["inverse", "--help"]]) {
      const r = run(argv, read);
      expect(r, argv.join(" ")).toEqual({ code: 0, stdout: `${USAGE}\n`, stderr: "" });
    }
    expect(USAGE).toMatch(/^usage:\n/);
    expect(USAGE).toContain("unbend transform --controls C.csv --points P.csv");
  });

  it("prints package.json's version on stdout and exits 0", () => {
    expect(version).toMatch(/^\d+\.\d+\.\d+/);
    expect(run(["--version"], read)).toEqual({ code: 0, stdout: `${version}\n`, stderr: "" });
  });

  it("takes a flag's value as a value: --points -h names a file, not a request for help", () => {
    const r = run(["transform", "--controls", "spread.csv", "--points", "-h"], read);
    expect(r).toEqual({ code: 2, stdout: "", stderr: "unbend: -h:1: no such file\n" });
  });

  it("keeps the usage off stdout when the command line is wrong", () => {
    const r = run(["rotate"], read);
    expect(r.code).toBe(2);
    expect(r.stdout).toBe("");
    expect(r.stderr).toBe(`unbend: unknown command 'rotate': transform, inverse, tracks, rectify or geoloc\n${HINT}\n`);
  });
});

describe("a wrong command line: one line naming the flag, then one hint line", () => {
  const go = ["transform", "--controls", "spread.csv", "--points", "points.csv"];
  const models = Object.keys(MODELS).join(", ");
  const cases: [string, string[], string][] = [
    ["--k 0", [...go, "--k", "0"], "--k: must be a positive number, got '0'"],
    ["--k -1", [...go, "--k", "-1"], "--k: must be a positive number, got '-1'"],
    ["--k NaN", [...go, "--k", "NaN"], "--k: must be a positive number, got 'NaN'"],
    ["--k Infinity", [...go, "--k", "Infinity"], "--k: must be a positive number, got 'Infinity'"],
    ["--k abc", [...go, "--k", "abc"], "--k: must be a positive number, got 'abc'"],
    ["an unknown flag", [...go, "--scale", "2"], "--scale: unknown option"],
    [
      "--controls=x",
      ["transform", "--controls=x", "--points", "points.csv"],
      "--controls=x: unknown option (write '--controls x', with a space)",
    ],
    ["a flag given twice", [...go, "--k", "1", "--k", "2"], "--k: given twice"],
    ["a flag without its value", [...go, "--model"], "--model: needs a value"],
    ["--model __proto__", [...go, "--model", "__proto__"], `--model: unknown model '__proto__' (${models})`],
    [
      "geojson with inverse",
      ["inverse", "--project", "p.json", "--points", "q.csv", "--format", "geojson"],
      "--format geojson: inverse writes CSV only (GeoJSON is transform --project's)",
    ],
    [
      "geojson without a project",
      [...go, "--format", "geojson"],
      "--format geojson: needs --project with a geographic map (S, t and X, Y alone have no longitude and latitude)",
    ],
    ["no command", [], "no command given: transform, inverse, tracks, rectify or geoloc"],
    ["a value with a newline", [...go, "--k", "1\n2"], "--k: must be a positive number, got '1\\n2'"],
  ];
  it.each(cases)("%s", (_name, argv, message) => {
    expect(run(argv, read)).toEqual({ code: 2, stdout: "", stderr: `unbend: ${message}\n${HINT}\n` });
    expect(HINT).toBe("Try 'unbend --help' for the usage.");
  });
});
