import { mkdtempSync, symlinkSync, writeFileSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import { describe, expect, it } from "vitest";
import { bash, root } from "./spawn";

/**
 * The command line spawned as users run it, at scale and under abuse: a long file in a small
 * heap, a device as input, a reader that goes away, a full disk, a closed stdout, a file name
 * with a newline, and relative paths from another directory.
 */

const dir = mkdtempSync(join(tmpdir(), "unbend-abuse-"));
const put = (name: string, text: string) => {
  writeFileSync(join(dir, name), text);
  return join(dir, name);
};
const C = join(root, "tests/fixtures/cli/table1-controls.csv");
/** n points along Table 1's controls (S 0 to 60), id P<i> on line i + 2. */
const points = (n: number) =>
  ["id,S,t", ...Array.from({ length: n }, (_, i) => `P${i},${((60 * i) / n).toFixed(6)},${(i % 9) - 4}`)].join("\n") +
  "\n";
const ROWS = 400_000;
const long = put("long.csv", points(ROWS));
const run = (args: string, more = "") => `$UNBEND transform --controls ${C} --points ${args} --model ling1978 ${more}`;

// Each spawn costs seconds (npm, then tsx), more on a loaded machine.
describe("the command line at scale and under abuse", { timeout: 240_000 }, () => {
  it("streams 400,000 points through a 128 MB heap (the whole-file reader needed about 45 x the file)", () => {
    const r = bash(`${run(long)} | wc -l; echo "rc=\${PIPESTATUS[0]}"`, {
      env: { NODE_OPTIONS: "--max-old-space-size=128" },
    });
    expect(r.stderr).toMatch(/^(unbend: (note|warning): .*\n)*$/);
    expect(r.stdout).toBe(`${ROWS + 1}\nrc=0\n`);
  });

  it("names a bad row at the end by its line, and writes nothing, in the same heap", () => {
    const bad = put("bad.csv", points(ROWS) + "Z,1,one\n");
    const r = bash(`${run(bad)} | wc -c; echo "rc=\${PIPESTATUS[0]}"`, {
      env: { NODE_OPTIONS: "--max-old-space-size=128" },
    });
    expect(r.stdout).toBe("0\nrc=2\n");
    expect(r.stderr).toBe(`unbend: ${bad}:${ROWS + 2}: column t: 'one' is not a number\n`);
  });

  it("refuses a device as the points file at once, in one line", () => {
    const r = bash(`${run("/dev/zero")}; echo "rc=$?"`, { timeout: 60_000 });
    expect(r.signal).toBeNull();
    expect(r.stdout).toBe("rc=2\n");
    expect(r.stderr).toBe(
      "unbend: /dev/zero:1: is not a regular file (a device, pipe or socket): give the name of a file\n",
    );
  });

  it("ends quietly, exit 0, when the reader goes away (head -1: EPIPE)", () => {
    const r = bash(`${run(long)} | head -1; echo "rc=\${PIPESTATUS[0]}"`);
    expect(r.stdout).toBe("id,S,t,X,Y\nrc=0\n");
    expect(r.stderr).not.toMatch(/EPIPE|Error|at /);
  });

  it("says a full disk in one line, exit 2 (ENOSPC)", () => {
    const r = bash(`${run(long)} > /dev/full; echo "rc=$?"`);
    expect(r.stdout).toBe("rc=2\n");
    expect(r.stderr).toBe("unbend: cannot write the output: no space left on the device (ENOSPC)\n");
  });

  it("refuses to run with stdout closed (>&-), exit 2, where the output would be lost", () => {
    const r = bash(`${run(long)} >&-; echo "rc=$?" >&2`);
    expect(r.stderr).toBe(
      "unbend: stdout is closed, so the output would be lost: redirect it to a file (or to /dev/null)\nrc=2\n",
    );
    // > /dev/null is asked for, and is not refused.
    expect(bash(`${run(long)} > /dev/null; echo "rc=$?"`).stdout).toBe("rc=0\n");
  });

  it("keeps a message on one line when the file name holds a newline", () => {
    const name = put("bad\nname.csv", "id,S,t\nA,x,1\n");
    const r = bash(`${run('"$NAME"')}; echo "rc=$?"`, { env: { NAME: name } });
    expect(r.stdout).toBe("rc=2\n");
    expect(r.stderr).toBe(`unbend: ${JSON.stringify(name)}:2: column S: 'x' is not a number\n`);
  });
});

describe("relative paths from the caller's directory", { timeout: 240_000 }, () => {
  const here = mkdtempSync(join(tmpdir(), "unbend-here-"));
  writeFileSync(join(here, "c.csv"), "id,S,t,X,Y\nA,0,0,0,0.1\nB,13.4,0,18.5,0\nC,30.6,0,41.7,0.4\n");
  writeFileSync(join(here, "p.csv"), "id,S,t\nq,4.6,7.8\n");
  symlinkSync(join(root, "bin/unbend.js"), join(here, "unbend"));
  const args = "transform --controls c.csv --points p.csv --model helmert";

  it.each([
    ["npm run from another directory (INIT_CWD)", `npm --prefix ${root} run --silent unbend -- ${args}`],
    ["the bin by its path", `node ${join(root, "bin/unbend.js")} ${args}`],
    ["the bin through a symlink, as npm link makes it", `./unbend ${args}`],
    ["npx", `npx --prefix ${root} --no unbend ${args}`],
  ])("%s", (_how, command) => {
    const r = bash(`${command}; echo "rc=$?"`, { cwd: here });
    expect(r.stderr).toBe("");
    expect(r.stdout).toMatch(/^id,S,t,X,Y\nq,4\.6,7\.8,[-\d.e]+,[-\d.e]+\nrc=0\n$/);
  });
});
