import { defineConfig } from "vitest/config";

export default defineConfig({
  base: "./",
  build: {
    target: "es2022",
    sourcemap: true,
    chunkSizeWarningLimit: 600,
    // papaparse is a UMD file, kept wherever io's index is imported unless it is said to have no side
    // effects (it has none): so it loads with the CSV readers, on first use (docs/performance.md, "First load").
    rolldownOptions: { treeshake: { moduleSideEffects: [{ test: /node_modules\/papaparse/, sideEffects: false }] } },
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
  },
});
