/** The browser's storage as the autosave and the project list share it: IndexedDB's stores and localStorage. */
import { openDatabase, type KeyValueStore } from "../io";

/** The database the autosave keeps projects, sessions, images and the project list in. */
const DB_NAME = "unbend";
/**
 * Bump to add stores (openDatabase creates the missing ones and leaves the rest as they are).
 * 1: projects, sessions, images (one record per sample); 2: meta, the list of a person's projects.
 */
const DB_VERSION = 2;
const STORES = ["projects", "sessions", "images", "meta"] as const;
export type StoreName = (typeof STORES)[number];

/** IndexedDB's stores (undefined when the browser refuses it), localStorage, and why IndexedDB could not be used. */
export interface BrowserStores {
  readonly db: Readonly<Record<StoreName, KeyValueStore>> | undefined;
  readonly storage: Storage | undefined;
  /** Why IndexedDB could not be used (then images are not kept), or undefined. */
  readonly unavailable: string | undefined;
}

export const errorOf = (e: unknown): Error => (e instanceof Error ? e : new Error(String(e)));

/** Open the stores; never rejects (a refused IndexedDB leaves localStorage). */
export async function openStores(
  factory: IDBFactory | undefined,
  storage: Storage | undefined,
): Promise<BrowserStores> {
  try {
    const db = await openDatabase(factory, DB_NAME, DB_VERSION, STORES);
    return { db: db as Record<StoreName, KeyValueStore>, storage, unavailable: undefined };
  } catch (e) {
    return { db: undefined, storage, unavailable: errorOf(e).message };
  }
}

/** Every localStorage key (none when storage refuses). */
export function storageKeys(storage: Storage | undefined): string[] {
  const keys: string[] = [];
  try {
    for (let i = 0; storage && i < storage.length; i++) {
      const k = storage.key(i);
      if (k !== null) keys.push(k);
    }
  } catch {
    // storage refused (private mode): nothing listed
  }
  return keys;
}
