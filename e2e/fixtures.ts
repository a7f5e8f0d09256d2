import { test as base, expect } from "@playwright/test";

/**
 * A page that records console errors, page errors and any request that leaves localhost;
 * each test fails if there were any.
 */
export const test = base.extend<{ watched: { errors: string[]; external: string[] } }>({
  watched: async ({ page }, use) => {
    const errors: string[] = [];
    const external: string[] = [];
    page.on("console", (m) => {
      if (m.type() === "error") errors.push(m.text());
    });
    page.on("pageerror", (e) => errors.push(e.message));
    page.on("request", (r) => {
      const url = new URL(r.url());
      if (!["127.0.0.1", "localhost", "[::1]"].includes(url.hostname) && !["data:", "blob:"].includes(url.protocol)) {
        external.push(r.url());
      }
    });
    const watched = { errors, external };
    await use(watched);
    expect(errors, "console errors").toEqual([]);
    expect(external, "requests beyond localhost").toEqual([]);
  },
});

export { expect };

/** Wait until the full fit (leave-one-out, in the fit worker) has answered for the current project. */
export async function settled(page: import("@playwright/test").Page): Promise<void> {
  await expect(page.locator("#fit-status")).not.toHaveAttribute("aria-busy", "true");
}
