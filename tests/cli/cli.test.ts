import { readFileSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import { describe, expect, it } from "vitest";
import { npmUnbend, root, scratch, unbend } from "./spawn";
import { table1Tests } from "../fixtures/ling1978";

const fixtures = join(root, "tests/fixtures/cli");
const file = scratch("unbend-cli-");

const C = join(fixtures, "table1-controls.csv");
const P = join(fixtures, "table1-points.csv");
/** The note of a method bound to the map's axes, as stderr says it; and stderr's lines. */
const noteLine = (model: string) =>
  new RegExp(`^unbend: note: ${model}'s result depends on the map's axes: .+ rotated map`);
const linesOf = (stderr: string) => stderr.split("\n").filter((l) => l !== "");

function parse(stdout: string) {
  const [head, ...rows] = stdout.trimEnd().split("\n");
  const cols = head!.split(",");
  return rows.map((r) => Object.fromEntries(r.split(",").map((v, i) => [cols[i]!, v])));
}

// Each test spawns the command line (tsx) several times: on a loaded machine that takes far longer than the default.
describe("unbend transform / inverse", { timeout: 120_000 }, () => {
  it("reproduces Table 1 column (6) within 0.015 with --model ling1978", () => {
    const r = unbend("transform", "--controls", C, "--points", P, "--model", "ling1978");
    // No warning; one note, that the method depends on the map's axes.
    expect(linesOf(r.stderr)).toEqual([expect.stringMatching(noteLine("ling1978"))]);
    expect(r.code).toBe(0);
    const rows = parse(r.stdout);
    expect(Object.keys(rows[0]!)).toEqual(["id", "S", "t", "X", "Y"]);
    rows.forEach((row, i) => {
      expect({ X: Number(row.X), Y: Number(row.Y) }).toBeNearPoint(table1Tests[i]!.calc, 0.015);
      // Full precision: JavaScript's shortest round-trip form, not a rounded figure.
      expect(String(Number(row.X))).toBe(row.X);
      expect(row.X!.length).toBeGreaterThan(8);
    });
  });

  it("says on stderr that derenyi1974 and leberl1972 depend on the map's axes, and flightpath nothing of the kind", () => {
    for (const model of ["derenyi1974", "leberl1972"]) {
      const r = unbend("transform", "--controls", C, "--points", P, "--model", model);
      expect(r.code).toBe(0);
      // After the fit's own warnings (Table 1's five nearly collinear controls are ill-conditioned).
      const said = linesOf(r.stderr);
      expect(said.at(-1)).toMatch(noteLine(model));
      expect(said.slice(0, -1).every((l) => l.startsWith("unbend: warning: "))).toBe(true);
    }
    expect(unbend("transform", "--controls", C, "--points", P).stderr).not.toMatch(/note/);
  });

  it("reproduces Table 2 column (4) with --model similarity2", () => {
    const rows = parse(unbend("transform", "--controls", C, "--points", P, "--model", "similarity2").stdout);
    rows.forEach((row, i) => expect({ X: Number(row.X), Y: Number(row.Y) }).toBeNearPoint(table1Tests[i]!.lin, 0.01));
  });

  it("inverse takes the transform's output back to S, t", () => {
    const fwd = parse(unbend("transform", "--controls", C, "--points", P, "--model", "ling1978").stdout);
    const Q = file("q.csv", "id,X,Y\n" + fwd.map((r) => `${r.id},${r.X},${r.Y}`).join("\n") + "\n");
    const r = unbend("inverse", "--controls", C, "--points", Q, "--model", "ling1978");
    expect(r.code).toBe(0);
    parse(r.stdout).forEach((row, i) => {
      expect(Math.abs(Number(row.S) - table1Tests[i]!.S)).toBeLessThan(1e-9);
      expect(Math.abs(Number(row.t) - table1Tests[i]!.t)).toBeLessThan(1e-9);
    });
  });

  it("keeps the input's columns, in any order and case, and quoted fields", () => {
    const c = file(
      "c.csv",
      '\ufeffx,Y,ID,s,T,note,Enabled\r\n0,0.1,A,0,0,"first, west",1\r\n18.5,0,B,13.4,0,,true\r\n41.7,0.4,C,30.6,0,,1\r\n63.2,1.0,D,46.5,0,,1\r\n82.6,1.75,E,60.4,0,,yes\r\n999,999,Z,50,0,,0\r\n',
    );
    const p = file("p.csv", 't,label,id,S\n3.45,"ice, floe",2,40.7\n');
    const r = unbend("transform", "--controls", c, "--points", p, "--model", "ling1978");
    expect(linesOf(r.stderr)).toEqual([expect.stringMatching(noteLine("ling1978"))]);
    const lines = r.stdout.trimEnd().split("\n");
    expect(lines[0]).toBe("t,label,id,S,X,Y");
    expect(lines[1]).toMatch(/^3\.45,"ice, floe",2,40\.7,55\.25\d+,4\.20\d+$/);
  });

  const bad: [string, string, string, RegExp][] = [
    ["text in a number", "id,S,t,X,Y\nA,0,0,0,0\nB,ten,0,1,0\n", "c.csv:3: column S: 'ten' is not a number", /./],
    ["a missing column", "id,S,X,Y\nA,0,0,0\n", "c.csv:1: missing column 't'", /./],
    ["a semicolon file", "id;S;t;X;Y\nA;0;0;0;0\n", "c.csv:1: the header is ';'-separated", /./],
    ["a short row", "id,S,t,X,Y\nA,0,0,0,0\nB,1,0,1\n", "c.csv:3: expected 5 fields as in the header, got 4", /./],
    ["a duplicated id", "id,S,t,X,Y\nA,0,0,0,0\n\nA,1,0,1,0\n", "c.csv:4: id 'A' already used on line 2", /./],
    [
      "duplicate S",
      "id,S,t,X,Y\nA,0,0,0,0\nB,5,0,1,0\nC,5,0,2,0\n",
      "c.csv:4: control C: S = 5 duplicates control B",
      /./,
    ],
    [
      "map X going back",
      "id,S,t,X,Y\nA,0,0,0,0\nB,5,0,1,0\nC,9,0,0.5,1\n",
      "c.csv:4: control C: map X (0.5) does not increase",
      /flightpath/,
    ],
    ["one control", "id,S,t,X,Y\n# only one\nA,0,0,0,0\n", "c.csv:1: need at least 2 enabled controls, got 1", /./],
    ["an unclosed quote", 'id,S,t,X,Y\nA,0,0,0,0\n"B,1,0,1,0\n', "c.csv:3: malformed CSV", /./],
    ["an empty file", "", "c.csv:1: no header row", /./],
  ];
  it.each(bad)("refuses %s: one line, exit 2, no output", (_name, text, message, extra) => {
    const c = file("c.csv", text);
    const r = unbend("transform", "--controls", c, "--points", P, "--model", "ling1978");
    expect(r.code).toBe(2);
    expect(r.stdout).toBe("");
    expect(r.stderr.split("\n").filter(Boolean)).toHaveLength(1);
    expect(r.stderr).toContain(`unbend: ${c.slice(0, -"c.csv".length)}${message}`);
    expect(r.stderr).toMatch(extra);
    expect(r.stderr).not.toMatch(/\bat .*\.ts:\d+/);
  });

  it("refuses a bad points file after a good fit, with no partial output", () => {
    const p = file("p.csv", "id,S,t\n1,4.6,7.8\n2,x,1\n");
    const r = unbend("transform", "--controls", C, "--points", p, "--model", "ling1978");
    expect(r).toEqual({ code: 2, stdout: "", stderr: `unbend: ${p}:3: column S: 'x' is not a number\n` });
  });

  it("refuses a missing file, an unknown model and a bad --k", () => {
    expect(
      unbend("transform", "--controls", join(tmpdir(), "unbend-no-such-dir", "none.csv"), "--points", P).stderr,
    ).toMatch(/none\.csv:1: no such file/);
    const m = unbend("transform", "--controls", C, "--points", P, "--model", "magic");
    expect(m.code).toBe(2);
    expect(m.stderr).toMatch(/^unbend: --model: unknown model 'magic'/);
    expect(unbend("transform", "--controls", C, "--points", P, "--k", "-1").stderr).toBe(
      "unbend: --k: must be a positive number, got '-1'\nTry 'unbend --help' for the usage.\n",
    );
    expect(unbend("rotate").code).toBe(2);
  });

  it("--help and -h print the usage on stdout, --version the version, exit 0", () => {
    for (const flag of ["--help", "-h"]) {
      const r = unbend(flag);
      expect(r.code, flag).toBe(0);
      expect(r.stderr, flag).toBe("");
      expect(r.stdout, flag).toMatch(/^usage:\n(.*\n)* {2}unbend transform --controls C\.csv --points P\.csv/);
    }
    const pkg = JSON.parse(readFileSync(join(root, "package.json"), "utf8")) as { version: string };
    expect(unbend("--version")).toEqual({ code: 0, stdout: `${pkg.version}\n`, stderr: "" });
    // And through npm, as the README runs it.
    expect(npmUnbend("--version")).toEqual({ code: 0, stdout: `${pkg.version}\n`, stderr: "" });
  });

  it("defaults to flightpath, and runs every comparison method by name", () => {
    const r = unbend("transform", "--controls", C, "--points", P);
    expect(r.code).toBe(0);
    // flightpath stays within 0.1 units of the 1978 method on Table 1 (both exact at the controls).
    parse(r.stdout).forEach((row, i) =>
      expect({ X: Number(row.X), Y: Number(row.Y) }).toBeNearPoint(table1Tests[i]!.calc, 0.1),
    );
    expect(unbend("transform", "--controls", C, "--points", P, "--model", "helmert").code).toBe(0);
    // Table 1's controls are collinear in the strip: GDAL says "Degenerate system"; so do we, naming the file.
    const tps = unbend("transform", "--controls", C, "--points", P, "--model", "tps");
    expect(tps.code).toBe(2);
    expect(tps.stdout).toBe("");
    expect(tps.stderr).toMatch(/^unbend: .*table1-controls\.csv:1: tps: the system is singular/);
  });

  it("--k scales the cross-track offset", () => {
    const one = parse(unbend("transform", "--controls", C, "--points", P, "--model", "ling1978", "--k", "1").stdout);
    const two = parse(unbend("transform", "--controls", C, "--points", P, "--model", "ling1978", "--k", "2").stdout);
    // Point 2 lies 3.45 left of a path heading about +X: doubling k moves it about 3.45 further in Y.
    expect(Number(two[1]!.Y) - Number(one[1]!.Y)).toBeCloseTo(3.45, 1);
  });
});
