/**
 * Drawing: a scripted drag of one handle with every plot shown, in headless Chromium at
 * 1280×800, for one segment and for a 200-segment chain. Main-thread busy time comes from the
 * browser's own metrics (CDP Performance.getMetrics TaskDuration/ScriptDuration deltas over the
 * drag, divided by elapsed time) and the Long Animation Frames API; frames drawn are the
 * element's own counter (`flush()`), compared with pointer moves and browser frames.
 */
import { newPage } from "./browser.mjs";
import { fmt, median, printTable, verdict } from "./harness.mjs";
import { installProbe } from "./probe.mjs";

const ALL_PLOTS = { visible: true, quintic: [true, true, true, true, true, true], cubic: true };

/** A 201-knot piecewise state (200 segments) with every plot shown. */
export function chainState(segments = 200) {
  const knots = Array.from({ length: segments + 1 }, (_, i) => ({
    t: i,
    p: [i * 0.5, 3 * Math.sin(i * 0.3)],
    v: [0.5, 0.9 * Math.cos(i * 0.3)],
    a: [0, -0.27 * Math.sin(i * 0.3)],
  }));
  return { version: 1, mode: "piecewise", knots, basis: ALL_PLOTS, motion: true };
}

/** Per-frame percentiles of a list of numbers. */
function pct(xs, p) {
  if (!xs.length) return NaN;
  const s = [...xs].sort((a, b) => a - b);
  return s[Math.min(s.length - 1, Math.floor(p * s.length))];
}

/** Frames the browser skipped: each gap between rAF ticks longer than 1.5 vsyncs counts its missing ticks. */
function droppedFrames(gaps) {
  const vsync = median(gaps);
  return gaps.reduce((n, g) => n + (g > 1.5 * vsync ? Math.round(g / vsync) - 1 : 0), 0);
}

const metric = (m, name) => m.metrics.find((x) => x.name === name)?.value ?? NaN;

/**
 * Moves the mouse for `ms` milliseconds round a 60 px circle (one turn a second) that starts at
 * `start`, as fast as the page takes the moves; returns how many were sent.
 */
async function moveInCircle(page, start, ms) {
  const t0 = Date.now();
  let sent = 0;
  for (let dt = 0; dt < ms; dt = Date.now() - t0) {
    const a = (2 * Math.PI * dt) / 1000;
    await page.mouse.move(start.x + 60 * Math.sin(a), start.y - 60 + 60 * Math.cos(a));
    sent++;
  }
  return sent;
}

/**
 * Drags handle `key` around a circle for `ms` milliseconds; returns the measured figures. With
 * `warm` (ms), a first drag of that length and a pause come before, in the same page: the
 * measured drag is then not the page's first (whose code the JIT compiles as it runs).
 */
