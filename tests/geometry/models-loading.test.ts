import { describe, expect, it, vi } from "vitest";
import { compareMethods } from "../../src/geometry/compare";
import { fitLing1978 } from "../../src/geometry/ling1978";
import { COMPARISON_METHODS, MODELS, ON_DEMAND_MODELS } from "../../src/geometry/models";
import { table1Controls, table1Tests } from "../fixtures/ling1978";

describe("every model but the default loads on demand (geometry/models.ts, docs/performance.md)", () => {
  it("names every method compare/index.ts fits, in its order, after the three models of its own", () => {
    expect(COMPARISON_METHODS).toEqual(Object.keys(compareMethods));
    expect(ON_DEMAND_MODELS).toEqual(["ling1978", "similarity2", ...Object.keys(compareMethods)]);
    expect(Object.keys(MODELS)).toEqual(["flightpath", ...ON_DEMAND_MODELS]);
  });

  it("before loadModels, fitting one is a loud Error (no refusal, in compareModels too); after, the model's own fit", async () => {
    // A fresh copy of the geometry, as a page has before it fetched the models (setup.ts loaded the suite's).
    vi.resetModules();
    const models = await import("../../src/geometry/models");
    const { compareModels } = await import("../../src/geometry/compare-models");
    const { FitError } = await import("../../src/geometry/types");
    expect(models.modelsLoaded()).toBe(false);
    for (const name of ["ling1978", "helmert"]) {
      let thrown: unknown;
      try {
        models.fitModel(name, table1Controls);
      } catch (e) {
        thrown = e;
      }
      expect(thrown).toBeInstanceOf(Error);
      expect(thrown).not.toBeInstanceOf(FitError);
      expect(String(thrown)).toContain(`the model ${name} is not loaded yet (loadModels)`);
    }
    // A comparison of every model would report the others refused: it throws instead.
    expect(() => compareModels(table1Controls, table1Tests)).toThrow(/loadModels/);
    // The default needs nothing loaded.
    expect(compareModels(table1Controls, table1Tests, ["flightpath"]).map((r) => r.refused)).toEqual([undefined]);
    await models.loadModels();
    expect(models.modelsLoaded()).toBe(true);
    const p = table1Tests[0]!;
    const helmert = models.fitModel("helmert", table1Controls);
    expect(helmert.toMap(p.S, p.t)).toEqual(compareMethods.helmert(table1Controls).toMap(p.S, p.t));
    expect(helmert.diagnostics.model).toBe("helmert");
    // The published method through the names is the published method (Table 1's point 1 as fitLing1978 gives it).
    const ling = models.fitModel("ling1978", table1Controls, { k: 1 });
    expect(ling.toMap(p.S, p.t)).toEqual(fitLing1978(table1Controls, { k: 1 }).toMap(p.S, p.t));
  });
});
