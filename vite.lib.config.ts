import { defineConfig } from "vite";
import { resolve } from "node:path";

// dist/quintic-hermite-applet.js: one self-contained ES module (styles inlined) that defines
// <quintic-hermite-applet> when loaded. Runs after the site build, so it must not empty dist/.
export default defineConfig({
  build: {
    target: "es2022",
    emptyOutDir: false,
    copyPublicDir: false,
    lib: {
      entry: resolve(import.meta.dirname, "src/element/register.ts"),
      formats: ["es"],
      fileName: () => "quintic-hermite-applet.js",
    },
  },
});
