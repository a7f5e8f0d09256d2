import { dirname } from "node:path";
import { describe, expect, it } from "vitest";
import { run } from "../../src/cli/run";
import { writeProject } from "../../src/state";
import { bash, scratch, unbend } from "./spawn";
import { twoPasses } from "./two-passes";

/** `unbend tracks` and `--strip-id` spawned as users run them: the same bytes as in process, the contract's errors. */
const file = scratch("unbend-cli-tracks-");
const text = writeProject(twoPasses().project);
const P = file("two.json", text);
const T = file("t.csv", "id,col,row\nP1,500,400\n");

// Each spawn costs about 2 s (npm, then tsx).
describe("unbend tracks, spawned", { timeout: 120_000 }, () => {
  it("prints the legs on stdout as run() does, the warnings on stderr", () => {
    const r = unbend("tracks", "--project", P);
    const inProcess = run(["tracks", "--project", P], () => text);
    expect(r.code).toBe(0);
    expect(r.stdout).toBe(inProcess.stdout);
    expect(r.stderr).toBe(inProcess.stderr);
    expect(r.stdout.split("\n")[0]).toMatch(/^floe,leg,strip_from,time_from,strip_to,time_to,/);
  });

  it("a refusal is one line, exit 2, and a file stdout is appended to is left as it was", () => {
    const r = bash(
      `echo kept > out.csv; $UNBEND tracks --project ${P} --format geojson >> out.csv; echo "code $?"; cat out.csv`,
      {
        cwd: dirname(P),
      },
    );
    expect(r.stdout).toBe("code 2\nkept\n");
    expect(r.stderr).toMatch(/^unbend: .*two\.json:\d+: --format geojson: GeoJSON needs longitude and latitude/);
    expect(r.stderr.trimEnd().split("\n")).toHaveLength(1);
  });

  it("transform on a project of several strips without --strip-id: one line listing them, exit 2", () => {
    const r = unbend("transform", "--project", P, "--points", T);
    expect(r.code).toBe(2);
    expect(r.stdout).toBe("");
    expect(r.stderr).toMatch(
      /^unbend: .*two\.json:\d+: the project has 2 strips: name one with --strip-id \(A \("pass A"\), B \("pass B"\)\)\n$/,
    );
    const ok = unbend("transform", "--project", P, "--points", T, "--strip-id", "B");
    expect(ok.code).toBe(0);
    expect(ok.stdout).toBe(
      run(["transform", "--project", P, "--points", T, "--strip-id", "B"], (f) =>
        f === P ? text : "id,col,row\nP1,500,400\n",
      ).stdout,
    );
  });
});
