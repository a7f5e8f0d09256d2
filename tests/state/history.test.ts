import { describe, expect, it } from "vitest";
import { HISTORY_LIMIT, History } from "../../src/state/history";

describe("History", () => {
  it("undoes and redoes to the exact snapshots, and a new command clears redo", () => {
    const h = new History({ n: 0 });
    const s0 = h.current;
    h.run("add 1", (s) => ({ n: s.n + 1 }));
    const s1 = h.current;
    h.run("add 2", (s) => ({ n: s.n + 2 }));
    expect(h.current.n).toBe(3);
    expect(h.undoLabel).toBe("add 2");
    h.undo();
    expect(h.current).toBe(s1);
    h.undo();
    expect(h.current).toBe(s0);
    expect(h.canUndo).toBe(false);
    h.undo(); // nothing to undo: no change, no throw
    expect(h.current).toBe(s0);
    h.redo();
    expect(h.current).toBe(s1);
    expect(h.redoLabel).toBe("add 2");
    h.run("add 5", (s) => ({ n: s.n + 5 }));
    expect(h.canRedo).toBe(false);
    expect(h.current.n).toBe(6);
  });

  it("does not record a command that changes nothing, and tells listeners of every change", () => {
    const h = new History({ n: 0 });
    const seen: number[] = [];
    const off = h.subscribe((s) => seen.push(s.n));
    h.run("nothing", (s) => s);
    expect(h.canUndo).toBe(false);
    h.run("add", (s) => ({ n: s.n + 1 }));
    h.undo();
    h.redo();
    off();
    h.undo();
    expect(seen).toEqual([1, 0, 1]);
  });

  it("keeps at least 200 steps: 250 edits undo all the way back", () => {
    expect(HISTORY_LIMIT).toBeGreaterThanOrEqual(200);
    const h = new History({ n: 0 });
    const start = h.current;
    for (let i = 1; i <= 250; i++) h.run(`edit ${i}`, (s) => ({ n: s.n + 1 }));
    let undone = 0;
    while (h.canUndo) {
      h.undo();
      undone++;
    }
    expect(undone).toBe(250);
    expect(h.current).toBe(start);
  });

  it("drops the oldest steps beyond its limit, and redo still works after undo", () => {
    const h = new History({ n: 0 }, 200);
    for (let i = 1; i <= 250; i++) h.run(`edit ${i}`, (s) => ({ n: s.n + 1 }));
    let undone = 0;
    while (h.canUndo) {
      h.undo();
      undone++;
    }
    expect(undone).toBe(200);
    expect(h.current.n).toBe(50);
    for (let i = 0; i < 200; i++) h.redo();
    expect(h.current.n).toBe(250);
    expect(() => new History({ n: 0 }, 0)).toThrow(RangeError);
  });

  it("steps of one merge run in a row are one step; anything between, or an undo, starts a new one", () => {
    const h = new History({ model: "flightpath", n: 0 });
    const s0 = h.current;
    for (const m of ["ling1978", "affine", "tps"])
      h.run(`switch the model to ${m}`, (s) => ({ ...s, model: m }), "model");
    expect(h.current.model).toBe("tps");
    expect(h.undoLabel).toBe("switch the model to tps");
    h.undo();
    expect(h.current).toBe(s0);
    expect(h.canUndo).toBe(false);
    h.redo();
    expect(h.current.model).toBe("tps");
    // Another step between: two model steps.
    h.run("add 1", (s) => ({ ...s, n: 1 }));
    h.run("switch the model to helmert", (s) => ({ ...s, model: "helmert" }), "model");
    const afterAdd = h.current;
    h.run("switch the model to affine", (s) => ({ ...s, model: "affine" }), "model");
    h.undo();
    expect(h.current.model).toBe("tps");
    expect(h.current.n).toBe(1);
    // After an undo a switch does not join the step undone.
    h.redo();
    h.undo();
    h.run("switch the model to polynomial2", (s) => ({ ...s, model: "polynomial2" }), "model");
    h.undo();
    expect(h.current).not.toBe(afterAdd);
    expect(h.current.model).toBe("tps");
  });

  it("rebases only while there is nothing to undo or redo, telling listeners with no step", () => {
    const h = new History({ name: "sample" });
    const heard: (string | undefined)[] = [];
    h.subscribe((s, step) => heard.push(`${s.name}:${step?.label ?? "-"}`));
    h.rebase({ name: "copy" });
    expect(h.current.name).toBe("copy");
    expect(h.canUndo).toBe(false);
    h.run("edit", (s) => ({ ...s, name: "copy, edited" }));
    h.undo();
    expect(h.current.name).toBe("copy");
    expect(heard).toEqual(["copy:-", "copy, edited:edit", "copy:edit"]);
    expect(() => h.rebase({ name: "again" })).toThrow(/cannot be rebased/);
  });
});
