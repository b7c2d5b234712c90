/**
 * Scrolling the lesson: lesson.html scrolled from top to bottom at a steady pace, so each of its
 * applets starts as it nears the viewport, then the same scroll again from the top (every
 * applet started by then), beside the same page without applets scrolled alike (the floor) and
 * the standalone page (index.html) at rest for as long, in a rotated order in one run. The
 * scroll is scripted in the page (scrollTo each frame, at PACE × the time since the first
 * frame: a late frame jumps further, as a fling does), not wheel events: Playwright waits for
 * each wheel event's handling, so their pace follows the load. Main-thread busy share, long
 * animation frames and dropped frames as in the drag benchmarks.
 */
import { newPage } from "./browser.mjs";
import { busyShare, debugFrames, droppedFrames, gapsOf } from "./frames.mjs";
import { fmt, median, printTable, summarizeRuns } from "./harness.mjs";
import { installProbe } from "./probe.mjs";

/** The scroll's pace in CSS px per second (1.25 screens of 800 px a second: a brisk skim). */
export const PACE = 1000;

/** The floor's stand-in for an applet the element never defines: an empty box of about an applet's height. */
const PLACEHOLDER = "quintic-hermite-applet:not(:defined) { display: block; height: 420px; border: 1px solid #d5dae1; }";

/**
 * Opens `path` with the probe, waits for its first applet frame and a rest; returns {context,
 * page}. With `bare`, the element's module is served empty (the page keeps its own scripts) and
 * each applet is a PLACEHOLDER box: the page without applets, about as long.
 */
async function open(browser, url, path, bare = false) {
  const { context, page } = await newPage(browser);
  await page.addInitScript(installProbe);
  if (bare) {
    await page.route("**/quintic-hermite-applet.js", (r) => r.fulfill({ body: "", contentType: "text/javascript; charset=utf-8" }));
    await page.addInitScript((css) => document.addEventListener("DOMContentLoaded", () => document.head.append(Object.assign(document.createElement("style"), { textContent: css }))), PLACEHOLDER);
  }
  await page.goto(url + path, { waitUntil: "load" });
  if (!bare) await page.waitForFunction(() => performance.getEntriesByName("qh:first-frame").length > 0 || performance.getEntriesByName("qh:first-frame:probe").length > 0);
  await page.waitForTimeout(500); // the start-up's tail is the start-up benchmark's, not this one's
  return { context, page };
}

/** How many of the page's applets have drawn a frame, how many it has, and the frames they drew in all. */
function started(page) {
  return page.evaluate(() => {
    const all = [...document.querySelectorAll("quintic-hermite-applet")];
    const frames = all.map((el) => el.drawStats?.().frames ?? 0);
    return { drawn: frames.filter((n) => n > 0).length, of: all.length, frames: frames.reduce((a, b) => a + b, 0) };
  });
}

/**
 * Measures `act(page)` (which resolves when done) as one window: CDP busy share, the probe's
 * browser frames and long animation frames, then two frames more for the last of the work;
 * with BENCH_DEBUG, prints when its long frames happened (`label` names the window).
 */
async function measured(context, page, act, label) {
  const cdp = await context.newCDPSession(page);
  await cdp.send("Performance.enable", { timeDomain: "timeTicks" });
  await page.evaluate(() => window.__qh.start());
  const m0 = await cdp.send("Performance.getMetrics");
  const extra = await act(page);
  await page.evaluate(() => new Promise((r) => window.__qh.raf(() => window.__qh.raf(r))));
  const m1 = await cdp.send("Performance.getMetrics");
  const w = await page.evaluate(() => window.__qh.stop());
  const gaps = gapsOf(w.frames);
  const share = busyShare(m0, m1);
  debugFrames(label, w, share.elapsedMs);
  return {
    ...share,
    frames: w.frames.length,
    frameMs: median(gaps),
    dropped: droppedFrames(gaps),
    loaf: w.loaf.length,
    loafMax: Math.max(0, ...w.loaf.map((e) => e.duration)),
    loafUnsupported: w.loafUnsupported,
    ...extra,
  };
}

/** Scrolls the page from its top to its bottom at `pace` px/s, in the page; resolves to the distance. */
function scrollDown(page, pace) {
  return page.evaluate((pace) => new Promise((resolve) => {
    let t0;
    const tick = (ts) => {
      t0 ??= ts;
      const end = document.documentElement.scrollHeight - innerHeight;
      const y = Math.min(end, (pace * (ts - t0)) / 1000);
      scrollTo({ top: y, behavior: "instant" });
      if (y < end) window.__qh.raf(tick);
      else resolve({ distance: end, scrollMs: ts - t0 });
    };
    window.__qh.raf(tick);
  }), pace);
}

/**
 * The lesson scrolled twice (see the file's comment): the first scroll's and the second's
 * figures, with how many applets had drawn before, after the first scroll and of all.
 */
async function lessonOnce(browser, url, pace) {
  const { context, page } = await open(browser, url, "lesson.html");
  try {
    const before = await started(page);
    const first = await measured(context, page, (p) => scrollDown(p, pace), "lesson, first scroll");
    const after = await started(page);
    if (after.drawn < after.of) throw new Error(`the scroll reached the lesson's end with ${after.of - after.drawn} of ${after.of} applets never drawn`);
    await page.evaluate(() => scrollTo({ top: 0, behavior: "instant" }));
    await page.waitForTimeout(500);
    const top = await started(page);
    const again = await measured(context, page, (p) => scrollDown(p, pace), "lesson, second scroll");
    const end = await started(page);
    return { first: { ...first, before: before.drawn, of: before.of, appletFrames: after.frames - before.frames }, again: { ...again, appletFrames: end.frames - top.frames } };
  } finally {
    await context.close();
  }
}

