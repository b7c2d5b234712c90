import { build, defineConfig, type Plugin } from "vite";
import { resolve } from "node:path";

const root = import.meta.dirname;

/**
 * Dev server only: serves /quintic-hermite-applet.js (what demo.html and instructors' pages
 * load) from the element's source, so `npm run dev` shows demo.html as it ships.
 */
function devElementModule(): Plugin {
  return {
    name: "qh-dev-element-module",
    apply: "serve",
    configureServer(server) {
      server.middlewares.use((req, _res, next) => {
        if (req.url?.split("?")[0] === "/quintic-hermite-applet.js") req.url = "/src/element/register.ts";
        next();
      });
    },
  };
}

// One `vite build` makes all of dist/: the standalone page (index.html, ?embed for iframes), the
// demo course page (demo.html), the lesson (lesson.html; public/ is copied as it is) and then, via vite.lib.config.ts, the single-file element
// dist/quintic-hermite-applet.js with its typings, and via vite.core.config.ts the math core dist/core/.
export default defineConfig({
  base: "./",
  plugins: [devElementModule()],
  build: {
    target: "es2022",
    rollupOptions: {
      input: {
        index: resolve(root, "index.html"),
        demo: resolve(root, "demo.html"),
        lesson: resolve(root, "lesson.html"),
      },
    },
  },
  builder: {
    async buildApp(builder) {
      await builder.build(builder.environments.client);
      await build({ configFile: resolve(root, "vite.lib.config.ts"), mode: builder.config.mode });
      await build({ configFile: resolve(root, "vite.core.config.ts"), mode: builder.config.mode });
    },
  },
  server: { host: "127.0.0.1" },
  preview: { host: "127.0.0.1" },
});
