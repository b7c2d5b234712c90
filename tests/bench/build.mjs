/**
 * Builds what the benchmarks measure into a private temporary folder (other builds of dist/ may
 * run at the same time): the core as one Node-importable ES module, the site and the
 * single-file element, a blank Vite page and a bare canvas page for the start-up comparisons, a
 * page holding just one applet, and the JSXGraph peer page for the drag and start-up comparisons.
 */
import { cpSync, mkdtempSync, rmSync } from "node:fs";
import { tmpdir } from "node:os";
import { join, resolve } from "node:path";
import { build } from "vite";

/** The repository root. */
export const ROOT = resolve(import.meta.dirname, "../..");

/** A fresh temporary folder for one bench run; `cleanup()` removes it. */
export function makeWorkDir() {
  const dir = mkdtempSync(join(tmpdir(), "qh-bench-"));
  return { dir, cleanup: () => rmSync(dir, { recursive: true, force: true }) };
}

/** Builds src/core/index.ts (unminified, es2022) to `<dir>/core/core.mjs`; returns its path. */
export async function buildCore(dir) {
  const outDir = join(dir, "core");
  await build({
    root: ROOT,
    configFile: false,
    logLevel: "warn",
    build: {
      target: "es2022",
      outDir,
      minify: false,
      emptyOutDir: true,
      lib: { entry: join(ROOT, "src/core/index.ts"), formats: ["es"], fileName: () => "core.mjs" },
    },
  });
  return join(outDir, "core.mjs");
}

/**
 * Builds into `<dir>/site`: the standalone page index.html and the lesson lesson.html (the
 * settings of vite.config.ts, without its demo page, so work in progress there cannot break the
 * bench; the lesson loads the element from beside it, as an instructor's page does), the element
 * with vite.lib.config.ts, the blank page at `blank/index.html`, the bare canvas curve at
 * `bare-curve/index.html`, the JSXGraph peer at `jsxgraph/index.html` and one applet alone at
 * `applet-only/index.html`. `sourcemap: "hidden"` adds source maps (`.map` beside each script,
 * not linked from it) for the start-up profile; the code is the same.
 */
export async function buildSite(dir, { sourcemap = false } = {}) {
  const outDir = join(dir, "site");
  await build({
    root: ROOT,
    configFile: false,
    base: "./",
    logLevel: "warn",
    build: { target: "es2022", outDir, emptyOutDir: true, sourcemap, rollupOptions: { input: { index: join(ROOT, "index.html"), lesson: join(ROOT, "lesson.html") } } },
  });
  await build({ root: ROOT, configFile: join(ROOT, "vite.lib.config.ts"), logLevel: "warn", build: { outDir, emptyOutDir: false, sourcemap } });
  cpSync(join(ROOT, "tests/bench/applet-only"), join(outDir, "applet-only"), { recursive: true });
  for (const page of ["blank", "bare-curve", "jsxgraph"]) {
    await build({
      root: join(ROOT, "tests/bench", page),
      configFile: false,
      base: "./",
      logLevel: "warn",
      build: {
        target: "es2022",
        outDir: join(outDir, page),
        emptyOutDir: false,
        chunkSizeWarningLimit: 2000, // JSXGraph is about 1 MB minified
        rollupOptions: { onwarn: (w, warn) => w.code !== "EVAL" && warn(w) }, // JSXGraph's JessieCode parser uses eval
      },
    });
  }
  return outDir;
}
