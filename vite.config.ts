import { availableParallelism } from "node:os";
import { defineConfig } from "vitest/config";

export default defineConfig({
  base: "./",
  build: {
    target: "es2022",
    sourcemap: true,
    chunkSizeWarningLimit: 600,
    // A browser without modulepreload loses only the hint: the entry imports its chunks itself.
    modulePreload: { polyfill: false },
    // Modules said to have no side effects are left out wherever none of their exports is used
    // (docs/performance.md, "First load"): papaparse is a UMD file, kept wherever io's index was
    // imported; the geometry is pure (DESIGN.md), but a top-level call (a frozen table, a note
    // built once) would keep a model's module wherever the geometry's index is imported.
    rolldownOptions: {
      treeshake: {
        moduleSideEffects: [
          { test: /node_modules\/papaparse\//, sideEffects: false },
          { test: /\/src\/geometry\//, sideEffects: false },
        ],
      },
    },
  },
  // ES workers can split: the TIFF decoder (geotiff) loads only when a TIFF is opened.
  worker: { format: "es" },
  server: { host: "127.0.0.1", port: 5173 },
  preview: { host: "127.0.0.1", port: 4173 },
  test: {
    include: ["tests/**/*.test.ts"],
    setupFiles: ["tests/setup.ts"],
    environment: "node",
    testTimeout: 30_000,
    // One worker a core: Vitest's default leaves one for its own process, which here mostly waits,
    // and on two cores ran the files one at a time (330 s against 239 s for the unit tests, measured).
    maxWorkers: availableParallelism(),
  },
});
