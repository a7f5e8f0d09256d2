/** Web Locks naming what a page has open: a project (so no other tab deletes or renames it) or a deletion it can still undo. */

/** The lock a page holds while it has the project saved under `key` open. */
export const openLock = (key: string) => `${key}:open`;
/** The lock a page holds while it can undo the deletion of project `id` (the next opening's purge spares it). */
export const undoLock = (id: string) => `unbend:undo-delete:${id}`;

const locksOf = () => (navigator as Partial<Navigator>).locks;

/**
 * Hold a shared lock named `name` until `release` is called (or the page goes); resolves once
 * it is held (at once when there are no Web Locks).
 */
export async function hold(name: string): Promise<{ release(): void }> {
  const locks = locksOf();
  let release = () => undefined as void;
  if (!locks) return { release };
  const released = new Promise<void>((r) => (release = r));
  try {
    await new Promise<void>((granted, refused) => {
      locks
        .request(name, { mode: "shared" }, () => {
          granted();
          return released;
        })
        .catch(refused);
    });
  } catch {
    // not held: nothing to release
  }
  return { release };
}

/** How many holders each lock has now (every page's), or undefined when this browser cannot tell. */
export async function holders(): Promise<Map<string, number> | undefined> {
  const locks = locksOf();
  if (!locks) return undefined;
  try {
    const { held = [] } = await locks.query();
    const count = new Map<string, number>();
    for (const l of held) if (l.name) count.set(l.name, (count.get(l.name) ?? 0) + 1);
    return count;
  } catch {
    return undefined;
  }
}
