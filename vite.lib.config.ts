import { defineConfig, type Plugin } from "vite";
import { readFileSync } from "node:fs";
import { resolve } from "node:path";
import { gzipSync } from "node:zlib";
// @ts-expect-error -- a plain .mjs script without typings; BUDGET and GOAL are numbers
import { BUDGET, GOAL } from "./scripts/check-size.mjs";

const root = import.meta.dirname;

/**
 * Ships the hand-written typings next to the script: dist/quintic-hermite-applet.d.ts, and the
 * frameworks' dist/react.d.ts (JSX) and dist/vue.d.ts (GlobalComponents), which import it.
 */
function typings(): Plugin {
  const files: Record<string, string> = {
    "quintic-hermite-applet.d.ts": "src/element/quintic-hermite-applet.d.ts",
    "react.d.ts": "src/element/quintic-hermite-applet-react.d.ts",
    "vue.d.ts": "src/element/quintic-hermite-applet-vue.d.ts",
  };
  return {
    name: "qh-element-typings",
    generateBundle() {
      for (const [fileName, path] of Object.entries(files)) this.emitFile({ type: "asset", fileName, source: readFileSync(resolve(root, path), "utf8") });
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

// dist/quintic-hermite-applet.js: one self-contained script (styles inlined, no further requests)
// that defines <quintic-hermite-applet> when loaded: an IIFE with no exports, so it runs as a
// classic script and as a module, and imported in Node (SSR) it defines nothing and throws nothing. `vite build` runs this after the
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
      entry: resolve(root, "src/element/script.ts"),
      formats: ["iife"],
      name: "QuinticHermiteApplet",
      fileName: () => "quintic-hermite-applet.js",
    },
  },
});
