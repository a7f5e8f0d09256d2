import { describe, expect, it, vi } from "vitest";
import { table1Controls, table1Tests } from "../../fixtures/ling1978";

describe("compareAll (src/ui/fit/compare-all.ts)", () => {
  it("compares every model once the models are here", async () => {
    const { compareAll } = await import("../../../src/ui/fit/compare-all");
    const { MODELS } = await import("../../../src/geometry");
    const rows = await compareAll({ controls: table1Controls, known: table1Tests, options: {} });
    expect(rows.map((r) => r.model)).toEqual(Object.keys(MODELS));
    expect(rows.find((r) => r.model === "helmert")!.refused).toBeUndefined();
  });

  it("when their code cannot be fetched, compares the default all the same and says why on each method's row", async () => {
    vi.resetModules();
    vi.doMock("../../../src/geometry/models", async (original) => ({
      ...(await original<typeof import("../../../src/geometry/models")>()),
      loadModels: () => Promise.reject(new TypeError("Failed to fetch dynamically imported module")),
    }));
    const { compareAll } = await import("../../../src/ui/fit/compare-all");
    const rows = await compareAll({ controls: table1Controls, known: table1Tests, options: {} });
    vi.doUnmock("../../../src/geometry/models");
    const own = rows.filter((r) => r.model === "flightpath");
    expect(own.map((r) => r.refused)).toEqual([undefined]);
    expect(own[0]!.targets!.n).toBe(5);
    const methods = rows.filter((r) => !own.includes(r));
    expect(methods.map((r) => r.model)).toEqual([
      "ling1978",
      "similarity2",
      "helmert",
      "affine",
      "polynomial1",
      "polynomial2",
      "polynomial3",
      "derenyi1974",
      "leberl1972",
      "tps",
    ]);
    for (const r of methods)
      expect(r.refused).toBe(
        "The models could not be loaded (Failed to fetch dynamically imported module): reload the page to try again.",
      );
  });
});
