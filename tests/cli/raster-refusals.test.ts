import { existsSync, mkdirSync, mkdtempSync, readdirSync, writeFileSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import { beforeAll, describe, expect, it } from "vitest";
import { loadProjections } from "../../src/crs";
import { writeAtomically } from "../../src/cli/atomic";
import { runRaster } from "../../src/cli/raster-run";
import { root, unbend } from "./spawn";

/**
 * Every refusal of rectify and geoloc: the contract's one line on stderr (`unbend: file:line:
 * what`, or a usage problem and a hint), exit 2, nothing on stdout, and no file left in the
 * output folder. The file cases are in tests/fixtures/bad (INDEX.md).
 */
const bad = (name: string) => join(root, "tests/fixtures/bad", name);
const chukchi = join(root, "public/samples/chukchi/project.json"),
  chukchiStrip = join(root, "public/samples/chukchi/strip.png");
const tiny = join(root, "tests/fixtures/cli/raster-tiny-4x3.json"),
  palette = bad("scan-palette.png");

async function run(...argv: string[]) {
  let stdout = "",
    stderr = "";
  const code = await runRaster(
    argv,
    (s) => (stdout += s),
    (s) => (stderr += s),
  );
  return { code, stdout, stderr };
}

beforeAll(() => loadProjections());

describe("rectify and geoloc refuse bad input with one line and exit 2, leaving nothing behind", () => {
  const dir = mkdtempSync(join(tmpdir(), "unbend-refusals-"));
  const out = join(dir, "out.tif");

  const cases: [string, string[], RegExp][] = [
    [
      "a file that is no image",
      ["rectify", "--project", tiny, "--strip", bad("scan-not-an-image.png"), "--out", out],
      /scan-not-an-image\.png:1: not a TIFF, PNG or JPEG image/,
    ],
    [
      "a truncated PNG",
      ["rectify", "--project", tiny, "--strip", bad("scan-truncated.png"), "--out", out],
      /scan-truncated\.png:1: the PNG could not be decoded: /,
    ],
    [
      "a float TIFF",
      ["rectify", "--project", tiny, "--strip", bad("scan-float32.tif"), "--out", out],
      /scan-float32\.tif:1: a TIFF of 32-bit float samples: only 8- and 16-bit unsigned are read/,
    ],
    [
      "a scan of another size than the project's strip",
      ["rectify", "--project", chukchi, "--strip", palette, "--out", out],
      /scan-palette\.png:1: the image is 4 x 3 pixels, but the project's strip \('strip\.png'\) is 2500 x 1000/,
    ],
    [
      "a project with no strip image",
      ["rectify", "--project", bad("raster-no-strip-image.json"), "--strip", palette, "--out", out],
      /raster-no-strip-image\.json:\d+: project\.strip: the project names no strip image/,
    ],
    [
      "a CRS with no GeoTIFF form",
      ["rectify", "--project", bad("raster-robinson-crs.json"), "--strip", palette, "--out", out],
      /raster-robinson-crs\.json:29: project\.map\.crs: the projection 'robin' has no GeoTIFF form here/,
    ],
    [
      "an output too large",
      ["rectify", "--project", chukchi, "--strip", chukchiStrip, "--out", out, "--pixel", "0.0005"],
      /out\.tif:1: the output would be \d+ x \d+ pixels of 0\.0005, \d+\.\d GB: more than the 4 GB a classic TIFF holds here/,
    ],
    [
      "an output side too long",
      ["rectify", "--project", chukchi, "--strip", chukchiStrip, "--out", out, "--pixel", "0.0002"],
      /a side over 500000 pixels/,
    ],
    [
      "an output that is not .tif",
      ["rectify", "--project", tiny, "--strip", palette, "--out", join(dir, "out.png")],
      /out\.png:1: --out must name a \.tif or \.tiff file/,
    ],
    [
      "an output in a missing folder",
      ["rectify", "--project", tiny, "--strip", palette, "--out", join(dir, "nowhere", "out.tif")],
      /--out: no such folder/,
    ],
    [
      "a missing scan",
      ["rectify", "--project", tiny, "--strip", join(dir, "missing.png"), "--out", out],
      /missing\.png:1: no such file/,
    ],
    [
      "a project that is not JSON",
      ["rectify", "--project", bad("project-not-json.json"), "--strip", palette, "--out", out],
      /project-not-json\.json:\d+: /,
    ],
    [
      "geoloc into a file, not a folder",
      ["geoloc", "--project", tiny, "--strip", palette, "--out", out],
      /out\.tif:1: --out must name an existing folder/,
    ],
    [
      "geoloc of a palette image",
      ["geoloc", "--project", tiny, "--strip", palette, "--out", dir],
      /scan-palette\.png:1: a palette image: geoloc passes bands through as they are/,
    ],
  ];
  it.each(cases)("%s", async (_, argv, message) => {
    const r = await run(...argv);
    expect(r.code).toBe(2);
    expect(r.stdout).toBe("");
    expect(r.stderr).toMatch(message);
    expect(r.stderr.trim().split("\n")).toHaveLength(1);
    expect(readdirSync(dir)).toEqual([]);
  });

  const usage: [string, string[], string][] = [
    [
      "a negative pixel",
      ["rectify", "--project", tiny, "--strip", palette, "--out", out, "--pixel", "-1"],
      "--pixel must be a positive number, got '-1'",
    ],
    [
      "a fractional step",
      ["geoloc", "--project", tiny, "--strip", palette, "--out", dir, "--step", "2.5"],
      "--step must be a whole number of pixels, got '2.5'",
    ],
    [
      "an unknown option",
      ["rectify", "--project", tiny, "--strip", palette, "--out", out, "--step", "4"],
      "unknown option '--step' for rectify",
    ],
    [
      "--nearest on geoloc",
      ["geoloc", "--project", tiny, "--strip", palette, "--out", dir, "--nearest"],
      "unknown option '--nearest' for geoloc",
    ],
    ["no --strip", ["rectify", "--project", tiny, "--out", out], "rectify needs --strip"],
    [
      "an unknown model",
      ["rectify", "--project", tiny, "--strip", palette, "--out", out, "--model", "magic"],
      "unknown model 'magic'",
    ],
  ];
  it.each(usage)("%s: the problem, then the hint (as transform's flag errors)", async (_, argv, message) => {
    const r = await run(...argv);
    expect(r.code).toBe(2);
    expect(r.stderr).toBe(`unbend: ${message}\nTry 'unbend --help' for the usage.\n`);
    expect(readdirSync(dir)).toEqual([]);
  });

  it("a world file's place taken by a folder: refused before anything is written", async () => {
    const sub = mkdtempSync(join(tmpdir(), "unbend-refusals-tfw-"));
    mkdirSync(join(sub, "out.tfw"));
    const r = await run("rectify", "--project", tiny, "--strip", palette, "--out", join(sub, "out.tif"));
    expect(r.code).toBe(2);
    expect(r.stderr).toMatch(/out\.tfw:1: is a folder: it cannot be written over/);
    expect(readdirSync(sub)).toEqual(["out.tfw"]);
  });

  it("a failure while writing removes the partial files and leaves the targets as they were", async () => {
    const sub = mkdtempSync(join(tmpdir(), "unbend-refusals-partial-"));
    writeFileSync(join(sub, "b.tfw"), "old\n");
    const failing = writeAtomically([join(sub, "a.tif"), join(sub, "b.tfw")], async (temp) => {
      writeFileSync(temp(join(sub, "a.tif")), "half");
      throw new Error("disk full");
    });
    await expect(failing).rejects.toThrow("disk full");
    expect(readdirSync(sub)).toEqual(["b.tfw"]);
  });

  it("as the command line runs it: one line on stderr, exit 2, nothing on stdout", () => {
    const r = unbend("rectify", "--project", tiny, "--strip", bad("scan-not-an-image.png"), "--out", out);
    expect(r.code).toBe(2);
    expect(r.stdout).toBe("");
    expect(r.stderr).toBe(
      `unbend: ${bad("scan-not-an-image.png")}:1: not a TIFF, PNG or JPEG image (its first bytes are none of theirs)\n`,
    );
    expect(existsSync(out)).toBe(false);
  });
});
