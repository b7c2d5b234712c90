/**
 * The in-page probe installed before any page script: it times every requestAnimationFrame
 * callback, counts pointer moves and browser frames, keeps long-animation-frame entries, and
 * marks the applet's first drawn frame (`qh:first-frame`, unless the element marks it itself).
 */

/** Source of the init script (a function, serialized by Playwright's addInitScript). */
export function installProbe() {
  const q = (window.__qh = { cb: [], frames: [], moves: 0, loaf: [], counting: false });
  const raf = window.requestAnimationFrame.bind(window);
  q.raf = raf;
  window.requestAnimationFrame = (cb) =>
    raf((ts) => {
      const s = performance.now();
      try {
        cb(ts);
      } finally {
        const e = performance.now();
        if (q.counting) q.cb.push(e - s);
        if (!performance.getEntriesByName("qh:first-frame").length && !performance.getEntriesByName("qh:first-frame:probe").length) {
          const el = document.querySelector("quintic-hermite-applet");
          if (el?.scheduler?.frames > 0) performance.mark("qh:first-frame:probe", { startTime: e });
        }
      }
    });
  document.addEventListener("pointermove", () => { if (q.counting) q.moves++; }, { capture: true, passive: true });
  try {
    new PerformanceObserver((list) => {
      for (const e of list.getEntries()) {
        q.loaf.push({
          start: e.startTime,
          duration: e.duration,
          blocking: e.blockingDuration,
          // Where the frame's time went (printed with BENCH_DEBUG): rendering, and each script.
          render: e.renderStart ? e.startTime + e.duration - e.renderStart : 0,
          scripts: (e.scripts ?? []).map((x) => `${x.invoker || x.invokerType}${x.sourceFunctionName ? ` (${x.sourceFunctionName})` : ""} ${x.duration.toFixed(0)}`),
        });
      }
    }).observe({ type: "long-animation-frame", buffered: true });
  } catch {
    q.loafUnsupported = true;
  }
  /** Starts counting browser frames (rAF timestamps) and callback times. */
  q.start = () => {
    q.cb = [];
    q.frames = [];
    q.moves = 0;
    q.counting = true;
    q.t0 = performance.now();
    const tick = (ts) => {
      if (!q.counting) return;
      q.frames.push(ts);
      raf(tick);
    };
    raf(tick);
  };
  /** Stops counting; returns the window's figures. */
  q.stop = () => {
    q.counting = false;
    const t1 = performance.now();
    return { cb: q.cb, frames: q.frames, moves: q.moves, loaf: q.loaf.filter((e) => e.start + e.duration >= q.t0 && e.start <= t1).map((e) => ({ ...e, at: e.start - q.t0 })), loafUnsupported: !!q.loafUnsupported };
  };
}