/** The floor: the lesson without applets (see open's `bare`) scrolled in the same way. */
async function bareOnce(browser, url, pace) {
  const { context, page } = await open(browser, url, "lesson.html", true);
  try {
    return await measured(context, page, (p) => scrollDown(p, pace), "lesson without applets");
  } finally {
    await context.close();
  }
}

/** The standalone page at rest for `ms` milliseconds (the pointer away, nothing happening). */
async function restOnce(browser, url, ms) {
  const { context, page } = await open(browser, url, "index.html");
  try {
    return await measured(context, page, (p) => p.waitForTimeout(ms), "standalone at rest");
  } finally {
    await context.close();
  }
}

/** The medians (and, for counts of trouble, the worst) of one case's runs. */
function summarize(rs) {
  return {
    ...summarizeRuns(rs, ["busy", "script", "elapsedMs", "frames", "frameMs"], ["dropped", "loaf", "loafMax"]),
    appletFrames: rs.every((x) => x.appletFrames === undefined) ? undefined : median(rs.map((x) => x.appletFrames)),
  };
}

/** One table row. */
function row(name, x) {
  return [
    name,
    `${fmt(100 * x.busy, 1)}%`,
    `${fmt(100 * x.script, 1)}%`,
    fmt(x.elapsedMs / 1000, 1),
    String(x.frames),
    fmt(x.frameMs, 1),
    String(x.dropped),
    x.loafUnsupported ? "n/a" : `${x.loaf} (${fmt(x.loafMax, 0)})`,
    x.appletFrames === undefined ? "–" : String(x.appletFrames),
  ];
}

/**
 * Runs the lesson's two scrolls, the floor and the standalone page at rest `trials` times, in a rotated
 * order, and prints one table; `drag` (the drag benchmark's result, when it ran) adds its
 * one-segment drag's figures beside them.
 */
export async function runScrollBench(browser, url, opts = {}) {
  const smoke = !!opts.smoke;
  const pace = smoke ? 8 * PACE : PACE;
  const trials = smoke ? 1 : 3;
  const lesson = [], bare = [], rest = [];
  let restMs = smoke ? 500 : 6000; // replaced by the lesson's scroll time once one has run
  const cases = [
    async () => {
      lesson.push(await lessonOnce(browser, url, pace));
      restMs = Math.round(median(lesson.map((x) => x.first.scrollMs)));
    },
    async () => bare.push(await bareOnce(browser, url, pace)),
    async () => rest.push(await restOnce(browser, url, restMs)),
  ];
  for (let r = 0; r < trials; r++) for (let k = 0; k < cases.length; k++) await cases[(k + r) % cases.length]();
  const first = summarize(lesson.map((x) => x.first));
  const again = summarize(lesson.map((x) => x.again));
  const idle = summarize(rest);
  const floor = summarize(bare);
  const distance = median(lesson.map((x) => x.first.distance));
  const rows = [
    row(`lesson, scrolled to the end (applets start)`, first),
    row(`the same scroll again (all started)`, again),
    row(`floor: the lesson without applets`, floor),
    row(`standalone page at rest (index.html)`, idle),
  ];
  const d = opts.drag?.results?.[1];
  if (d) rows.push(["standalone, 1-segment drag (drag table)", `${fmt(100 * d.busy, 1)}%`, `${fmt(100 * d.script, 1)}%`, "", String(d.browserFrames), fmt(d.frameMs, 1), String(d.dropped), d.loafUnsupported ? "n/a" : `${d.loaf} (${fmt(d.loafMax, 0)})`, String(d.drawn)]);
  printTable(`Scrolling the lesson: ${fmt(distance, 0)} px at ${pace} px/s, 1280×800, median of ${trials} in a rotated order`, ["case", "main busy", "script", "s", "frames", "frame ms", "dropped", "LoAF (max ms)", "applet frames"], rows);
  const drew = [...new Set(lesson.map((x) => x.first.before))].join(" or ");
  console.log(`  applets: ${drew} of ${lesson[0].first.of} drawn before the scroll (started at load), all ${lesson[0].first.of} by its end`);
  console.log(`  floor: the same page with the element's module served empty and a ${PLACEHOLDER.match(/height: (\w+)/)[1]} box for each applet (${fmt(median(bare.map((x) => x.distance)), 0)} px), scrolled alike`);
  console.log(`  main busy, ratios: first scroll ÷ second ${fmt(first.busy / again.busy)}×, ÷ floor ${fmt(first.busy / floor.busy)}×, ÷ the standalone page's one-segment drag ${d ? `${fmt(first.busy / d.busy)}×` : "– (the drag benchmark did not run)"}; second scroll ÷ floor ${fmt(again.busy / floor.busy)}×`);
  console.log("  dropped: browser frames skipped (rAF gaps over 1.5 vsyncs), worst of the runs; LoAF: long animation frames (over 50 ms), worst run");
  console.log("  applet frames: frames the page's applets drew during the window, all applets together (median)");
  return { first, again, idle, distance, pace };
}
