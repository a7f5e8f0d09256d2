import { describe, expect, it } from "vitest";
import { LatestWorker } from "../../../src/ui/fit/latest-worker";

describe("LatestWorker without a worker (Node has none): answered here, latest only", () => {
  it("delivers only the answer to the latest question", async () => {
    const got: number[] = [];
    const w = new LatestWorker<number, number>(
      () => {
        throw new Error("no worker here");
      },
      (x) => x * 10,
      (r) => got.push(r),
    );
    w.ask(1);
    w.ask(2);
    w.ask(3);
    await new Promise((r) => setTimeout(r, 10));
    expect(got).toEqual([30]);
    w.ask(4);
    await new Promise((r) => setTimeout(r, 10));
    expect(got).toEqual([30, 40]);
  });
});
