import { readFileSync } from "node:fs";
import { describe, expect, it } from "vitest";
import { autosaveKey, loadSaved, readProject, save, writeProject, type Project } from "../../src/state";
import { readLing1978 } from "../../src/ui/sample";

const project: Project = readLing1978(readFileSync(new URL("../../public/samples/ling1978-table1.csv", import.meta.url), "utf8")).project;

class MemoryStorage implements Storage {
  private m = new Map<string, string>();
  constructor(private readonly full = false) {}
  get length() { return this.m.size; }
  clear() { this.m.clear(); }
  getItem(k: string) { return this.m.get(k) ?? null; }
  key(i: number) { return [...this.m.keys()][i] ?? null; }
  removeItem(k: string) { this.m.delete(k); }
  setItem(k: string, v: string) {
    if (this.full) throw new DOMException("full", "QuotaExceededError");
    this.m.set(k, v);
  }
}

describe("project file", () => {
  it("round-trips a project exactly, through storage too", () => {
    expect(readProject(writeProject(project))).toEqual(project);
    const s = new MemoryStorage();
    expect(loadSaved(s, "k")).toBeUndefined();
    expect(save(s, "k", project)).toBe(true);
    expect(loadSaved(s, "k")).toEqual(project);
    expect(autosaveKey("Ling 1978, Alaska")).toBe("unbend:project:Ling 1978, Alaska");
  });

  it("a full storage says so (false) and keeps nothing half written", () => {
    const s = new MemoryStorage(true);
    expect(save(s, "k", project)).toBe(false);
    expect(s.getItem("k")).toBeNull();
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
    expect(bad((d) => (d.version = 99))).toThrow(/^version: is 99; this app reads version 1/);
    expect(bad((d) => (d.project.model = "nope"))).toThrow(/^project.model: 'nope' is not a model/);
    expect(bad((d) => (d.project.controls[1].map[0] = "18.5"))).toThrow(/^project.controls\[1\].map\[0\]: should be a finite number/);
    expect(bad((d) => (d.project.controls[1].id = "A"))).toThrow(/^project.controls\[1\].id: 'A' is used twice/);
    expect(bad((d) => (d.project.targets[0].truth = [1]))).toThrow(/^project.targets\[0\].truth: should be a pair/);
    expect(bad((d) => (d.project.map.kmPerUnit = 0))).toThrow(/^project.map.kmPerUnit: should be positive/);
    expect(bad((d) => (d.project.map.kind = "globe"))).toThrow(/^project.map.kind: should be "planar" or "geographic"/);
    expect(bad((d) => (d.project.strip.line.p1 = d.project.strip.line.p0))).toThrow(/same pixel/);
    expect(bad((d) => (d.project.strip.line.pixelAlong = -1))).toThrow(/pixel sizes must be positive/);
    const s = new MemoryStorage();
    s.setItem("k", "{");
    expect(loadSaved(s, "k")).toBeInstanceOf(Error);
  });
});
