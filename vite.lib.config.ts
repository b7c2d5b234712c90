import { defineConfig, type Plugin } from "vite";
import { readFileSync } from "node:fs";
import { resolve } from "node:path";
import { gzipSync } from "node:zlib";
// @ts-expect-error -- a plain .mjs script without typings; BUDGET and GOAL are numbers
import { BUDGET, GOAL } from "./scripts/check-size.mjs";

const root = import.meta.dirname;

/** Ships the hand-written typings next to the module: dist/quintic-hermite-applet.d.ts. */
function typings(): Plugin {
  return {
    name: "qh-element-typings",
    generateBundle() {
      const source = readFileSync(resolve(root, "src/element/quintic-hermite-applet.d.ts"), "utf8");
      this.emitFile({ type: "asset", fileName: "quintic-hermite-applet.d.ts", source });
    },
  };
}

/**
 * Prints the element's size against its budget and goal after every build (the figure is wanted
 * where the build runs), saying "over budget" only when it is. `npm run size` is the check that
 * fails over budget; `npm test` runs it right after the build.
 */
function sizeReport(): Plugin {
  return {
    name: "qh-size-report",
    apply: "build",
    writeBundle(options, bundle) {
      const chunk = bundle["quintic-hermite-applet.js"];
      if (!chunk || chunk.type !== "chunk") return;
      const raw = Buffer.byteLength(chunk.code);
      const gz = gzipSync(chunk.code, { level: 9 }).length;
      const kb = (n: number): string => `${(n / 1024).toFixed(1)} KB`;
      const budget: number = BUDGET;
      const goal: number = GOAL;
      this.info(`quintic-hermite-applet.js: ${kb(raw)} raw, ${kb(gz)} gzipped — ${gz > budget ? "over budget" : "within budget"} (budget ${kb(budget)}, goal ${kb(goal)}; npm run size checks it)`);
    },
  };
}

// dist/quintic-hermite-applet.js: one self-contained ES module (styles inlined, no further
// requests) that defines <quintic-hermite-applet> when loaded. `vite build` runs this after the
// site build (see vite.config.ts); it can also run alone. It must not empty dist/.
export default defineConfig({
  plugins: [typings(), sizeReport()],
  build: {
    target: "es2022",
    emptyOutDir: false,
    copyPublicDir: false,
    minify: true,
    // Vite leaves whitespace and comments in ES library builds; minify the output itself too.
    rollupOptions: { output: { minify: true } },
    lib: {
      entry: resolve(root, "src/element/register.ts"),
      formats: ["es"],
      fileName: () => "quintic-hermite-applet.js",
    },
  },
});
