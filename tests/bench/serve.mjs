/**
 * A tiny static file server for the built site on 127.0.0.1 (an ephemeral port), so the
 * browser benchmarks need no other server and cannot collide with one already running. With
 * `gzip`, text files go gzipped to a browser that accepts it, as a web host or CDN sends them
 * (what a throttled network carries is then the bytes a student's phone would get).
 */
import { createServer } from "node:http";
import { readFile } from "node:fs/promises";
import { extname, join, normalize } from "node:path";
import { gzipSync } from "node:zlib";

const TYPES = {
  ".html": "text/html; charset=utf-8",
  ".js": "text/javascript; charset=utf-8",
  ".mjs": "text/javascript; charset=utf-8",
  ".css": "text/css; charset=utf-8",
  ".svg": "image/svg+xml",
  ".png": "image/png",
  ".json": "application/json",
};

/** Serves `dir` (gzipped text with `gzip`); resolves to {url, close()} once listening. */
export function serve(dir, { gzip = false } = {}) {
  const zipped = new Map(); // file → its gzipped bytes (compressed once, not on every load)
  const server = createServer(async (req, res) => {
    const path = normalize(decodeURIComponent(new URL(req.url, "http://x").pathname)).replace(/^(\.\.[/\\])+/, "");
    const file = join(dir, path.endsWith("/") ? `${path}index.html` : path);
    try {
      const type = TYPES[extname(file)] ?? "application/octet-stream";
      const zip = gzip && /^(text|image\/svg|application\/json)/.test(type) && /\bgzip\b/.test(req.headers["accept-encoding"] ?? "");
      if (zip && !zipped.has(file)) zipped.set(file, gzipSync(await readFile(file)));
      const body = zip ? zipped.get(file) : await readFile(file);
      res.writeHead(200, { "content-type": type, "cache-control": "no-store", ...(zip && { "content-encoding": "gzip" }) });
      res.end(body);
    } catch {
      res.writeHead(404).end("not found");
    }
  });
  return new Promise((resolve, reject) => {
    server.once("error", reject);
    server.listen(0, "127.0.0.1", () => {
      const { port } = server.address();
      resolve({ url: `http://127.0.0.1:${port}/`, close: () => new Promise((r) => server.close(() => r())) });
    });
  });
}
