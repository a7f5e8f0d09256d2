import { afterEach, describe, expect, it, vi } from "vitest";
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

/** A worker that keeps what it is sent and whether it was terminated; `reply` answers as the real one would. */
class FakeWorker {
  onmessage: ((e: { data: unknown }) => void) | null = null;
  onerror: (() => void) | null = null;
  readonly sent: { seq: number; request: number }[] = [];
  terminated = false;
  postMessage(m: { seq: number; request: number }): void {
    this.sent.push(m);
  }
  terminate(): void {
    this.terminated = true;
  }
  reply(seq: number, reply: number): void {
    this.onmessage?.({ data: { seq, reply } });
  }
}

describe("LatestWorker.stop", () => {
  afterEach(() => vi.unstubAllGlobals());

  it("terminates the worker, drops its late answer and asks nothing more", () => {
    vi.stubGlobal("Worker", FakeWorker);
    const started: FakeWorker[] = [];
    const got: number[] = [];
    const w = new LatestWorker<number, number>(
      () => {
        const f = new FakeWorker();
        started.push(f);
        return f as unknown as Worker;
      },
      (x) => x * 10,
      (r) => got.push(r),
    );
    w.ask(1);
    expect(started).toHaveLength(1);
    const f = started[0]!;
    w.stop();
    expect(f.terminated).toBe(true);
    // An answer already on its way when it stopped is not taken.
    f.reply(f.sent[0]!.seq, 10);
    w.ask(2);
    expect(f.sent).toHaveLength(1);
    expect(started).toHaveLength(1);
    expect(got).toEqual([]);
  });

  it("without a worker, the answer computed here after the stop is not delivered", async () => {
    const got: number[] = [];
    const w = new LatestWorker<number, number>(
      () => {
        throw new Error("no worker here");
      },
      (x) => x * 10,
      (r) => got.push(r),
    );
    w.ask(1);
    w.stop();
    w.ask(2);
    await new Promise((r) => setTimeout(r, 10));
    expect(got).toEqual([]);
  });
});
