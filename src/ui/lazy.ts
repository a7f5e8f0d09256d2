/** Parts of the page fetched on first use, outside the first load (docs/performance.md, "First load"). */

/** How a part that could not be fetched is said: the status line, as a problem. */
export type Say = (text: string, problem?: boolean) => void;

/** The sentence for a part that could not be fetched (the network gone, the server updated since the page opened). */
export function loadFailure(what: string, e: unknown): string {
  const why = e instanceof Error ? e.message : String(e);
  return `The ${what} could not be loaded (${why}): reload the page to try again.`;
}

/**
 * A part of the app fetched on first use: `load` (a dynamic `import()`) runs once and its module
 * is kept. A part that cannot be fetched is said through `say` and resolves undefined, never
 * throws; the next use asks again.
 */
export function lazyPart<T>(what: string, load: () => Promise<T>): (say: Say) => Promise<T | undefined> {
  let loading: Promise<T> | undefined;
  return async (say) => {
    loading ??= load();
    try {
      return await loading;
    } catch (e) {
      loading = undefined;
      say(loadFailure(what, e), true);
      return undefined;
    }
  };
}
