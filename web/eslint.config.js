// ESLint for all of web/ (flat config): JavaScript, TypeScript (typescript-eslint) and Vue
// (eslint-plugin-vue) rules, the layer rule of web/src (eslint/layers.js), and no formatting
// rules: Prettier formats (prettier.config.js); `npm run lint` runs both checks, `npm run format`
// writes Prettier's formatting.
import js from "@eslint/js";
import prettier from "eslint-config-prettier/flat";
import { defineConfig } from "eslint/config";
import vue from "eslint-plugin-vue";
import globals from "globals";
import tseslint from "typescript-eslint";

import layers from "./eslint/layers.js";

export default defineConfig(
  {
    // generated files (their generators own their form) and build output
    ignores: ["dist/**", "src/model/generated/**", "**/__fixtures__/**"],
  },
  js.configs.recommended,
  tseslint.configs.recommended,
  vue.configs["flat/recommended"],
  {
    files: ["**/*.vue"],
    languageOptions: { parserOptions: { parser: tseslint.parser } },
  },
  {
    languageOptions: { ecmaVersion: 2022, sourceType: "module", globals: { ...globals.browser } },
    rules: {
      "@typescript-eslint/no-unused-vars": ["error", { argsIgnorePattern: "^_", varsIgnorePattern: "^_" }],
      // the order of a template's attributes is not checked (Prettier lays them out)
      "vue/attributes-order": "off",
      "vue/first-attribute-linebreak": "off",
    },
  },
  {
    // Node: configs, scripts, the end-to-end and benchmark specs
    files: ["*.{js,ts}", "scripts/**", "e2e/**", "benchmarks/**", "eslint/**", "**/*.mjs"],
    languageOptions: { globals: { ...globals.node } },
  },
  {
    // tests reach into components and fakes with `any`
    files: ["**/*.test.ts", "e2e/**", "benchmarks/**"],
    rules: { "@typescript-eslint/no-explicit-any": "off" },
  },
  {
    // the two places that inject HTML: KaTeX's output and text escaped before KaTeX runs
    files: ["src/components/common/KatexFormula.vue", "src/components/common/RichText.vue"],
    rules: { "vue/no-v-html": "off" },
  },
  {
    // the SPEC's symbol S (swing-path parameter) keeps its case
    files: ["src/components/steps/TrajectoryDrawing.vue", "src/views/StepGait.vue"],
    rules: { "vue/prop-name-casing": "off", "vue/attribute-hyphenation": "off" },
  },
  {
    // NUL marks a removed reference between the replace steps
    files: ["src/model/studentText.ts"],
    rules: { "no-control-regex": "off" },
  },
  {
    // the shell's one-word name is its role
    files: ["src/Shell.vue"],
    rules: { "vue/multi-word-component-names": "off" },
  },
  {
    files: ["src/**/*.{ts,vue}"],
    plugins: { quadlab: layers },
    rules: { "quadlab/layers": "error" },
  },
  prettier,
);
