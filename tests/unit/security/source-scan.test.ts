/**
 * A reviewed source scan: nothing in src/ (or the two pages) builds markup from strings, runs
 * strings as code, wires inline event handlers, or talks to the network. Any new occurrence
 * fails this test until it is reviewed and added to ALLOWLIST below with a reason.
 *
 * Comment lines (JSDoc/block/line comments at the start of a line) are not code and are skipped;
 * a pattern in a trailing comment after code still counts (rename the comment or allow it).
 */
import { readdirSync, readFileSync, statSync, existsSync } from "node:fs";
import { join, relative, resolve } from "node:path";
import { describe, expect, test } from "vitest";

const ROOT = resolve(import.meta.dirname, "../../..");

/** A reviewed occurrence: the file (relative to the project root), the exact trimmed line, and why it is safe. */
interface Allowed {
  file: string;
  line: string;
  reason: string;
}

/** Reviewed exceptions. Keep this short; every entry needs a reason a reviewer agreed to. */
const ALLOWLIST: Allowed[] = [];

/** Building DOM from strings or running strings as code. */
const UNSAFE: [name: string, pattern: RegExp][] = [
  ["innerHTML", /\binnerHTML\b/],
  ["outerHTML", /\bouterHTML\b/],
  ["insertAdjacentHTML", /\binsertAdjacentHTML\b/],
  ["document.write", /\bdocument\s*\.\s*write(ln)?\b/],
  ["eval(", /(^|[^\w$.])eval\s*\(/],
  ["new Function", /\bnew\s+Function\b/],
  ["Function(…) call", /(^|[^\w$.])Function\s*\(/],
  ["setAttribute(\"on…\")", /\bsetAttribute(NS)?\s*\(\s*(\w+\s*,\s*)?["'`]on/i],
  ["string timer", /\bset(Timeout|Interval)\s*\(\s*["'`]/],
  ["createContextualFragment", /\bcreateContextualFragment\b/],
  ["DOMParser", /\bDOMParser\b/],
  ["srcdoc", /\bsrcdoc\b/],
  ["javascript: URL", /javascript\s*:/i],
];

/** Anything that could send or fetch data. */
const NETWORK: [name: string, pattern: RegExp][] = [
  ["fetch(", /(^|[^\w$])fetch\s*\(/],
  ["XMLHttpRequest", /\bXMLHttpRequest\b/],
  ["WebSocket", /\bWebSocket\b/],
  ["EventSource", /\bEventSource\b/],
  ["navigator.sendBeacon", /\bsendBeacon\b/],
  ["RTCPeerConnection", /\bRTCPeerConnection\b/],
  ["serviceWorker", /\bserviceWorker\b/],
  ["importScripts", /\bimportScripts\b/],
  ["dynamic import(", /(^|[^\w$.])import\s*\(/],
  ["import of a URL", /\bimport\b[^;\n]*["'`](https?:)?\/\//],
  ["URL in CSS url() or @import", /(url\(\s*["']?(https?:)?\/\/|@import)/i],
];

/** In the HTML pages: inline handlers, external scripts, styles or frames. */
const HTML_ONLY: [name: string, pattern: RegExp][] = [
  ["inline event handler attribute", /<[^>]*\son[a-z]+\s*=/i],
  ["external resource", /\b(src|href)\s*=\s*["']?(https?:)?\/\//i],
];

function walk(dir: string): string[] {
  const out: string[] = [];
  for (const name of readdirSync(dir)) {
    const path = join(dir, name);
    if (statSync(path).isDirectory()) out.push(...walk(path));
    else out.push(path);
  }
  return out;
}

const FILES = [
  ...walk(join(ROOT, "src")),
  ...["index.html", "demo.html"].map((f) => join(ROOT, f)).filter((f) => existsSync(f)),
].sort();

/** The file's lines that are code: whole-line comments removed (the line numbers kept). */
function codeLines(path: string): { n: number; text: string }[] {
  const lines = readFileSync(path, "utf8").split(/\r?\n/);
  const out: { n: number; text: string }[] = [];
  let inBlock = false;
  lines.forEach((raw, i) => {
    let text = raw.trim();
    if (inBlock) {
      const end = text.indexOf("*/");
      if (end < 0) return;
      inBlock = false;
      text = text.slice(end + 2).trim();
    }
    if (path.endsWith(".html")) {
      if (text.startsWith("<!--") && text.endsWith("-->")) return;
    } else {
      if (text.startsWith("//")) return;
      while (text.startsWith("/*")) {
        const end = text.indexOf("*/", 2);
        if (end < 0) {
          inBlock = true;
          return;
        }
        text = text.slice(end + 2).trim();
      }
    }
    if (text !== "") out.push({ n: i + 1, text });
  });
  return out;
}

interface Finding {
  file: string;
  n: number;
  line: string;
  what: string;
}

function scan(patterns: [string, RegExp][], filter: (file: string) => boolean = () => true): Finding[] {
  const findings: Finding[] = [];
  for (const path of FILES.filter(filter)) {
    const file = relative(ROOT, path);
    for (const { n, text } of codeLines(path)) {
      for (const [what, re] of patterns) {
        if (re.test(text)) findings.push({ file, n, line: text, what });
      }
    }
  }
  return findings;
}

const allowed = (f: Finding): boolean => ALLOWLIST.some((a) => a.file === f.file && a.line === f.line);
const report = (fs: Finding[]): string => fs.map((f) => `${f.file}:${f.n}  [${f.what}]  ${f.line}`).join("\n");

describe("source scan", () => {
  test("scans the sources and pages it should", () => {
    const names = FILES.map((f) => relative(ROOT, f));
    expect(names).toContain("src/main.ts");
    expect(names).toContain("src/element/applet-element.ts");
    expect(names).toContain("index.html");
    expect(names.length).toBeGreaterThan(20);
  });

  test("no HTML from strings, no strings run as code, no inline handlers (outside the reviewed allowlist)", () => {
    const found = scan(UNSAFE).filter((f) => !allowed(f));
    expect(found, `unreviewed occurrences:\n${report(found)}`).toEqual([]);
  });

  test("no network access from any source file", () => {
    const found = scan(NETWORK).filter((f) => !allowed(f));
    expect(found, `network access in the sources:\n${report(found)}`).toEqual([]);
  });

  test("the pages have no inline event handlers and load nothing from another origin", () => {
    const found = scan(HTML_ONLY, (f) => f.endsWith(".html")).filter((f) => !allowed(f));
    expect(found, `in the pages:\n${report(found)}`).toEqual([]);
  });

  test("every allowlist entry still matches a line (stale entries are removed)", () => {
    const all = [...scan(UNSAFE), ...scan(NETWORK), ...scan(HTML_ONLY, (f) => f.endsWith(".html"))];
    for (const a of ALLOWLIST) {
      expect(a.reason.length, `allowlist entry ${a.file}: a reason`).toBeGreaterThan(10);
      expect(all.some((f) => f.file === a.file && f.line === a.line), `stale allowlist entry ${a.file}: ${a.line}`).toBe(true);
    }
  });

  test("the scanner itself finds what it looks for (self-check on synthetic lines)", () => {
    const hits = (line: string, patterns: [string, RegExp][]) => patterns.filter(([, re]) => re.test(line)).map(([w]) => w);
    expect(hits("el.innerHTML = s;", UNSAFE)).toContain("innerHTML");
    expect(hits("document.write(x)", UNSAFE)).toContain("document.write");
    expect(hits("const f = new Function('a', b);", UNSAFE)).toContain("new Function");
    expect(hits("eval(code)", UNSAFE)).toContain("eval(");
    expect(hits('el.setAttribute("onclick", s)', UNSAFE)).toContain('setAttribute("on…")');
    expect(hits("x.retrieval(1)", UNSAFE)).toEqual([]);
    expect(hits("await fetch(url)", NETWORK)).toContain("fetch(");
    expect(hits("navigator.sendBeacon(u, d)", NETWORK)).toContain("navigator.sendBeacon");
    expect(hits('const m = await import("https://cdn.example/x.js")', NETWORK)).toEqual(expect.arrayContaining(["dynamic import(", "import of a URL"]));
    expect(hits('import { a } from "./b";', NETWORK)).toEqual([]);
    expect(hits('<button onclick="x()">', HTML_ONLY)).toContain("inline event handler attribute");
    expect(hits('<script src="https://cdn.example/x.js">', HTML_ONLY)).toContain("external resource");
    expect(hits('<script type="module" src="./quintic-hermite-applet.js">', HTML_ONLY)).toEqual([]);
  });
});
