import { describe, expect, it, vi } from "vitest";
import { compareMethods } from "../../src/geometry/compare";
import { COMPARISON_METHODS, MODELS } from "../../src/geometry/models";
import { table1Controls, table1Tests } from "../fixtures/ling1978";

describe("the comparison methods' code loads on demand (geometry/models.ts, docs/performance.md)", () => {
  it("names every method compare/index.ts fits, in its order, after the three models of its own", () => {
    expect(COMPARISON_METHODS).toEqual(Object.keys(compareMethods));
    expect(Object.keys(MODELS)).toEqual(["flightpath", "ling1978", "similarity2", ...Object.keys(compareMethods)]);
  });

  it("before loadComparisons, fitting one is a loud Error (no refusal, in compareModels too); after, the method's own fit", async () => {
    // A fresh copy of the geometry, as a page has before it fetched the methods (setup.ts loaded the suite's).
    vi.resetModules();
    const models = await import("../../src/geometry/models");
    const { compareModels } = await import("../../src/geometry/compare-models");
    const { FitError } = await import("../../src/geometry/types");
    expect(models.comparisonsLoaded()).toBe(false);
    let thrown: unknown;
    try {
      models.fitModel("helmert", table1Controls);
    } catch (e) {
      thrown = e;
    }
    expect(thrown).toBeInstanceOf(Error);
    expect(thrown).not.toBeInstanceOf(FitError);
    expect(String(thrown)).toMatch(/helmert is not loaded yet \(loadComparisons\)/);
    // A comparison of every model would report every method refused: it throws instead.
    expect(() => compareModels(table1Controls, table1Tests)).toThrow(/loadComparisons/);
    // The models of its own need nothing loaded.
    expect(compareModels(table1Controls, table1Tests, ["ling1978", "similarity2"]).map((r) => r.refused)).toEqual([
      undefined,
      undefined,
    ]);
    await models.loadComparisons();
    expect(models.comparisonsLoaded()).toBe(true);
    const fitted = models.fitModel("helmert", table1Controls);
    const direct = compareMethods.helmert(table1Controls);
    const p = table1Tests[0]!;
    expect(fitted.toMap(p.S, p.t)).toEqual(direct.toMap(p.S, p.t));
    expect(fitted.diagnostics.model).toBe("helmert");
  });
});
