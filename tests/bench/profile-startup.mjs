#!/usr/bin/env node
/**
 * `node tests/bench/profile-startup.mjs [--page=applet-only/index.html] [--runs=3] [--out=trace.json]`:
 * where the applet's start-up goes under the phone profile (phone.mjs). Builds the site with
 * source maps, loads the page `runs` times in fresh contexts with a Chromium trace (timeline
 * events and V8's CPU profile) from navigation to its first rendered frame, and prints, as
 * medians over the runs: milestones, the main thread's time by kind of work, JS time by the
 * element's landmarks, and the top functions and source files by self time. `--out` keeps the
 * last run's trace (open it in DevTools' Performance panel). Pages: applet-only/index.html (one
 * applet alone), index.html, lesson.html.
 */
import { readFileSync, writeFileSync } from "node:fs";
import { join } from "node:path";
import { launch } from "./browser.mjs";
import { buildSite, makeWorkDir, ROOT } from "./build.mjs";
import { fmt, median, printTable } from "./harness.mjs";
import { installPaintProbe } from "./paint-probe.mjs";
import { newPhonePage, PHONE_LABEL } from "./phone.mjs";
import { serve } from "./serve.mjs";
import { mainThreadPhases } from "./trace-phases.mjs";
import { frameMapper, landmarkTimes, profileSamples, selfTimes } from "./trace-profile.mjs";

const arg = (name, fallback) => process.argv.find((a) => a.startsWith(`--${name}=`))?.slice(name.length + 3) ?? fallback;
const PAGE = arg("page", "applet-only/index.html");
const RUNS = Number(arg("runs", 3));
const OUT = arg("out", null);

/** Trace categories: the timeline, V8's execution, compile and CPU profile, user timing marks. */
const CATEGORIES = ["devtools.timeline", "disabled-by-default-devtools.timeline", "toplevel", "loading", "blink.user_timing", "v8", "v8.execute", "disabled-by-default-v8.compile", "disabled-by-default-v8.cpu_profiler"];

