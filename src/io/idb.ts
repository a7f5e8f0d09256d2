/**
 * A small promise face on IndexedDB: one database of named object stores with out-of-line keys,
 * each value put, got, deleted and listed by key. Values are anything structured clone takes
 * (strings, plain objects, Blobs). Every failure rejects with the browser's own error (a
 * DOMException such as QuotaExceededError), so callers can say what went wrong.
 */

/** One object store, as the autosave uses it. */
export interface KeyValueStore {
  get<T>(key: string): Promise<T | undefined>;
  put(key: string, value: unknown): Promise<void>;
  delete(key: string): Promise<void>;
  keys(): Promise<string[]>;
}

const done = <T>(req: IDBRequest<T>): Promise<T> =>
  new Promise<T>((resolve, reject) => {
    req.onsuccess = () => resolve(req.result);
    req.onerror = () => reject(req.error ?? new Error("IndexedDB request failed"));
  });

/** A transaction's end: its writes are on disk once it completes (or it aborts, with its error). */
const finished = (tx: IDBTransaction): Promise<void> =>
  new Promise<void>((resolve, reject) => {
    tx.oncomplete = () => resolve();
    tx.onerror = () => reject(tx.error ?? new Error("IndexedDB transaction failed"));
    tx.onabort = () => reject(tx.error ?? new Error("IndexedDB transaction aborted"));
  });

/**
 * Open (creating or upgrading) database `name` with these object stores. Rejects when the
 * browser refuses IndexedDB (some private modes, a blocked upgrade, no factory at all).
 */
export async function openDatabase(
  factory: IDBFactory | undefined,
  name: string,
  version: number,
  stores: readonly string[],
): Promise<Record<string, KeyValueStore>> {
  if (!factory) throw new Error("this browser has no IndexedDB");
  const req = factory.open(name, version);
  req.onupgradeneeded = () => {
    for (const s of stores) if (!req.result.objectStoreNames.contains(s)) req.result.createObjectStore(s);
  };
  const blocked = new Promise<never>((_, reject) => {
    req.onblocked = () => reject(new Error("another tab holds an older version of the storage open"));
  });
  const db = await Promise.race([done(req), blocked]);
  // A newer page wants to upgrade the database: let it (this page's later saves then fail, and say so).
  db.onversionchange = () => db.close();
  const out: Record<string, KeyValueStore> = {};
  for (const s of stores) out[s] = storeOf(db, s);
  return out;
}

function storeOf(db: IDBDatabase, name: string): KeyValueStore {
  const within = async <T>(mode: IDBTransactionMode, f: (s: IDBObjectStore) => IDBRequest<T>): Promise<T> => {
    const tx = db.transaction(name, mode);
    const end = finished(tx);
    const result = done(f(tx.objectStore(name)));
    // Both settle: a failed request also aborts the transaction, so neither rejection is left unheard.
    const [r] = await Promise.all([result, end]);
    return r;
  };
  return {
    get: <T>(key: string) => within("readonly", (s) => s.get(key) as IDBRequest<T | undefined>),
    put: async (key, value) => {
      await within("readwrite", (s) => s.put(value, key));
    },
    delete: async (key) => {
      await within("readwrite", (s) => s.delete(key));
    },
    keys: async () =>
      (await within("readonly", (s) => s.getAllKeys())).filter((k): k is string => typeof k === "string"),
  };
}
