/** The images a person opened: kept files, decoded pyramids, and the decoding worker. */
import { dataUrlBytes } from "../../io";
import type { ImageRef } from "../../state";
import { ImageRefused, type DecodeReply, type Pyramid } from "./messages";

/** Where an image stands in the store. */
export type Entry =
  | { readonly status: "loading"; readonly name: string; readonly fraction: number; readonly stage: string }
  /** Showable; while `refining`, the finer levels are still being built. */
  | {
      readonly status: "ready";
      readonly name: string;
      readonly pyramid: Pyramid;
      readonly refining?: { readonly fraction: number; readonly stage: string };
    }
  | { readonly status: "failed"; readonly name: string; readonly message: string };

/** The store's key for an image: its own key, or its URL for a bundled sample. */
export const storeKey = (ref: ImageRef): string => ref.key ?? `src:${ref.src ?? ""}`;

/** A new key for an image a person opens (kept in the project, ImageRef.key). */
export const newImageKey = (): string => `img-${crypto.randomUUID()}`;

/** Where a person's own images are kept across reloads (the autosave, in IndexedDB). */
export interface ImageKeeper {
  keepImage(key: string, blob: Blob): Promise<Error | undefined>;
  image(key: string): Promise<Blob | undefined>;
}

/**
 * The images open in this page, decoded into pyramids by one worker and held in memory by key;
 * the files themselves are kept by the keeper, if any, and read back from it after a reload.
 * Listeners hear of every change (progress, done, failed).
 */
export class ImageStore {
  constructor(private readonly keeper?: ImageKeeper) {}

  private worker: Worker | undefined;
  private readonly entries = new Map<string, Entry>();
  private readonly pending = new Map<number, { key: string; resolve(p: Pyramid): void; reject(e: Error): void }>();
  private readonly listeners = new Set<(key: string) => void>();
  private nextId = 1;
  /** Stopped for good (the app is destroyed): no worker starts again, and nothing more is decoded. */
  private stopped = false;

  get(key: string): Entry | undefined {
    return this.entries.get(key);
  }

  subscribe(listener: (key: string) => void): () => void {
    this.listeners.add(listener);
    return () => this.listeners.delete(listener);
  }

  /** Decode `blob` under `key`; resolves with the pyramid, or rejects with a message naming the file. */
  open(key: string, name: string, blob: Blob): Promise<Pyramid> {
    if (this.stopped) return Promise.reject(new ImageRefused(`'${name}' was not decoded: the app was closed`));
    const id = this.nextId++;
    this.set(key, { status: "loading", name, fraction: 0, stage: `reading ${name}` });
    return new Promise<Pyramid>((resolve, reject) => {
      this.pending.set(id, { key, resolve, reject });
      this.ensureWorker().postMessage({ id, name, blob });
    });
  }

  /**
   * Fetch a bundled image (or decode an embedded data: URL, which the page's CSP does not let it
   * fetch) and decode it; a failure is kept in the entry (and reported to listeners).
   */
  openUrl(key: string, name: string, url: string): void {
    this.set(key, { status: "loading", name, fraction: 0, stage: `fetching ${name}` });
    const blob = url.startsWith("data:")
      ? Promise.resolve().then(() => {
          const { type, bytes } = dataUrlBytes(url);
          return new Blob([bytes as Uint8Array<ArrayBuffer>], { type });
        })
      : fetch(new URL(url, document.baseURI)).then((res) => {
          if (!res.ok) throw new ImageRefused(`'${name}' could not be fetched from ${url}: HTTP ${res.status}`);
          return res.blob();
        });
    void blob
      .then((b) => this.open(key, name, b))
      .catch((e: unknown) =>
        this.set(key, { status: "failed", name, message: e instanceof Error ? e.message : String(e) }),
      );
  }

  /** Keep an opened file across reloads: resolves with the error when it could not be kept. */
  keep(key: string, blob: Blob): Promise<Error | undefined> {
    return this.keeper ? this.keeper.keepImage(key, blob) : Promise.resolve(new Error("nothing keeps images here"));
  }

  /**
   * Read an image kept earlier and decode it. Not kept (or no keeper): the entry is left empty, and
   * the pane says the image is not in this browser any more.
   */
  openKept(key: string, name: string): void {
    const keeper = this.keeper;
    if (!keeper || this.entries.has(key)) return;
    this.set(key, { status: "loading", name, fraction: 0, stage: "reading it from this browser's storage" });
    void keeper
      .image(key)
      .then((blob) => {
        if (blob) return this.open(key, name, blob).then(() => undefined);
        this.drop(key);
        for (const l of this.listeners) l(key);
        return undefined;
      })
      .catch(() => undefined); // a decode failure is in the entry already
  }

  private set(key: string, entry: Entry): void {
    const old = this.entries.get(key);
    if (old?.status === "ready" && entry.status !== "ready")
      for (const l of old.pyramid.levels) for (const c of l.chunks) c.bitmap.close();
    this.entries.set(key, entry);
    for (const l of this.listeners) l(key);
  }

  private ensureWorker(): Worker {
    if (this.worker) return this.worker;
    const worker = new Worker(new URL("./decode-worker.ts", import.meta.url), { type: "module" });
    worker.onmessage = (e: MessageEvent<DecodeReply>) => this.reply(e.data);
    worker.onerror = (e) => {
      e.preventDefault();
      // The worker itself failed (it could not start): every open file fails with it.
      for (const [id, p] of this.pending)
        this.fail(id, p.key, `the image decoder stopped: ${e.message || "unknown error"}`);
      this.worker = undefined;
    };
    this.worker = worker;
    return worker;
  }

  private reply(r: DecodeReply): void {
    const p = this.pending.get(r.id);
    if (!p) return;
    const entry = this.entries.get(p.key),
      name = entry?.name ?? "";
    if (r.type === "error") return this.fail(r.id, p.key, r.message);
    if (r.type === "progress") {
      if (entry?.status === "ready") this.set(p.key, { ...entry, refining: { fraction: r.fraction, stage: r.stage } });
      else this.set(p.key, { status: "loading", name, fraction: r.fraction, stage: r.stage });
      return;
    }
    // Levels: merged into what came before (the coarse ones first).
    const before = entry?.status === "ready" ? entry.pyramid : undefined;
    const pyramid = before
      ? { ...r.pyramid, levels: r.pyramid.levels.map((l, k) => (l.chunks.length ? l : before.levels[k]!)) }
      : r.pyramid;
    if (pyramid.complete) this.pending.delete(r.id);
    this.entries.set(p.key, { status: "ready", name, pyramid }); // no close: the chunks live on
    for (const l of this.listeners) l(p.key);
    if (!before) p.resolve(pyramid);
  }

  private fail(id: number, key: string, message: string): void {
    const p = this.pending.get(id);
    this.pending.delete(id);
    this.set(key, { status: "failed", name: this.entries.get(key)?.name ?? "", message });
    p?.reject(new ImageRefused(message));
  }

  /**
   * Stop for good (the app is destroyed): the decoding worker ends, the images' bitmaps are
   * closed, and nobody hears of anything more (a fetch or a read still on its way decodes nothing).
   */
  stop(): void {
    this.stopped = true;
    this.worker?.terminate();
    this.worker = undefined;
    this.listeners.clear();
    this.pending.clear();
    for (const key of [...this.entries.keys()]) this.drop(key);
  }

  /** Forget an image (one that failed, or was never used). */
  drop(key: string): void {
    const old = this.entries.get(key);
    if (old?.status === "ready") for (const l of old.pyramid.levels) for (const c of l.chunks) c.bitmap.close();
    this.entries.delete(key);
  }
}