async function dragOnce(browser, url, state, key, ms, warm = 0) {
  const { context, page } = await newPage(browser);
  try {
    await page.addInitScript(installProbe);
    await page.goto(`${url}index.html`);
    const applet = page.locator("quintic-hermite-applet").first();
    await applet.evaluate(async (el, s) => {
      await customElements.whenDefined("quintic-hermite-applet");
      if (s) el.setState(s);
      else el.setState({ ...el.getState(), basis: { visible: true, quintic: [true, true, true, true, true, true], cubic: true } });
      await new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)));
    }, state);
    const c = await applet.evaluate((el, k) => {
      const b = el.shadowRoot.querySelector(`[data-handle="${k}"]`).getBoundingClientRect();
      return { x: b.x + b.width / 2, y: b.y + b.height / 2 };
    }, key);
    if (warm > 0) {
      await page.mouse.move(c.x, c.y);
      await page.waitForTimeout(300);
      await page.mouse.down();
      await moveInCircle(page, c, warm);
      await page.mouse.move(c.x, c.y); // back where the measured press will be
      await page.mouse.up();
      await page.mouse.move(c.x + 150, c.y + 150);
      await page.waitForTimeout(800);
    }
    const cdp = await context.newCDPSession(page);
    await cdp.send("Performance.enable", { timeDomain: "timeTicks" });
    // Point at the handle and rest there, as a mouse user does before pressing (a long chain
    // builds its still layer in that pause; on touch, without hover, the press builds it).
    await page.mouse.move(c.x, c.y);
    await page.waitForTimeout(300);
    await page.mouse.down();
    const frames0 = await applet.evaluate((el) => { window.__qh.start(); return el.flush(); });
    const m0 = await cdp.send("Performance.getMetrics");
    const sent = await moveInCircle(page, c, ms);
    await page.mouse.up();
    const m1 = await cdp.send("Performance.getMetrics");
    const w = await applet.evaluate(async (el) => {
      await new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)));
      const win = window.__qh.stop();
      const afterDrag = el.flush();
      await new Promise((r) => setTimeout(r, 500));
      return { ...win, afterDrag, afterIdle: el.flush() };
    });
    const elapsed = metric(m1, "Timestamp") - metric(m0, "Timestamp");
    if (process.env.BENCH_DEBUG) console.log(`  [debug] ${key}: long frames at ${w.loaf.map((e) => `${e.at.toFixed(0)} ms (${e.duration.toFixed(0)}: render ${e.render.toFixed(0)}; ${e.scripts.join(", ")})`).join(", ") || "none"} of ${(elapsed * 1000).toFixed(0)} ms`);
    const gaps = w.frames.slice(1).map((t, i) => t - w.frames[i]);
    if (process.env.BENCH_DEBUG) console.log(`  [debug] ${key}: rAF gaps over 25 ms at ${gaps.map((g, i) => [g, w.frames[i] - w.frames[0]]).filter(([g]) => g > 25).map(([g, at]) => `${at.toFixed(0)} (${g.toFixed(0)})`).join(", ") || "none"}`);
    return {
      busy: (metric(m1, "TaskDuration") - metric(m0, "TaskDuration")) / elapsed,
      script: (metric(m1, "ScriptDuration") - metric(m0, "ScriptDuration")) / elapsed,
      elapsedMs: elapsed * 1000,
      frameMs: median(gaps),
      dropped: droppedFrames(gaps),
      cbP95: pct(w.cb, 0.95),
      cbMax: Math.max(0, ...w.cb),
      loaf: w.loaf.length,
      loafMax: Math.max(0, ...w.loaf.map((e) => e.duration)),
      loafUnsupported: w.loafUnsupported,
      sent,
      moves: w.moves,
      browserFrames: w.frames.length,
      drawn: w.afterDrag - frames0,
      idleDrawn: w.afterIdle - w.afterDrag,
    };
  } finally {
    await context.close();
  }
}

/**
 * The floor under any canvas applet on this machine: a bare page whose pointermove redraws a
 * stage-sized canvas (clear, a 200-point curve, six dots) in the next frame. Main-thread busy
 * for the same scripted moves — the drag figures are read against it.
 */
async function floorOnce(browser, ms) {
  const { context, page } = await newPage(browser);
  try {
    await page.setContent(`<canvas width="905" height="565" style="display:block"></canvas><script>
      const ctx = document.querySelector("canvas").getContext("2d");
      let pending = false, px = 0, py = 0;
      addEventListener("pointermove", (e) => { px = e.clientX; py = e.clientY; if (pending) return; pending = true; requestAnimationFrame(() => {
        pending = false; ctx.clearRect(0, 0, 905, 565); ctx.lineWidth = 2.5; ctx.beginPath();
        for (let i = 0; i <= 200; i++) { const t = i / 200; ctx.lineTo(100 + 700 * t, 300 + (py - 300) * Math.sin(Math.PI * t)); }
        ctx.stroke(); for (let i = 0; i < 6; i++) { ctx.beginPath(); ctx.arc(100 + 140 * i, px % 500, 7, 0, 7); ctx.fill(); }
      }); });
    </script>`);
    const cdp = await context.newCDPSession(page);
    await cdp.send("Performance.enable", { timeDomain: "timeTicks" });
    await page.mouse.move(400, 300);
    const m0 = await cdp.send("Performance.getMetrics");
    await page.evaluate(() => { window.__ticks = []; const tick = (ts) => { window.__ticks.push(ts); if (window.__ticks.length < 100000) requestAnimationFrame(tick); }; requestAnimationFrame(tick); });
    await moveInCircle(page, { x: 400, y: 300 }, ms);
    const m1 = await cdp.send("Performance.getMetrics");
    const ticks = await page.evaluate(() => window.__ticks.splice(0));
    const gaps = ticks.slice(1).map((t, i) => t - ticks[i]);
    return { busy: (metric(m1, "TaskDuration") - metric(m0, "TaskDuration")) / (metric(m1, "Timestamp") - metric(m0, "Timestamp")), dropped: droppedFrames(gaps) };
  } finally {
    await context.close();
  }
}

