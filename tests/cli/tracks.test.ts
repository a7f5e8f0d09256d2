import { readFileSync } from "node:fs";
import { describe, expect, it } from "vitest";
import { lineAt } from "../../src/io/json-path";
import proj4 from "proj4";
import { HINT, run } from "../../src/cli/run";
import { resolveCrs } from "../../src/crs";
import { setStripTime, stripsOf, withStrips, writeProject, type Project, type Strip } from "../../src/state";
import { tracksCsvHeader } from "../../src/tracks";
import { twoPasses } from "./two-passes";

/**
 * `unbend tracks` in process (run() is pure apart from reading files), on two simulated passes a
 * day apart over drifting ice: the legs against the simulator's truth, the warnings, the
 * refusals. tracks-spawn.test.ts runs it as users do.
 */
const files = new Map<string, string>();
const read = (path: string) => {
  const text = files.get(path);
  if (text === undefined) throw Object.assign(new Error("absent"), { code: "ENOENT" });
  return text;
};
const { project, legs, onlyA } = twoPasses();
files.set("p.json", writeProject(project));

const table = (stdout: string) => {
  const [head, ...rows] = stdout.trimEnd().split("\n");
  const cols = head!.split(",");
  return rows.map((r) => Object.fromEntries(r.split(",").map((v, i) => [cols[i]!, v])));
};
/** The project with strip `i` changed. */
const editStrip = (p: Project, i: number, f: (s: Strip) => Strip): Project => {
  const strips = stripsOf(p);
  strips[i] = f(strips[i]!);
  return withStrips(p, strips, 1);
};
/** The line of the last line holding `needle`. */
const lineOf = (text: string, needle: string) => lineAt(text, text.lastIndexOf(needle));

