import { mkdtempSync, readFileSync, writeFileSync, existsSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import { encode } from "fast-png";
import { describe, expect, it } from "vitest";
import { lineAt } from "../../src/io/json-path";
import { runRaster } from "../../src/cli/raster-run";
import { HINT, run } from "../../src/cli/run";
import { addStrip, readProject, stripsOf, withStrips, writeProject, type Project } from "../../src/state";
import { DOT_HEIGHT, DOT_WIDTH, dotProject, dotStrip } from "../raster/dots";
import { twoPasses } from "./two-passes";

/**
 * `--strip-id` on a project of several strips: transform, inverse, rectify and geoloc work on the
 * strip named, exactly as on a project of that strip alone (today's one-strip behaviour, the
 * reference); with several strips and none named, one line listing them.
 */
const files = new Map<string, string>();
const read = (path: string) => {
  const text = files.get(path);
  if (text === undefined) throw Object.assign(new Error("absent"), { code: "ENOENT" });
  return text;
};
const { project } = twoPasses();
const [a, b] = stripsOf(project);
files.set("two.json", writeProject(project));
/** Strip i alone, as a project of one strip (written as version 1 would be read: no others). */
const alone = (i: number) => writeProject(withStrips(project, [stripsOf(project)[i]!], 0));
files.set("a.json", alone(0));
files.set("b.json", alone(1));
files.set("t.csv", "id,col,row\nP1,500,400\nP2,1800,900\n");
files.set("q.csv", "id,X,Y\nQ1,40,5\nQ2,90,-10\n");
const line = (text: string, needle: string) => text.split("\n").findIndex((l) => l.includes(needle)) + 1;

describe("--strip-id, in process", () => {
  it("transform and inverse on the strip named give what that strip alone gives", () => {
    for (const [cmd, points] of [
      ["transform", "t.csv"],
      ["inverse", "q.csv"],
    ] as const) {
      for (const [id, single] of [
        ["A", "a.json"],
        ["B", "b.json"],
      ] as const) {
        const r = run([cmd, "--project", "two.json", "--points", points, "--strip-id", id], read);
        expect(r.code, r.stderr).toBe(0);
        expect(r).toEqual(run([cmd, "--project", single, "--points", points], read));
      }
    }
    // The two strips are two fits: not the same numbers.
    const ta = run(["transform", "--project", "two.json", "--points", "t.csv", "--strip-id", "A"], read).stdout;
    expect(ta).not.toBe(
      run(["transform", "--project", "two.json", "--points", "t.csv", "--strip-id", "B"], read).stdout,
    );
  });

  it("several strips and none named, or an id no strip has: one line on the strips' line, listing them", () => {
    const text = files.get("two.json")!;
    const at = line(text, '"strips"');
    expect(run(["transform", "--project", "two.json", "--points", "t.csv"], read)).toEqual({
      code: 2,
      stdout: "",
      stderr: `unbend: two.json:${at}: the project has 2 strips: name one with --strip-id (A ("pass A"), B ("pass B"))\n`,
    });
    expect(run(["inverse", "--project", "two.json", "--points", "q.csv", "--strip-id", "C"], read)).toEqual({
      code: 2,
      stdout: "",
      stderr: `unbend: two.json:${at}: --strip-id C: the project has no such strip (its strips: A ("pass A"), B ("pass B"))\n`,
    });
    // A project of one strip: implied, and named by its id (S1 where the file gives none).
    files.set("v1.json", readFileSync(new URL("../fixtures/projects-v1/chukchi-planar.json", import.meta.url), "utf8"));
    const implied = run(["transform", "--project", "v1.json", "--points", "t.csv"], read);
    expect(implied.code).toBe(0);
    expect(run(["transform", "--project", "v1.json", "--points", "t.csv", "--strip-id", "S1"], read)).toEqual(implied);
    expect(run(["transform", "--project", "v1.json", "--points", "t.csv", "--strip-id", "A"], read).stderr).toBe(
      "unbend: v1.json:4: --strip-id A: the project has no such strip (its strips: S1)\n",
    );
    expect(run(["transform", "--controls", "c.csv", "--points", "t.csv", "--strip-id", "A"], read).stderr).toBe(
      `unbend: --strip-id: names a strip of a project: give --project (a controls file is one strip)\n${HINT}\n`,
    );
  });

  it("a refused fit is reported on the line of the named strip's controls", () => {
    const one: Project = withStrips(project, [a!, { ...b!, controls: b!.controls.slice(0, 1) }], 0);
    const text = writeProject(one);
    files.set("b-one.json", text);
    const r = run(["transform", "--project", "b-one.json", "--points", "t.csv", "--strip-id", "B"], read);
    expect(r.code).toBe(2);
    const controlsB = lineAt(text, text.lastIndexOf('"controls"'));
    expect(r.stderr).toBe(`unbend: b-one.json:${controlsB}: need at least 2 enabled controls, got 1\n`);
    // Strip A is still fine.
    expect(run(["transform", "--project", "b-one.json", "--points", "t.csv", "--strip-id", "A"], read).code).toBe(0);
  });
});

describe("--strip-id for rectify and geoloc", { timeout: 60_000 }, () => {
  const dir = mkdtempSync(join(tmpdir(), "unbend-strip-id-"));
  const dots = dotStrip();
  const single = join(dir, "dots.json");
  writeFileSync(single, JSON.stringify(dotProject(dots, { kind: "planar" })));
  const dotsProject = readProject(readFileSync(single, "utf8"));
  // The dots strip second, after a strip of other controls (the first shifted a pixel).
  const first = {
    ...dotsProject,
    controls: dotsProject.controls.map((c) => ({ ...c, strip: [c.strip[0] + 1, c.strip[1]] as const })),
  };
  const two = join(dir, "two.json");
  writeFileSync(two, writeProject(addStrip({ ...dotsProject, strip: { ...dotsProject.strip, id: "dots" } })(first)));
  const scan = join(dir, "dots.png");
  writeFileSync(scan, encode({ width: DOT_WIDTH, height: DOT_HEIGHT, data: dots.grey, channels: 1, depth: 8 }));
  const raster = async (argv: string[]) => {
    let stderr = "";
    const code = await runRaster(
      argv,
      () => {},
      (s) => (stderr += s),
    );
    return { code, stderr };
  };

  it("rectify of the strip named writes the bytes rectify of that strip alone writes", async () => {
    expect(await raster(["rectify", "--project", single, "--strip", scan, "--out", join(dir, "one.tif")])).toEqual({
      code: 0,
      stderr: expect.any(String),
    });
    const r = await raster([
      "rectify",
      "--project",
      two,
      "--strip",
      scan,
      "--out",
      join(dir, "two.tif"),
      "--strip-id",
      "dots",
    ]);
    expect(r.code, r.stderr).toBe(0);
    expect(readFileSync(join(dir, "two.tif"))).toEqual(readFileSync(join(dir, "one.tif")));
    const s1 = await raster([
      "rectify",
      "--project",
      two,
      "--strip",
      scan,
      "--out",
      join(dir, "s1.tif"),
      "--strip-id",
      "S1",
    ]);
    expect(s1.code).toBe(0);
    expect(readFileSync(join(dir, "s1.tif"))).not.toEqual(readFileSync(join(dir, "one.tif")));
  });

  it("none named on several strips: one line, exit 2, nothing written", async () => {
    for (const cmd of ["rectify", "geoloc"]) {
      const out = cmd === "rectify" ? join(dir, "none.tif") : dir;
      const r = await raster([cmd, "--project", two, "--strip", scan, "--out", out]);
      expect(r.code).toBe(2);
      expect(r.stderr).toMatch(
        /^unbend: .*two\.json:\d+: the project has 2 strips: name one with --strip-id \(S1, dots\)\n$/,
      );
    }
    expect(existsSync(join(dir, "none.tif"))).toBe(false);
    const g = await raster(["geoloc", "--project", two, "--strip", scan, "--out", dir, "--strip-id", "dots"]);
    expect(g.code, g.stderr).toBe(0);
  });
});