/** Runs both drag scenarios `trials` times each (interleaved) and prints one table. */
export async function runDragBench(browser, url, opts = {}) {
  const smoke = !!opts.smoke;
  const ms = smoke ? 300 : 2000;
  const trials = smoke ? 1 : 3;
  const cases = [
    { name: "1 segment (q3)", state: null, key: "p1" },
    { name: "200-segment chain (p100)", state: chainState(200), key: "p100" },
    { name: "the same, not the first drag", state: chainState(200), key: "p100", warm: smoke ? 100 : 1000 },
  ];
  const runs = cases.map(() => []);
  const floors = [];
  for (let r = 0; r < trials; r++) {
    floors.push(await floorOnce(browser, ms));
    for (let k = 0; k < cases.length; k++) {
      const i = (k + r) % cases.length;
      runs[i].push(await dragOnce(browser, url, cases[i].state, cases[i].key, ms, cases[i].warm));
    }
  }
  const floor = median(floors.map((f) => f.busy));
  const floorDropped = Math.max(...floors.map((f) => f.dropped));
  const results = cases.map((c, i) => {
    const rs = runs[i];
    const pick = (f) => median(rs.map(f));
    return {
      name: c.name,
      busy: pick((x) => x.busy),
      script: pick((x) => x.script),
      frameMs: pick((x) => x.frameMs),
      dropped: Math.max(...rs.map((x) => x.dropped)),
      cbP95: pick((x) => x.cbP95),
      cbMax: Math.max(...rs.map((x) => x.cbMax)),
      loaf: Math.max(...rs.map((x) => x.loaf)),
      loafMax: Math.max(...rs.map((x) => x.loafMax)),
      loafUnsupported: rs.some((x) => x.loafUnsupported),
      moves: pick((x) => x.moves),
      browserFrames: pick((x) => x.browserFrames),
      drawn: pick((x) => x.drawn),
      idleDrawn: Math.max(...rs.map((x) => x.idleDrawn)),
    };
  });
  printTable(`Drawing: ${ms / 1000} s drag, every plot shown, 1280×800, median of ${trials}`, [
    "case", "main busy", "× floor", "script", "frame ms", "rAF cb p95/max ms", "LoAF (max ms)", "moves", "frames", "dropped", "drawn", "idle +", "status",
  ], results.map((x) => [
    x.name,
    `${fmt(100 * x.busy, 1)}%`,
    `${fmt(x.busy / floor, 2)}×`,
    `${fmt(100 * x.script, 1)}%`,
    fmt(x.frameMs, 1),
    `${fmt(x.cbP95, 1)}/${fmt(x.cbMax, 1)}`,
    x.loafUnsupported ? "n/a" : `${x.loaf} (${fmt(x.loafMax, 0)})`,
    String(x.moves),
    String(x.browserFrames),
    String(x.dropped),
    String(x.drawn),
    String(x.idleDrawn),
    verdict(x.busy < 0.25 && x.loaf === 0 && x.idleDrawn === 0 && x.drawn <= x.browserFrames + 2),
  ]));
  console.log("  target: main busy < 25% of elapsed, no long animation frames, drawn ≤ frames, idle + = 0");
  console.log(`  floor: a bare stage-sized canvas redrawn per move is ${fmt(100 * floor, 1)}% busy here (× floor = main busy / that) and drops up to ${floorDropped} frames`);
  console.log("  dropped: browser frames skipped during the drag (rAF gaps over 1.5 vsyncs), worst of the runs");
  return { results, floor, floorDropped };
}
