import { defineConfig, type Plugin } from "vite";
import { readFileSync } from "node:fs";
import { resolve } from "node:path";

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

// dist/quintic-hermite-applet.js: one self-contained ES module (styles inlined, no further
// requests) that defines <quintic-hermite-applet> when loaded. `vite build` runs this after the
// site build (see vite.config.ts); it can also run alone. It must not empty dist/.
export default defineConfig({
  plugins: [typings()],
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
