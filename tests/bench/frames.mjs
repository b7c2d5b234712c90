/** Frame statistics of the drag benchmarks, from rAF timestamps and CDP metrics. */
import { median } from "./harness.mjs";

/** The `p` quantile (0..1) of a list of numbers (NaN for an empty list). */
export function pct(xs, p) {
  if (!xs.length) return NaN;
  const s = [...xs].sort((a, b) => a - b);
  return s[Math.min(s.length - 1, Math.floor(p * s.length))];
}

/** Gaps between successive timestamps. */
export function gapsOf(ticks) {
  return ticks.slice(1).map((t, i) => t - ticks[i]);
}

/** Frames the browser skipped: each gap between rAF ticks longer than 1.5 vsyncs counts its missing ticks. */
export function droppedFrames(gaps) {
  const vsync = median(gaps);
  return gaps.reduce((n, g) => n + (g > 1.5 * vsync ? Math.round(g / vsync) - 1 : 0), 0);
}

/** One value of a CDP Performance.getMetrics answer (NaN when absent). */
export function metric(m, name) {
  return m.metrics.find((x) => x.name === name)?.value ?? NaN;
}

/** Main-thread busy and script shares of the elapsed time between two getMetrics answers, and that time in ms. */
export function busyShare(m0, m1) {
  const elapsed = metric(m1, "Timestamp") - metric(m0, "Timestamp");
  return {
    busy: (metric(m1, "TaskDuration") - metric(m0, "TaskDuration")) / elapsed,
    script: (metric(m1, "ScriptDuration") - metric(m0, "ScriptDuration")) / elapsed,
    elapsedMs: elapsed * 1000,
  };
}

/** Prints, with BENCH_DEBUG set, a drag's long animation frames and its rAF gaps over 25 ms. */
export function debugFrames(label, w, elapsedMs) {
  if (!process.env.BENCH_DEBUG) return;
  console.log(`  [debug] ${label}: long frames at ${w.loaf.map((e) => `${e.at.toFixed(0)} ms (${e.duration.toFixed(0)}: render ${e.render.toFixed(0)}; ${e.scripts.join(", ")})`).join(", ") || "none"} of ${elapsedMs.toFixed(0)} ms`);
  const gaps = gapsOf(w.frames);
  console.log(`  [debug] ${label}: rAF gaps over 25 ms at ${gaps.map((g, i) => [g, w.frames[i] - w.frames[0]]).filter(([g]) => g > 25).map(([g, at]) => `${at.toFixed(0)} (${g.toFixed(0)})`).join(", ") || "none"}`);
}

/** The frame figures of one drag from the probe's window `w` (see probe.mjs, `__qh.stop()`). */
export function frameFigures(w) {
  const gaps = gapsOf(w.frames);
  return {
    frameMs: median(gaps),
    dropped: droppedFrames(gaps),
    cbP95: pct(w.cb, 0.95),
    cbMax: Math.max(0, ...w.cb),
    loaf: w.loaf.length,
    loafMax: Math.max(0, ...w.loaf.map((e) => e.duration)),
    loafUnsupported: w.loafUnsupported,
    moves: w.moves,
    browserFrames: w.frames.length,
  };
}
