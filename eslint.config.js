// @ts-check
import js from "@eslint/js";
import tseslint from "typescript-eslint";
import globals from "globals";
import importX from "eslint-plugin-import-x";
import { createTypeScriptImportResolver } from "eslint-import-resolver-typescript";

/**
 * DESIGN.md's layering table ("Layout"): each folder of src/ and the folders it may import. Rows
 * for folders not written yet stand ready for them. The linter resolves every import to a file
 * and refuses one that runs against this table, at any depth (src/geometry/compare/x.ts is
 * src/geometry's).
 */
const MAY_IMPORT = {
  geometry: [],
  strip: ["geometry"],
  crs: ["geometry"],
  sim: ["geometry"],
  raster: ["geometry", "crs", "strip"],
  tracks: ["geometry"],
  io: ["geometry", "strip", "crs"],
  state: ["io", "geometry", "strip", "crs"],
  ui: ["geometry", "strip", "crs", "sim", "raster", "tracks", "io", "state"],
  cli: ["geometry", "strip", "crs", "sim", "raster", "tracks", "io", "state"],
};
const FOLDERS = Object.keys(MAY_IMPORT);

const layerZones = FOLDERS.map((folder) => {
  const allowed = MAY_IMPORT[folder];
  return {
    target: `./src/${folder}`,
    from: FOLDERS.filter((f) => f !== folder && !allowed.includes(f)).map((f) => `./src/${f}`),
    message: `src/${folder} may import ${allowed.length ? allowed.join(", ") : "nothing outside itself"} (DESIGN.md, Layout).`,
  };
});
/** Another folder reaches a folder through its index.ts, its public face; tests may import internals by path. */
const indexZones = FOLDERS.map((folder) => ({
  target: FOLDERS.filter((f) => f !== folder).map((f) => `./src/${f}`),
  from: `./src/${folder}`,
  except: ["./index.ts"],
  message: `import src/${folder} through its index.ts.`,
}));
/** The app and the command line never reach into the tests, scripts or benchmarks. */
const outsideZone = {
  target: "./src",
  from: ["./tests", "./e2e", "./scripts", "./bench"],
  message: "src/ stands on its own.",
};

export default tseslint.config(
  { ignores: ["dist/", "coverage/", "node_modules/", "test-results/", "playwright-report/"] },
  js.configs.recommended,
  ...tseslint.configs.recommended,
  {
    languageOptions: { globals: { ...globals.browser, ...globals.node } },
    rules: {
      "no-eval": "error",
      "no-implied-eval": "error",
      "no-new-func": "error",
      "@typescript-eslint/no-unused-vars": ["error", { argsIgnorePattern: "^_" }],
      "no-restricted-properties": [
        "error",
        { property: "innerHTML", message: "Put text on the page with textContent." },
        { property: "outerHTML", message: "Put text on the page with textContent." },
        { property: "insertAdjacentHTML", message: "Put text on the page with textContent." },
      ],
    },
  },
  {
    files: ["src/**/*.ts"],
    plugins: { "import-x": importX },
    settings: { "import-x/resolver-next": [createTypeScriptImportResolver({ project: "./tsconfig.json" })] },
    rules: {
      "import-x/no-restricted-paths": ["error", { zones: [...layerZones, ...indexZones, outsideZone] }],
      // An import the resolver cannot find would slip past the zones unseen.
      "import-x/no-unresolved": "error",
      // Long functions become named steps (issue 11): none over 100 lines but the hot loops written
      // out straight, each of which says so where it starts.
      "max-lines-per-function": ["error", { max: 100, skipBlankLines: true, skipComments: true }],
    },
  },
  {
    // The geometry (and the arithmetic built on it) stays pure: no Leaflet, no DOM.
    files: ["src/geometry/**/*.ts", "src/sim/**/*.ts", "src/tracks/**/*.ts"],
    languageOptions: { globals: {} },
    rules: {
      "no-restricted-imports": ["error", { patterns: ["leaflet"] }],
      "no-restricted-globals": ["error", "document", "window", "navigator"],
    },
  },
  {
    // The resampler and its writers are shared by the app's worker and the command line: no Node APIs.
    files: ["src/raster/**/*.ts"],
    languageOptions: { globals: {} },
    rules: {
      "no-restricted-imports": ["error", { patterns: ["leaflet", "node:*", "fs", "path", "zlib"] }],
      "no-restricted-globals": ["error", "document", "window", "navigator", "process", "Buffer", "require"],
    },
  },
);
