import { defineConfig, type Plugin } from "vite";
import { execFileSync } from "node:child_process";
import { readdirSync, readFileSync, rmSync, writeFileSync } from "node:fs";
import { join, resolve } from "node:path";

const root = import.meta.dirname;
const out = resolve(root, "dist/core");

/**
 * The core's typings next to its bundle: tsc emits one .d.ts per source file into dist/core, and
 * their relative specifiers get ".js" ("./vec" → "./vec.js"), which every moduleResolution
 * (node16, nodenext, bundler) resolves to the .d.ts beside it.
 */
function coreTypings(): Plugin {
  return {
    name: "qh-core-typings",
    apply: "build",
    closeBundle() {
      const tsc = resolve(root, "node_modules/.bin/tsc");
      execFileSync(tsc, ["-p", "src/core/tsconfig.json", "--noEmit", "false", "--declaration", "--emitDeclarationOnly", "--outDir", out], { cwd: root, stdio: "inherit" });
      for (const file of readdirSync(out).filter((f) => f.endsWith(".d.ts"))) {
        const path = join(out, file);
        const text = readFileSync(path, "utf8").replace(/((?:from|import)\s*\(?\s*")(\.\.?\/[^"]+?)(?<!\.js)(")/g, "$1$2.js$3");
        writeFileSync(path, text);
      }
    },
  };
}

// dist/core/index.js (+ .d.ts): the pure math core as one ES module with no DOM and no
// dependencies, for Node and bundlers (the package's quintic-hermite-applet/core). Not minified:
// it is a library to read and to bundle. `vite build` runs this after the element (vite.config.ts).
export default defineConfig({
  plugins: [coreTypings()],
  build: {
    target: "es2022",
    outDir: out,
    emptyOutDir: true,
    copyPublicDir: false,
    minify: false,
    lib: {
      entry: resolve(root, "src/core/index.ts"),
      formats: ["es"],
      fileName: () => "index.js",
    },
  },
});
