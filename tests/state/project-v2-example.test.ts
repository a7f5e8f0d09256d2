// docs/projects.md's example file: the page shows the fixture as it is, it reads, and unbend tracks makes legs of it.
import { readFileSync } from "node:fs";
import { describe, expect, it } from "vitest";
import { run } from "../../src/cli/run";
import { currentStripId, readProjectFile, stripsOf, targetTime, derive, chooseStrip } from "../../src/state";

const file = readFileSync(new URL("../fixtures/projects-v2/two-strips.json", import.meta.url), "utf8");
const doc = readFileSync(new URL("../../docs/projects.md", import.meta.url), "utf8");

describe("docs/projects.md's example", () => {
  it("is the fixture, word for word", () => {
    expect(doc).toContain("```json\n" + file.trimEnd() + "\n```");
  });

  it("reads: two strips, the second current, no repairs; times from the start and end and from the marks", () => {
    const { project, repaired, version } = readProjectFile(file);
    expect([version, repaired, currentStripId(project)]).toEqual([2, [], "pass-2"]);
    const [first] = stripsOf(project);
    const p1 = chooseStrip("pass-1")(project);
    const S = derive(p1).targetS[0]!;
    // Start and end: 22 minutes over the 130 km line; T1 at col 520 is S 26, a fifth of the way.
    expect(S).toBeCloseTo(26, 12);
    expect(targetTime(first!, first!.targets[0]!, S)).toEqual({
      time: "2024-03-01T06:04:24-08:00",
      from: "strip",
      extrapolated: false,
    });
  });

  it("gives the legs the page quotes", () => {
    const r = run(["tracks", "--project", "two-strips.json"], () => file);
    expect([r.code, r.stderr]).toEqual([0, ""]);
    const [head, ...rows] = r.stdout.trimEnd().split("\n");
    const cols = head!.split(",");
    const f1 = Object.fromEntries(rows[0]!.split(",").map((v, i) => [cols[i]!, v]));
    expect(f1.floe).toBe("F1");
    expect(Number(f1.distance_km).toFixed(1)).toBe("10.4");
    expect(Number(f1.direction_deg).toFixed(1)).toBe("59.6");
    expect(Number(f1.dt_h).toFixed(2)).toBe("24.19");
    expect(Number(f1.speed_km_day).toFixed(1)).toBe("10.3");
    expect(Number(f1.sigma_km).toFixed(2)).toBe("0.37");
    expect(rows[1]!.split(",")[5]).toBe("2024-03-02T06:27:00-08:00");
  });

  it("without --strip-id, transform refuses with the line the page quotes", () => {
    const r = run(["transform", "--project", "P.json", "--points", "t.csv"], (f) =>
      f === "P.json" ? file : "id,col,row\nA,1,2\n",
    );
    expect(doc).toContain("`" + r.stderr.trimEnd() + "`");
  });
});