/** The element's landmarks in its source: the line of each method's definition. */
function landmarks() {
  const file = "src/element/applet-element.ts";
  const lines = readFileSync(join(ROOT, file), "utf8").split("\n");
  const at = (re) => lines.findIndex((l) => re.test(l)) + 1;
  return [
    { label: "element constructor", re: /^\s+constructor\(/ },
    { label: "connectedCallback", re: /^\s+connectedCallback\(/ },
    { label: "attributeChangedCallback", re: /^\s+attributeChangedCallback\(/ },
    { label: "draw (#draw: panels, stage)", re: /^\s+#draw\(/ },
  ].map((l) => ({ label: l.label, file, line: at(l.re) })).concat(nearViewport()).filter((l) => l.line > 0);
}

/** The batch that starts the applets near the viewport (src/element/near-viewport.ts), when it exists. */
function nearViewport() {
  const file = "src/element/near-viewport.ts";
  try {
    const line = readFileSync(join(ROOT, file), "utf8").split("\n").findIndex((l) => /^function measure\(/.test(l)) + 1;
    return [{ label: "near-viewport batch (reads boxes: a layout)", file, line }];
  } catch {
    return [];
  }
}

/** Loads PAGE once with a trace; resolves to the trace's events and the page's own timings (ms from navigation). */
async function tracedLoad(browser, url) {
  const { context, page } = await newPhonePage(browser);
  try {
    await page.addInitScript(installPaintProbe);
    await browser.startTracing(page, { categories: CATEGORIES });
    await page.goto(url + PAGE, { waitUntil: "load", timeout: 60_000 });
    const times = await page.evaluate(() => new Promise((resolve) => {
      const done = () => {
        const at = (name) => performance.getEntriesByName(name)[0]?.startTime;
        if (at("qh:painted") === undefined || at("first-contentful-paint") === undefined) return false;
        resolve({ fcp: at("first-contentful-paint"), firstFrame: at("qh:first-frame"), drawn: at("qh:drawn"), painted: at("qh:painted") });
        return true;
      };
      if (!done()) new PerformanceObserver((_, o) => done() && o.disconnect()).observe({ entryTypes: ["mark", "paint"] });
    }));
    const trace = JSON.parse((await browser.stopTracing()).toString("utf8"));
    return { events: trace.traceEvents ?? trace, times, raw: trace };
  } finally {
    await context.close();
  }
}

/** One run's figures from its trace: milestones, main-thread kinds, landmarks and self times. */
function analyze({ events, times }, url, site) {
  const mark = events.find((e) => e.name === "qh:painted" && e.cat.includes("blink.user_timing"));
  if (!mark) throw new Error("the trace has no qh:painted mark");
  const { pid, tid } = mark;
  const t1 = mark.ts;
  const t0 = t1 - times.painted * 1000; // navigation start on the trace's clock
  const ms = (ts) => (ts - t0) / 1000;
  const sent = new Map(events.filter((e) => e.name === "ResourceSendRequest" && e.pid === pid).map((e) => [e.args.data.requestId, e.args.data.url]));
  const scripts = events.filter((e) => e.name === "ResourceFinish" && e.pid === pid && /\.js$/.test(sent.get(e.args.data.requestId) ?? ""));
  const evaluate = events.filter((e) => /^(EvaluateScript|v8\.evaluateModule)$/.test(e.name) && e.pid === pid && e.tid === tid && e.ts >= t0).sort((a, b) => a.ts - b.ts);
  const milestones = {
    "scripts received (last .js)": Math.max(...scripts.map((e) => ms(e.ts))),
    "script evaluation starts": evaluate.length ? ms(evaluate[0].ts) : NaN,
    "first contentful paint": times.fcp,
    "qh:first-frame (the element's draw starts)": times.firstFrame,
    "first frame drawn": times.drawn,
    "first frame rendered": times.painted,
  };
  const phases = mainThreadPhases(events, pid, tid, t0, t1);
  const samples = profileSamples(events, pid, tid, t0, t1);
  const mapFrame = frameMapper(site, url, ROOT);
  return { milestones, phases, landmarks: landmarkTimes(samples, mapFrame, landmarks()), self: selfTimes(samples, mapFrame, 15), jsBytes: scripts.map((e) => e.args.data.encodedDataLength).reduce((a, b) => a + b, 0) };
}

/** Rows [key, median over runs] of the objects `runs.map(pick)`. */
function medians(runs, pick) {
  return Object.keys(pick(runs[0])).map((k) => [k, fmt(median(runs.map((r) => pick(r)[k])), 0)]);
}

/** Top entries of a per-run list (`pick(run)` → [{key fields…, ms}]) by mean ms over the runs. */
function meanTop(runs, pick, keyOf, n) {
  const sum = new Map();
  for (const r of runs) for (const x of pick(r)) sum.set(keyOf(x), (sum.get(keyOf(x)) ?? 0) + x.ms / runs.length);
  return [...sum].sort((a, b) => b[1] - a[1]).slice(0, n);
}

const work = makeWorkDir();
const site = await buildSite(work.dir, { sourcemap: "hidden" });
const server = await serve(site, { gzip: true });
const { browser, version } = await launch();
try {
  const runs = [];
  let last = null;
  for (let i = 0; i < RUNS; i++) {
    last = await tracedLoad(browser, server.url);
    runs.push(analyze(last, server.url, site));
  }
  if (OUT) writeFileSync(OUT, JSON.stringify(last.raw));
  console.log(`Start-up profile of ${PAGE}: Chromium ${version}, ${PHONE_LABEL}; median of ${RUNS} load${RUNS > 1 ? "s" : ""}, ms`);
  console.log(`  scripts transferred: ${fmt(median(runs.map((r) => r.jsBytes)) / 1024, 1)} KB (gzipped)`);
  printTable("Milestones (ms from navigation)", ["milestone", "ms"], medians(runs, (r) => r.milestones));
  printTable("Main thread from navigation to the first rendered frame, by kind (self time, ms)", ["kind", "ms"], medians(runs, (r) => r.phases));
  printTable("JavaScript by the element's landmarks (CPU samples, each to the innermost landmark on its stack, ms)", ["landmark", "ms"], medians(runs, (r) => r.landmarks));
  printTable("V8's pseudo-frames (CPU samples, ms)", ["frame", "ms"], medians(runs, (r) => r.self.pseudo));
  printTable("Top functions by self time (mean over the runs; JS self time includes browser work it forces, e.g. a layout read)", ["function", "source", "ms"], meanTop(runs, (r) => r.self.functions, (x) => `${x.name}\t${x.where}`, 15).map(([k, v]) => [...k.split("\t"), fmt(v, 1)]));
  printTable("Self time by source file (mean over the runs)", ["file", "ms"], meanTop(runs, (r) => r.self.files, (x) => x.file, 12).map(([k, v]) => [k, fmt(v, 1)]));
  printTable("Inclusive time by source file (a sample counts for every file on its stack; mean over the runs)", ["file", "ms"], meanTop(runs, (r) => r.self.inclusive, (x) => x.file, 15).map(([k, v]) => [k, fmt(v, 1)]));
} finally {
  await browser.close();
  await server.close();
  work.cleanup();
}
