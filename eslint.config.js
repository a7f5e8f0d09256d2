// @ts-check
import js from "@eslint/js";
import tseslint from "typescript-eslint";
import globals from "globals";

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
    // The geometry stays pure: no Leaflet, no DOM.
    files: ["src/geometry/**/*.ts", "src/sim/**/*.ts"],
    languageOptions: { globals: {} },
    rules: {
      "no-restricted-imports": ["error", { patterns: ["leaflet", "../ui/*", "../io/*", "../state/*"] }],
      "no-restricted-globals": ["error", "document", "window", "navigator"],
    },
  },
);
