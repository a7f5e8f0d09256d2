import { existsSync } from "node:fs";
import { chromium, defineConfig, devices } from "@playwright/test";

/**
 * Debian's headless shell (package chromium-headless-shell) is the same Chromium without the
 * desktop browser around it. Measured idle here, app.spec + tools.spec took 69 s on it against
 * 110 s on /usr/bin/chromium, the same 35 tests passing: a page opens in half the time.
 * The binary itself, not /usr/bin's sh wrapper, so that closing the browser ends its process.
 */
const HEADLESS_SHELL = "/usr/lib/chromium/chromium-headless-shell";

/**
 * The browser: CHROMIUM_PATH, else Debian's headless shell, else Debian's /usr/bin/chromium,
 * else Playwright's own build. None of them: say how to get one instead of failing somewhere
 * deep in a launch.
 */
function chromiumPath(): string | undefined {
  const wanted = process.env.CHROMIUM_PATH;
  if (wanted !== undefined && wanted !== "") {
    if (!existsSync(wanted)) throw new Error(`CHROMIUM_PATH=${wanted} does not exist`);
    return wanted;
  }
  if (existsSync(HEADLESS_SHELL)) return HEADLESS_SHELL;
  if (existsSync("/usr/bin/chromium")) return "/usr/bin/chromium";
  if (existsSync(chromium.executablePath())) return undefined;
  throw new Error(
    "No Chromium for the browser tests. Install one: `sudo apt-get install chromium` (Debian/Ubuntu), " +
      "or `npx playwright install chromium`, or set CHROMIUM_PATH to a Chromium or Chrome binary.",
  );
}

const executablePath = chromiumPath();
/** UNBEND_PORT lets two checkouts run their browser tests side by side. */
const PORT = Number(process.env.UNBEND_PORT ?? 4173);

export default defineConfig({
  testDir: "e2e",
  fullyParallel: false,
  workers: 1,
  retries: 0,
  reporter: process.env.CI ? "line" : "list",
  timeout: 30_000,
  use: {
    baseURL: `http://127.0.0.1:${PORT}`,
    viewport: { width: 1280, height: 800 },
    trace: "off",
  },
  projects: [
    {
      name: "chromium",
      use: {
        ...devices["Desktop Chrome"],
        viewport: { width: 1280, height: 800 },
        launchOptions: {
          ...(executablePath ? { executablePath } : {}),
          // No sandbox as root in CI; no GPU; and nothing that phones home on a closed network.
          args: [
            "--no-sandbox",
            "--disable-gpu",
            "--disable-background-networking",
            "--disable-component-update",
            "--disable-sync",
            "--no-first-run",
          ],
        },
      },
    },
  ],
  webServer: {
    command: `npx vite build --logLevel warn && npx vite preview --port ${PORT} --strictPort`,
    url: `http://127.0.0.1:${PORT}`,
    reuseExistingServer: !process.env.CI,
    timeout: 120_000,
  },
});
