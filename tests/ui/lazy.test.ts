import { describe, expect, it } from "vitest";
import { lazyPart, loadFailure } from "../../src/ui/lazy";

describe("a part fetched on first use (src/ui/lazy.ts)", () => {
  it("is fetched once and kept", async () => {
    let loads = 0;
    const part = lazyPart("thing", () => Promise.resolve({ n: ++loads }));
    const said: string[] = [];
    const say = (t: string) => said.push(t);
    const [a, b] = await Promise.all([part(say), part(say)]);
    expect(a).toEqual({ n: 1 });
    expect(b).toBe(a);
    expect(await part(say)).toBe(a);
    expect(loads).toBe(1);
    expect(said).toEqual([]);
  });

  it("that cannot be fetched is said as a problem and resolves undefined, never throws; the next use asks again", async () => {
    let loads = 0;
    const part = lazyPart("Data menu's actions", () =>
      ++loads === 1
        ? Promise.reject(new TypeError("Failed to fetch dynamically imported module: ./assets/data-actions.js"))
        : Promise.resolve("here"),
    );
    const said: [string, boolean | undefined][] = [];
    const say = (t: string, problem?: boolean) => said.push([t, problem]);
    expect(await part(say)).toBeUndefined();
    expect(said).toEqual([
      [
        "The Data menu's actions could not be loaded (Failed to fetch dynamically imported module: ./assets/data-actions.js): reload the page to try again.",
        true,
      ],
    ]);
    expect(await part(say)).toBe("here");
    expect(loads).toBe(2);
  });

  it("says a thrown non-Error as text", () => {
    expect(loadFailure("help", "offline")).toBe(
      "The help could not be loaded (offline): reload the page to try again.",
    );
  });
});