describe("unbend tracks, in process", () => {
  it("legs of two simulated passes a day apart: dX, dY within 60 m and dt within 0.1 s of the simulator's truth", () => {
    const r = run(["tracks", "--project", "p.json"], read);
    expect(r.code).toBe(0);
    expect(r.stdout.split("\n")[0]).toBe(tracksCsvHeader(false).join(","));
    const rows = table(r.stdout);
    expect(rows.map((x) => x.floe)).toEqual(legs.map((l) => l.floe));
    let worst = 0;
    rows.forEach((row, i) => {
      const truth = legs[i]!;
      expect(row).toMatchObject({ leg: "1", strip_from: "A", strip_to: "B" });
      worst = Math.max(worst, Math.hypot(Number(row.dX_km) - truth.dXKm, Number(row.dY_km) - truth.dYKm));
      expect(Math.abs(Number(row.dt_h) - truth.dtHours) * 3600).toBeLessThan(0.1);
      // The truth's drift is 8 to 11 km a day; the leg's speed is its distance over its dt.
      expect(Number(row.speed_km_day)).toBeCloseTo((Number(row.distance_km) / Number(row.dt_h)) * 24, 9);
      // Each strip's error estimate (flightpath's leave-one-out) gives the leg's.
      expect(Number(row.sigma_km)).toBeGreaterThan(0);
    });
    expect(worst).toBeLessThan(0.06);
    // Times are the strips' at each floe's S, written in the marks' zone (UTC).
    expect(rows[0]!.time_from).toMatch(/^2024-03-01T06:\d\d:\d\d(\.\d{3})?Z$/);
    expect(r.stderr).toContain(
      `unbend: warning: 2 floes are seen on one strip only, so they have no leg: ${[...onlyA, "F8"].join(", ")}\n`,
    );
  });

  it("each strip's own model and k; --model fits every strip with one (affine: no error estimate, larger errors)", () => {
    const own = table(run(["tracks", "--project", "p.json"], read).stdout);
    const affine = run(["tracks", "--project", "p.json", "--model", "affine"], read);
    expect(affine.code).toBe(0);
    const rows = table(affine.stdout);
    expect(rows.every((x) => x.sigma_km === "")).toBe(true);
    const err = (xs: typeof rows) =>
      Math.max(...xs.map((x, i) => Math.hypot(Number(x.dX_km) - legs[i]!.dXKm, Number(x.dY_km) - legs[i]!.dYKm)));
    expect(err(rows)).toBeGreaterThan(5 * err(own));
    // A strip's own model is what --model would give it.
    files.set("b-affine.json", writeProject(editStrip(project, 1, (s) => ({ ...s, model: "affine" }))));
    const mixed = table(run(["tracks", "--project", "b-affine.json"], read).stdout);
    const allAffine = table(run(["tracks", "--project", "p.json", "--model", "affine"], read).stdout);
    expect(mixed.map((x) => x.X_to)).toEqual(allAffine.map((x) => x.X_to));
    expect(mixed.map((x) => x.X_from)).toEqual(own.map((x) => x.X_from));
  });

  it("times beyond a strip's marks are extrapolated and said, floe by floe", () => {
    const short = editStrip(project, 1, (s) => {
      const marks = s.strip.time && "marks" in s.strip.time ? s.strip.time.marks : [];
      return { ...s, strip: { ...s.strip, time: { marks: marks.slice(2, 4) } } };
    });
    files.set("short.json", writeProject(short));
    const r = run(["tracks", "--project", "short.json"], read);
    expect(r.code).toBe(0);
    // Marks at S 40 and 60 only: F2 lies between them on B, the others beyond.
    expect(r.stderr).toContain(
      "unbend: warning: strip B: the times of 6 floes lie beyond its time marks, extrapolated at the rate of the nearest two: F3, F4, F5, F6, F7, F8\n",
    );
    // The film's rate between S 40 and 60 is nearly its rate everywhere: dt still within 10 s.
    table(r.stdout).forEach((row, i) => expect(Math.abs(Number(row.dt_h) - legs[i]!.dtHours) * 3600).toBeLessThan(10));
  });

  it("a target's own time wins over its strip's", () => {
    const typed = editStrip(project, 1, (s) => ({
      ...s,
      targets: s.targets.map((t) => (t.floe === "F2" ? { ...t, time: "2024-03-02T00:00-06:00" } : t)),
    }));
    files.set("typed.json", writeProject(typed));
    const rows = table(run(["tracks", "--project", "typed.json"], read).stdout);
    const f2 = rows.find((x) => x.floe === "F2")!;
    expect(f2.time_to).toBe("2024-03-02T00:00-06:00");
    // 2024-03-02T06:00Z less the first sighting's time.
    const from = Date.parse(f2.time_from!);
    expect(Number(f2.dt_h)).toBeCloseTo((Date.UTC(2024, 2, 2, 6) - from) / 3_600_000, 9);
  });

  it("on a geographic map: lon/lat beside X, Y, distances on the ellipsoid, and GeoJSON (a line per floe, a point per sighting)", () => {
    const polar = resolveCrs("EPSG:3413") as string;
    const [x0, y0] = proj4("EPSG:4326", polar, [-166, 70]);
    const toLonLat = ([X, Y]: readonly [number, number]) =>
      proj4(polar, "EPSG:4326", [x0! + X * 1000, y0! + Y * 1000]) as [number, number];
    const geo: Project = withStrips(
      { ...project, map: { kind: "geographic", crs: "EPSG:3413", tiles: { url: "", attribution: "" } } },
      stripsOf(project).map((s) => ({ ...s, controls: s.controls.map((c) => ({ ...c, map: toLonLat(c.map) })) })),
      1,
    );
    files.set("geo.json", writeProject(geo));
    const csv = run(["tracks", "--project", "geo.json"], read);
    expect(csv.code).toBe(0);
    const rows = table(csv.stdout);
    expect(Object.keys(rows[0]!)).toEqual(tracksCsvHeader(true));
    // EPSG:3413 is true to scale at 70 N: the km of the flat sample within 1%.
    const flat = table(run(["tracks", "--project", "p.json"], read).stdout);
    rows.forEach((row, i) => expect(Number(row.distance_km) / Number(flat[i]!.distance_km)).toBeCloseTo(1, 2));
    const gj = run(["tracks", "--project", "geo.json", "--format", "geojson"], read);
    expect(gj.code).toBe(0);
    const fc = JSON.parse(gj.stdout);
    const kinds = fc.features.map((f: { properties: { kind: string } }) => f.properties.kind);
    expect(kinds.filter((k: string) => k === "track")).toHaveLength(legs.length);
    expect(kinds.filter((k: string) => k === "sighting")).toHaveLength(2 * legs.length + 2);
    const line = fc.features.find((f: { properties: { kind: string } }) => f.properties.kind === "track");
    expect(line.geometry.type).toBe("LineString");
    expect(line.geometry.coordinates).toHaveLength(2);
    expect(line.properties.strips).toEqual(["A", "B"]);
  });

  it("an empty table and a warning when no target carries a floe id (a project of version 1)", () => {
    files.set("v1.json", readFileSync(new URL("../fixtures/projects-v1/chukchi-planar.json", import.meta.url), "utf8"));
    const r = run(["tracks", "--project", "v1.json"], read);
    expect(r.code).toBe(0);
    expect(r.stdout).toBe(tracksCsvHeader(false).join(",") + "\n");
    expect(r.stderr).toBe(
      "unbend: warning: no target of the project carries a floe id, so there is nothing to track (strips: S1)\n",
    );
  });

  it("refusals: one line on the file and line of what is wrong, exit 2, nothing on stdout", () => {
    const refused = (name: string, p: Project, args: string[] = []) => {
      const text = writeProject(p);
      files.set(name, text);
      const r = run(["tracks", "--project", name, ...args], read);
      expect(r.code, r.stderr).toBe(2);
      expect(r.stdout).toBe("");
      expect(r.stderr.split("\n")).toHaveLength(2);
      return { stderr: r.stderr, text };
    };
    // A floe on a strip with no time, and no time of its own.
    const untimed = refused("untimed.json", setStripTime(undefined)(project));
    expect(untimed.stderr).toBe(
      `unbend: untimed.json:${lineOf(untimed.text, '"id": "T2"') - 1}: project.strips[1].targets[0]: floe F2 has no time: give the target its time, or the strip its start and end (or time marks)\n`,
    );
    // A typed time without a zone.
    const zoneless = refused(
      "zoneless.json",
      editStrip(project, 0, (s) => ({
        ...s,
        targets: s.targets.map((t, i) => (i === 2 ? { ...t, time: "2024-03-01 06:10" } : t)),
      })),
    );
    expect(zoneless.stderr).toBe(
      `unbend: zoneless.json:${lineOf(zoneless.text, '"2024-03-01 06:10"')}: project.strips[0].targets[2].time: '2024-03-01 06:10' has no time zone: add Z for UTC or the offset, e.g. 2024-03-01 06:10Z or 2024-03-01 06:10-08:00\n`,
    );
    // A strip whose controls the model refuses: the line of its controls.
    const one = refused(
      "one.json",
      editStrip(project, 0, (s) => ({ ...s, controls: s.controls.slice(0, 1) })),
    );
    expect(one.stderr).toMatch(/^unbend: one\.json:(\d+): project\.strips\[0\]\.controls(\[0\])?: /);
    expect(Number(/:(\d+):/.exec(one.stderr)![1])).toBe(
      one.text.split("\n").findIndex((l) => l.includes('"controls"')) + 1,
    );
    // GeoJSON of a planar map.
    const planar = refused("planar.json", project, ["--format", "geojson"]);
    expect(planar.stderr).toBe(
      `unbend: planar.json:${lineOf(planar.text, '"kind": "planar"')}: --format geojson: GeoJSON needs longitude and latitude (RFC 7946), and a planar map has no geographic reference: export CSV instead\n`,
    );
  });

  it("usage: --project is required, and transform's flags are not tracks'", () => {
    expect(run(["tracks"], read).stderr).toBe(`unbend: tracks: --project is required\n${HINT}\n`);
    expect(run(["tracks", "--project", "p.json", "--points", "x.csv"], read).stderr).toBe(
      `unbend: --points: unknown option\n${HINT}\n`,
    );
    expect(run(["tracks", "--project", "p.json", "--k", "2"], read).code).toBe(2);
    expect(run(["tracks", "--project", "p.json", "--format", "kml"], read).stderr).toBe(
      `unbend: --format: must be csv or geojson, got 'kml'\n${HINT}\n`,
    );
  });
});
