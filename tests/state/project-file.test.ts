import { readFileSync } from "node:fs";
import { describe, expect, it } from "vitest";
import { ProjectError, autosaveKey, derive, readProject, writeProject, type Project } from "../../src/state";
import { readLing1978 } from "../../src/ui/sample";

const project: Project = readLing1978(
  readFileSync(new URL("../../public/samples/ling1978-table1.csv", import.meta.url), "utf8"),
).project;

describe("project file", () => {
  it("round-trips a project exactly", () => {
    expect(readProject(writeProject(project))).toEqual(project);
    const crabbed = { ...project, crabDegrees: -3.25 };
    expect(readProject(writeProject(crabbed))).toEqual(crabbed);
    expect(autosaveKey("Ling 1978, Alaska")).toBe("unbend:project:Ling 1978, Alaska");
  });

  it("opens a file whose target has a control's id with the target renamed, as a targets import does", () => {
    const d = JSON.parse(writeProject(project));
    const control = d.project.strips[0].controls[0].id as string;
    d.project.strips[0].targets[1].id = control;
    d.project.strips[0].targets[2].id = `${control}_1`;
    const read = readProject(JSON.stringify(d));
    expect(read.controls.map((c) => c.id)).toEqual(project.controls.map((c) => c.id));
    expect(read.targets.map((t) => t.id)).toEqual([
      project.targets[0]!.id,
      `${control}_2`,
      `${control}_1`,
      ...project.targets.slice(3).map((t) => t.id),
    ]);
    expect(read.targets[1]!.strip).toEqual(project.targets[1]!.strip);
  });

  it("refuses malformed files with the path of what is wrong", () => {
    const ok = JSON.parse(writeProject(project));
    const bad = (f: (d: typeof ok) => void) => {
      const d = structuredClone(ok);
      f(d);
      return () => readProject(JSON.stringify(d));
    };
    expect(() => readProject("{")).toThrow(/^file: is not JSON/);
    expect(bad((d) => (d.format = "geojson"))).toThrow(/^format: should be "unbend-project"/);
    expect(bad((d) => (d.version = 99))).toThrow(/^version: is 99: the file was made by a newer unbend/);
    expect(bad((d) => (d.project.strips[0].model = "nope"))).toThrow(
      /^project.strips\[0\].model: 'nope' is not a model/,
    );
    expect(bad((d) => (d.project.strips[0].controls[1].map[0] = "18.5"))).toThrow(
      /^project.strips\[0\].controls\[1\].map\[0\]: should be a finite number/,
    );
    expect(bad((d) => (d.project.strips[0].controls[1].id = "A"))).toThrow(
      /^project.strips\[0\].controls\[1\].id: 'A' is used twice/,
    );
    expect(bad((d) => (d.project.strips[0].targets[0].truth = [1]))).toThrow(
      /^project.strips\[0\].targets\[0\].truth: should be a pair/,
    );
    expect(bad((d) => (d.project.map.kmPerUnit = 0))).toThrow(/^project.map.kmPerUnit: should be positive/);
    expect(bad((d) => (d.project.map.kind = "globe"))).toThrow(/^project.map.kind: should be "planar" or "geographic"/);
    expect(bad((d) => (d.project.strips[0].line.p1 = d.project.strips[0].line.p0))).toThrow(/same pixel/);
    expect(bad((d) => (d.project.strips[0].line.pixelAlong = -1))).toThrow(/pixel sizes must be positive/);
    expect(bad((d) => (d.project.strips[0].crabDegrees = 45))).toThrow(
      /^project.strips\[0\].crabDegrees: 45° is beyond ±30°/,
    );
    expect(bad((d) => (d.project.strips[0].crabDegrees = "3"))).toThrow(
      /^project.strips\[0\].crabDegrees: should be a finite number/,
    );
  });

  it("names the line of the field that is wrong, or of its parent when the field is missing", () => {
    const text = writeProject(project);
    const d = JSON.parse(text);
    d.project.strips[0].controls[2].map[1] = "x";
    const bad = JSON.stringify(d, null, 1);
    const e = catchError(() => readProject(bad));
    expect(e).toBeInstanceOf(ProjectError);
    expect(e.path).toBe("project.strips[0].controls[2].map[1]");
    expect(bad.split("\n")[e.line! - 1]).toContain('"x"');
    delete d.project.strips[0].controls[2].map;
    const missing = catchError(() => readProject(JSON.stringify(d, null, 1)));
    expect(missing.message).toBe("project.strips[0].controls[2].map: is missing");
    expect(JSON.stringify(d, null, 1).split("\n")[missing.line! - 1]).toMatch(/^\s*\{$/);
  });

  it("migrates a version 0 autosave: identity flight line (col = S, row = -t), a planar map in its units", () => {
    const v0 = {
      version: 1,
      project: {
        model: "ling1978",
        kmPerUnit: 20 / 12.6,
        controls: [
          { id: "A", S: 0, t: 0, X: 0, Y: 0.1, enabled: true },
          { id: "B", S: 13.4, t: 2.5, X: 18.5, Y: 0 },
        ],
        targets: [
          { id: "1", S: 4.6, t: 7.8, measured: { X: 5.5, Y: 7.9 } },
          { id: "2", S: 1, t: -1 },
        ],
      },
    };
    const p = readProject(JSON.stringify(v0));
    expect(p.strip.line).toEqual({ p0: [0, 0], p1: [1, 0], mirrored: false, pixelAlong: 1, pixelAcross: 1 });
    expect(p.map).toEqual({ kind: "planar", kmPerUnit: 20 / 12.6, units: "unit" });
    expect(p.controls).toEqual([
      { id: "A", strip: [0, 0], map: [0, 0.1], enabled: true },
      { id: "B", strip: [13.4, -2.5], map: [18.5, 0], enabled: true },
    ]);
    expect(p.targets).toEqual([
      { id: "1", strip: [4.6, -7.8], truth: [5.5, 7.9] },
      { id: "2", strip: [1, 1] },
    ]);
    // The migrated frames give back the stored S, t.
    const { controls } = derive(p);
    expect(controls[1]).toMatchObject({ S: 13.4, t: 2.5, X: 18.5, Y: 0 });
    expect(readProject(writeProject(p))).toEqual(p);
    expect(() => readProject(JSON.stringify({ version: 1, project: { ...v0.project, kmPerUnit: -1 } }))).toThrow(
      /^project.kmPerUnit: should be positive/,
    );
  });

  it("carries embedded images as data: URLs, shown through src", () => {
    const d = JSON.parse(writeProject(project));
    d.project.strips[0].image = { name: "s.png", width: 2, height: 1, data: "data:image/png;base64,iVBORw0KGgo=" };
    const p = readProject(JSON.stringify(d));
    expect(p.strip.image).toEqual({ name: "s.png", width: 2, height: 1, src: "data:image/png;base64,iVBORw0KGgo=" });
    expect(readProject(writeProject(p))).toEqual(p);
    d.project.strips[0].image.data = "data:text/html;base64,PGI+";
    expect(() => readProject(JSON.stringify(d))).toThrow(
      /^project.strips\[0\].image.data: should be a data: URL of an image/,
    );
    d.project.strips[0].image = { name: "s.png", width: 2, height: 1, src: "javascript:alert(1)" };
    expect(() => readProject(JSON.stringify(d))).toThrow(/^project.strips\[0\].image.src: has a scheme/);
  });
});

function catchError(f: () => unknown): ProjectError {
  try {
    f();
  } catch (e) {
    return e as ProjectError;
  }
  throw new Error("did not throw");
}
