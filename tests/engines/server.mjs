// A tiny static server for the engines suite: the built app (dist/) on 127.0.0.1, with the error
// recorder put first in every HTML page, plus the suite's own fixtures under /__engines/ (never
// written to dist/). The strict-CSP host page gets its policy as a response header.
import { createServer } from "node:http";
import { readFile } from "node:fs/promises";
import { extname, join, normalize, resolve } from "node:path";

const here = import.meta.dirname;
const dist = resolve(here, "../../dist");
const fixtures = resolve(here, "fixtures");

export const STRICT_CSP = "default-src 'self'; script-src 'self'; style-src 'self'";

const types = {
  ".html": "text/html; charset=utf-8",
  ".js": "text/javascript; charset=utf-8",
  ".css": "text/css; charset=utf-8",
  ".json": "application/json",
  ".png": "image/png",
  ".svg": "image/svg+xml",
  ".ts": "text/plain; charset=utf-8",
};

/** The file a request path names: /__engines/NAME from fixtures/, anything else from dist/. */
function fileFor(pathname) {
  if (pathname === "/__errors.js") return join(fixtures, "errors.js");
  const [base, rel] = pathname.startsWith("/__engines/") ? [fixtures, pathname.slice("/__engines/".length)] : [dist, pathname.slice(1)];
  const file = normalize(join(base, rel || "index.html"));
  return file.startsWith(base) ? file : null;
}

/** Starts the server on 127.0.0.1:port; resolves to { url, close() }. */
export async function serve(port) {
  const server = createServer(async (req, res) => {
    const { pathname } = new URL(req.url ?? "/", "http://x");
    const file = fileFor(decodeURIComponent(pathname.endsWith("/") ? `${pathname}index.html` : pathname));
    let body;
    try {
      if (!file) throw new Error("outside");
      body = await readFile(file);
    } catch {
      res.writeHead(404, { "content-type": "text/plain" }).end("not found");
      return;
    }
    const type = types[extname(file)] ?? "application/octet-stream";
    const headers = { "content-type": type, "cache-control": "no-store" };
    if (type.startsWith("text/html")) {
      body = body.toString("utf8").replace(/<head>/i, '<head>\n<script src="/__errors.js"></script>');
      if (pathname === "/__engines/csp-host.html") headers["content-security-policy"] = STRICT_CSP;
    }
    res.writeHead(200, headers).end(body);
  });
  await new Promise((ok, fail) => {
    server.once("error", fail);
    server.listen(port, "127.0.0.1", ok);
  });
  return {
    url: `http://127.0.0.1:${port}`,
    close: () => new Promise((ok) => server.close(() => ok())),
  };
}
