import { describe, expect, it } from "vitest";
import { deserialize, loadSaved, save, serialize } from "../../src/ui/autosave";
import type { Project } from "../../src/ui/project";

const project: Project = {
  model: "ling1978",
  kmPerUnit: 20 / 12.6,
  controls: [{ id: "A", S: 0, t: 0, X: 0, Y: 0.1, enabled: true }, { id: "B", S: 13.4, t: 0, X: 18.5, Y: 0, enabled: false }],
  targets: [{ id: "1", S: 4.6, t: 7.8, measured: { X: 6.8, Y: 7.7 } }, { id: "2", S: 1, t: 2 }],
};

class MemoryStorage implements Storage {
  private m = new Map<string, string>();
  get length() { return this.m.size; }
  clear() { this.m.clear(); }
  getItem(k: string) { return this.m.get(k) ?? null; }
  key(i: number) { return [...this.m.keys()][i] ?? null; }
  removeItem(k: string) { this.m.delete(k); }
  setItem(k: string, v: string) { this.m.set(k, v); }
}

describe("autosave", () => {
  it("round-trips a project exactly", () => {
    expect(deserialize(serialize(project))).toEqual(project);
    const s = new MemoryStorage();
    expect(loadSaved(s, "k")).toBeUndefined();
    expect(save(s, "k", project)).toBe(true);
    expect(loadSaved(s, "k")).toEqual(project);
  });

  it("refuses malformed saves with a message naming what is wrong", () => {
    const ok = JSON.parse(serialize(project));
    const bad = (f: (d: typeof ok) => void) => {
      const d = structuredClone(ok);
      f(d);
      return () => deserialize(JSON.stringify(d));
    };
    expect(() => deserialize("{")).toThrow(/not JSON/);
    expect(bad((d) => (d.version = 99))).toThrow(/version 1/);
    expect(bad((d) => (d.project.model = "nope"))).toThrow(/model 'nope' is unknown/);
    expect(bad((d) => (d.project.controls[1].X = "18.5"))).toThrow(/control 2 is malformed/);
    expect(bad((d) => (d.project.targets[0].measured = { X: 1 }))).toThrow(/target 1 is malformed/);
    expect(bad((d) => (d.project.kmPerUnit = 0))).toThrow(/km per unit/);
    const s = new MemoryStorage();
    s.setItem("k", "{");
    expect(loadSaved(s, "k")).toBeInstanceOf(Error);
  });
});
