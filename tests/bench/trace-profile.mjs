/**
 * The V8 CPU profile inside a Chromium trace (its Profile and ProfileChunk events), read as
 * samples with their stacks, each frame mapped through the build's source maps to the source
 * file and name it came from: self time by function and by source file, and JS time by the
 * element's landmarks (constructor, connectedCallback, its draw, module top level).
 */
import { existsSync, readFileSync } from "node:fs";
import { SourceMap } from "node:module";
import { dirname, join, relative, resolve } from "node:path";

/**
 * The samples of thread `pid`/`tid` between trace times `t0` and `t1` (µs): [{stack: [node, …
 * root-first], ms}], where a node is {functionName, url, lineNumber, columnNumber} and `ms` the
 * time until the next sample.
 */
export function profileSamples(events, pid, tid, t0, t1) {
  const head = events.find((e) => e.name === "Profile" && e.pid === pid && e.tid === tid);
  if (!head) throw new Error("the trace has no CPU profile for the page's main thread");
  const nodes = new Map();
  const ids = [];
  const deltas = [];
  for (const e of events) {
    if (e.name !== "ProfileChunk" || e.pid !== pid || e.id !== head.id) continue;
    const p = e.args.data.cpuProfile ?? {};
    for (const n of p.nodes ?? []) nodes.set(n.id, { ...n.callFrame, parent: n.parent });
    ids.push(...(p.samples ?? []));
    deltas.push(...(e.args.data.timeDeltas ?? []));
  }
  const stackOf = (id) => {
    const s = [];
    for (let n = nodes.get(id); n; n = nodes.get(n.parent)) s.unshift(n);
    return s;
  };
  const out = [];
  let t = head.args.data.startTime;
  const times = deltas.map((d) => (t += d));
  for (let i = 0; i < ids.length - 1; i++) {
    if (times[i] < t0 || times[i] >= t1) continue;
    out.push({ stack: stackOf(ids[i]), ms: Math.max(0, times[i + 1] - times[i]) / 1000 });
  }
  return out;
}

/**
 * A mapper from a profile frame to its origin through the source maps of the scripts served
 * from `siteDir` at `baseUrl` (`<script>.map` beside each): {file (relative to `root`), line
 * (1-based), name} or null for a frame outside them.
 */
export function frameMapper(siteDir, baseUrl, root) {
  const maps = new Map();
  const mapOf = (url) => {
    if (!maps.has(url)) {
      const file = url.startsWith(baseUrl) ? join(siteDir, new URL(url).pathname) : null;
      maps.set(url, file && existsSync(`${file}.map`) ? { map: new SourceMap(JSON.parse(readFileSync(`${file}.map`, "utf8"))), dir: dirname(file) } : null);
    }
    return maps.get(url);
  };
  return (f) => {
    const m = f.url && mapOf(f.url);
    const hit = m?.map.findEntry(f.lineNumber, f.columnNumber);
    if (!hit?.originalSource) return null;
    return { file: relative(root, resolve(m.dir, hit.originalSource)), line: hit.originalLine + 1, name: hit.name };
  };
}

/** Pseudo-frames of V8's profiler: not JavaScript. */
const NOT_JS = new Set(["(root)", "(program)", "(idle)", "(garbage collector)"]);

/** A frame's label: its name in the source (from the map) or in the profile, and where it is. */
export function frameLabel(f, origin) {
  const name = origin?.name || f.functionName || "(anonymous)";
  const where = origin ? `${origin.file}:${origin.line}` : f.url ? `${f.url.replace(/^https?:\/\/[^/]+\//, "")}:${f.lineNumber + 1}` : "(native)";
  return { name: f.functionName && origin?.name && origin.name !== f.functionName ? `${origin.name} (${f.functionName})` : name, where };
}

/** A frame's source file (mapped), its script's path, or "(native)". */
function fileOf(f, origin) {
  return origin?.file ?? (f.url ? f.url.replace(/^https?:\/\/[^/]+\//, "") : "(native)");
}

/**
 * Self time (ms) by function (top `n`, with source location) and by source file, inclusive time
 * by source file (a sample counts once for every file on its stack), and the time in V8's
 * pseudo-frames ((program): the browser's own work, (idle), (garbage collector)), from samples.
 */
export function selfTimes(samples, mapFrame, n = 15) {
  const byFn = new Map();
  const byFile = new Map();
  const inFile = new Map();
  const pseudo = {};
  const add = (m, k, ms) => m.set(k, (m.get(k) ?? 0) + ms);
  for (const s of samples) {
    const leaf = s.stack.at(-1);
    if (!leaf || NOT_JS.has(leaf.functionName)) {
      const k = leaf?.functionName ?? "(none)";
      pseudo[k] = (pseudo[k] ?? 0) + s.ms;
      continue;
    }
    const origin = mapFrame(leaf);
    const { name, where } = frameLabel(leaf, origin);
    add(byFn, `${name}\t${where}`, s.ms);
    add(byFile, fileOf(leaf, origin), s.ms);
    for (const file of new Set(s.stack.filter((f) => !NOT_JS.has(f.functionName)).map((f) => fileOf(f, mapFrame(f))))) add(inFile, file, s.ms);
  }
  const top = (m, k) => [...m].sort((a, b) => b[1] - a[1]).slice(0, k);
  return {
    functions: top(byFn, n).map(([key, ms]) => ({ name: key.split("\t")[0], where: key.split("\t")[1], ms })),
    files: top(byFile, 12).map(([file, ms]) => ({ file, ms })),
    inclusive: top(inFile, 15).map(([file, ms]) => ({ file, ms })),
    pseudo,
  };
}

/**
 * JS time (ms) by landmark: each JavaScript sample goes to the innermost landmark on its stack
 * (`landmarks`: [{label, file, line}] — a frame whose mapped origin is that file within a line
 * of that line), else to "module top level" when its outermost frame is a script's top level,
 * else to "other JS".
 */
export function landmarkTimes(samples, mapFrame, landmarks) {
  const out = Object.fromEntries([...landmarks.map((l) => [l.label, 0]), ["module top level (outside those)", 0], ["other JS (timers, events, microtasks)", 0]]);
  const cache = new Map();
  const landmarkOf = (f) => {
    const key = `${f.url}:${f.lineNumber}:${f.columnNumber}`;
    if (!cache.has(key)) {
      const o = mapFrame(f);
      cache.set(key, o ? landmarks.find((l) => o.file === l.file && Math.abs(o.line - l.line) <= 1)?.label : undefined);
    }
    return cache.get(key);
  };
  for (const s of samples) {
    const js = s.stack.filter((f) => !NOT_JS.has(f.functionName));
    if (!js.length) continue;
    const hit = js.map(landmarkOf).findLast(Boolean);
    const top = js[0].functionName === "" && js[0].lineNumber === 0 && js[0].columnNumber === 0;
    out[hit ?? (top ? "module top level (outside those)" : "other JS (timers, events, microtasks)")] += s.ms;
  }
  return out;
}
