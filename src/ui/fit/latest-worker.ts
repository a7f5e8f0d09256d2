/**
 * A worker asked the same question again and again (after every edit), of which only the latest
 * answer matters. Requests carry a sequence number; replies to older ones are dropped. Where no
 * worker can start (blocked, or an old browser) the question is answered on this thread, in a
 * later task, by `here`.
 */
export class LatestWorker<Req, Rep> {
  /** undefined: not started yet; null: none to be had. */
  private worker: Worker | null | undefined;
  private seq = 0;
  private last: Req | undefined;
  /** Stopped for good (the app is gone): no question is asked or answered any more. */
  private stopped = false;

  constructor(
    /** Starts the worker: `new Worker(new URL("./x.ts", import.meta.url), { type: "module" })`, written out so the bundler sees it. */
    private readonly start: () => Worker,
    /** The same answer computed here (it may need to fetch code first). */
    private readonly here: (request: Req) => Rep | Promise<Rep>,
    /** The latest request's answer, and that request. */
    private readonly onReply: (reply: Rep, request: Req) => void,
  ) {}

  /** Ask; the reply reaches onReply unless a newer request has been made by then. */
  ask(request: Req): void {
    if (this.stopped) return;
    const seq = ++this.seq;
    this.last = request;
    if (this.worker === undefined && typeof Worker !== "undefined") {
      try {
        const w = this.start();
        w.onmessage = (e: MessageEvent<{ seq: number; reply: Rep }>) => {
          if (e.data.seq === this.seq && this.last !== undefined) this.onReply(e.data.reply, this.last);
        };
        w.onerror = () => {
          w.terminate();
          this.worker = null;
          if (this.last !== undefined) this.ask(this.last);
        };
        this.worker = w;
      } catch {
        this.worker = null;
      }
    }
    if (this.worker) {
      this.worker.postMessage({ seq, request });
      return;
    }
    setTimeout(() => {
      if (seq !== this.seq || this.stopped) return;
      void Promise.resolve(this.here(request)).then((reply) => {
        if (seq === this.seq && !this.stopped) this.onReply(reply, request);
      });
    }, 0);
  }

  /** End the worker and answer nothing more, now or later (the app is being destroyed). */
  stop(): void {
    this.stopped = true;
    this.cancel();
    this.worker?.terminate();
    this.worker = null;
  }

  /** Drop the answer to the request in flight, if any: the question no longer stands. */
  cancel(): void {
    this.seq++;
    this.last = undefined;
  }
}

/** The worker side: answer each request with its sequence number. */
export function serve<Req, Rep>(
  scope: { onmessage: ((e: MessageEvent) => unknown) | null; postMessage(m: unknown): void },
  answer: (request: Req) => Rep | Promise<Rep>,
): void {
  scope.onmessage = async (e: MessageEvent<{ seq: number; request: Req }>) => {
    const { seq, request } = e.data;
    scope.postMessage({ seq, reply: await answer(request) });
  };
}
