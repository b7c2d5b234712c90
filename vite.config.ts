import { defineConfig } from "vite";
import { resolve } from "node:path";

// The standalone site: the applet page (index.html). The embeddable single-file element is
// built by vite.lib.config.ts into the same dist/ folder.
export default defineConfig({
  base: "./",
  build: {
    target: "es2022",
    rollupOptions: {
      input: {
        index: resolve(import.meta.dirname, "index.html"),
      },
    },
  },
  server: { host: "127.0.0.1" },
  preview: { host: "127.0.0.1" },
});
