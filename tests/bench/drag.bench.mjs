/**
 * Drawing: a scripted drag of one handle with every plot shown, in headless Chromium at
 * 1280×800, for one segment and for a 200-segment chain, beside the bare-canvas floor and
 * JSXGraph doing the one segment's stage job (both its renderers), all interleaved in one run.
 * Main-thread busy time comes from the browser's own metrics (CDP Performance.getMetrics
 * TaskDuration/ScriptDuration deltas over the drag, divided by elapsed time) and the Long
 * Animation Frames API; frames drawn are the element's own counter (`flush()`), compared with
 * pointer moves and browser frames.
 */
import { readFileSync } from "node:fs";
import { join } from "node:path";
import { newPage } from "./browser.mjs";
import { ROOT } from "./build.mjs";
import { floorOnce } from "./floor.mjs";
import { busyShare, debugFrames, frameFigures } from "./frames.mjs";
import { aboveFloorRatio, fmt, median, printTable, summarizeRuns, verdict } from "./harness.mjs";
import { jsxgraphOnce, stageGeometry } from "./jsxgraph-drag.mjs";
import { moveInCircle, restAndPress } from "./pointer.mjs";
import { installProbe } from "./probe.mjs";

const ALL_PLOTS = { visible: true, quintic: [true, true, true, true, true, true], cubic: true };

/** The goal for our one-segment drag's share above the floor, as a ratio to JSXGraph's. */
export const JSXGRAPH_GOAL = 0.5;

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

/**
 * What a one-segment row shows beside every plot (issue 28): the c′, c″ arrows at the cursor, or
 * exercise 5's landscape open and in view (a drag of q3 changes it: coarse maps off the frame).
 */
const EXTRAS = {
  arrows: async (el) => el.setState({ ...el.getState(), arrows: true }),
  landscape: async (el) => {
    el.shadowRoot.querySelector('details.fold[data-name="Exercises"]').open = true;
    el.flush();
    const map = el.shadowRoot.querySelector("details.landscape");
    for (let i = 0; i < 200 && !/^Bottom of the bowl/.test(el.shadowRoot.querySelector(".map-readout")?.textContent ?? ""); i++) {
      if (map && !map.open) map.open = true;
      await new Promise((r) => setTimeout(r, 50));
    }
    map.scrollIntoView({ block: "center" });
  },
};

/**
 * Drags handle `key` around a circle for `ms` milliseconds; returns the measured figures. With
 * `warm` (ms), a first drag of that length and a pause come before, in the same page: the
 * measured drag is then not the page's first (whose code the JIT compiles as it runs). `extra`
 * names an EXTRAS setup.
 */
async function dragOnce(browser, url, state, key, ms, warm = 0, extra = null) {
  const { context, page } = await newPage(browser);
  try {
    await page.addInitScript(installProbe);
    await page.goto(`${url}index.html`);
    const applet = page.locator("quintic-hermite-applet").first();
    await applet.evaluate(async (el, [s, basis]) => {
      await customElements.whenDefined("quintic-hermite-applet");
      el.setState(s ?? { ...el.getState(), basis });
      await new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)));
    }, [state, ALL_PLOTS]);
    if (extra) {
      await applet.evaluate(EXTRAS[extra]);
      await page.waitForTimeout(300);
    }
    const c = await applet.evaluate((el, k) => {
      const b = el.shadowRoot.querySelector(`[data-handle="${k}"]`).getBoundingClientRect();
      return { x: b.x + b.width / 2, y: b.y + b.height / 2 };
    }, key);
    if (warm > 0) {
      await restAndPress(page, c);
      await moveInCircle(page, c, warm);
      await page.mouse.move(c.x, c.y); // back where the measured press will be
      await page.mouse.up();
      await page.mouse.move(c.x + 150, c.y + 150);
      await page.waitForTimeout(800);
    }
    const cdp = await context.newCDPSession(page);
    await cdp.send("Performance.enable", { timeDomain: "timeTicks" });
    await restAndPress(page, c);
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
    const share = busyShare(m0, m1);
    debugFrames(key, w, share.elapsedMs);
    return { ...share, ...frameFigures(w), sent, drawn: w.afterDrag - frames0, idleDrawn: w.afterIdle - w.afterDrag };
  } finally {
    await context.close();
  }
}

/**
 * Issue 28's question, per trial (each against its own trial's floor): the arrows' and the map's
 * drags above the floor ÷ the plain one-segment drag's, and, with `--baseline`, ÷ the baseline
 * build's (the drag figures of an earlier build, measured in this run).
 */
function printExtrasAgainst(cases, runs, floorRuns) {
  const at = (name) => cases.findIndex((c) => c.name.startsWith(name));
  const one = at("1 segment (q3)"), base = at("1 segment (q3), baseline build");
  const ratio = (i, j) => {
    const perTrial = runs[i].map((x, t) => aboveFloorRatio(x.busy, runs[j][t].busy, floorRuns[t].busy));
    return `${fmt(median(perTrial), 2)}× (${fmt(Math.min(...perTrial), 2)}–${fmt(Math.max(...perTrial), 2)}×)`;
  };
  const extras = [["the arrows", at("the same, c′ c″ arrows on")], ["the map in view", at("the same, exercise 5's map in view")]];
  console.log("  above the floor, per trial, median (range):");
  console.log(`    ÷ the plain one-segment drag: ${extras.map(([n, i]) => `${n} ${ratio(i, one)}`).join("; ")}`);
  if (base >= 0) console.log(`    ÷ the baseline build's one-segment drag: ${[["this build's plain drag", one], ...extras].map(([n, i]) => `${n} ${ratio(i, base)}`).join("; ")}`);
}

/** The medians (and, for counts of trouble, the worst) of one case's runs. */
function summarize(rs) {
  return summarizeRuns(
    rs,
    ["busy", "script", "frameMs", "cbP95", "moves", "browserFrames", "drawn"],
    ["dropped", "cbMax", "loaf", "loafMax", "idleDrawn"],
  );
}

/** One table row: `kind` is "ours", "floor" or "peer" (the last two show only what they measure). */
function row(name, kind, x, floor) {
  const ours = kind === "ours";
  const dash = "–";
  return [
    name,
    `${fmt(100 * x.busy, 1)}%`,
    kind === "floor" ? dash : `${fmt(100 * (x.busy - floor), 1)}`,
    `${fmt(x.busy / floor, 2)}×`,
    `${fmt(100 * x.script, 1)}%`,
    kind === "floor" ? dash : fmt(x.frameMs, 1),
    ours ? `${fmt(x.cbP95, 1)}/${fmt(x.cbMax, 1)}` : dash,
    kind === "floor" ? dash : x.loafUnsupported ? "n/a" : `${x.loaf} (${fmt(x.loafMax, 0)})`,
    kind === "floor" ? dash : String(x.moves),
    kind === "floor" ? dash : String(x.browserFrames),
    String(x.dropped),
    ours ? String(x.drawn) : dash,
    ours ? String(x.idleDrawn) : dash,
    ours ? verdict(x.busy < 0.25 && x.loaf === 0 && x.idleDrawn === 0 && x.drawn <= x.browserFrames + 2) : "",
  ];
}

/** JSXGraph's installed version (package.json), for the table. */
function jsxgraphVersion() {
  return JSON.parse(readFileSync(join(ROOT, "node_modules/jsxgraph/package.json"), "utf8")).version;
}

/**
 * Runs the floor, our three drags and JSXGraph's two `trials` times each, interleaved in a
 * rotated order, and prints one table and the ratio to JSXGraph.
 */
export async function runDragBench(browser, url, opts = {}) {
  const smoke = !!opts.smoke;
  const ms = smoke ? 300 : 2000;
  const trials = smoke ? 1 : 5;
  const geometry = await stageGeometry(browser, url);
  const jxg = `JSXGraph ${jsxgraphVersion()}`;
  const cases = [
    { name: "bare-canvas floor", kind: "floor", run: () => floorOnce(browser, ms) },
    { name: "1 segment (q3)", kind: "ours", run: () => dragOnce(browser, url, null, "p1", ms) },
    { name: "the same, c′ c″ arrows on", kind: "ours", run: () => dragOnce(browser, url, null, "p1", ms, 0, "arrows") },
    { name: "the same, exercise 5's map in view", kind: "ours", run: () => dragOnce(browser, url, null, "p1", ms, 0, "landscape") },
    ...(opts.baseline ? [{ name: "1 segment (q3), baseline build", kind: "ours", run: () => dragOnce(browser, opts.baseline, null, "p1", ms) }] : []),
    { name: "200-segment chain (p100)", kind: "ours", run: () => dragOnce(browser, url, chainState(200), "p100", ms) },
    { name: "the same, not the first drag", kind: "ours", run: () => dragOnce(browser, url, chainState(200), "p100", ms, smoke ? 100 : 1000) },
    { name: `${jxg}, SVG (its default)`, kind: "peer", run: () => jsxgraphOnce(browser, url, geometry, "svg", ms) },
    { name: `${jxg}, canvas`, kind: "peer", run: () => jsxgraphOnce(browser, url, geometry, "canvas", ms) },
  ];
  const runs = cases.map(() => []);
  for (let r = 0; r < trials; r++) {
    for (let k = 0; k < cases.length; k++) {
      const i = (k + r) % cases.length;
      runs[i].push(await cases[i].run());
    }
  }
  const [floorRuns, oneRuns] = runs;
  const results = runs.map(summarize);
  const floor = results[0].busy;
  printTable(`Drawing: ${ms / 1000} s drag, every plot shown, 1280×800, median of ${trials} interleaved`, [
    "case", "main busy", "above floor", "× floor", "script", "frame ms", "rAF cb p95/max ms", "LoAF (max ms)", "moves", "frames", "dropped", "drawn", "idle +", "status",
  ], cases.map((c, i) => row(c.name, c.kind, results[i], floor)));
  console.log("  target: main busy < 25% of elapsed, no long animation frames, drawn ≤ frames, idle + = 0");
  console.log(`  floor: a bare stage-sized canvas redrawn per move; "above floor" is main busy minus its ${fmt(100 * floor, 1)}%, in points`);
  console.log("  dropped: browser frames skipped during the drag (rAF gaps over 1.5 vsyncs), worst of the runs");
  console.log(`  ${jxg}: q3 dragged on the same stage (${fmt(geometry.w, 0)}×${fmt(geometry.h, 0)} px, same view): six points, the curve, four arrows, axes and grid; no side panels`);
  const ratios = {};
  const peer = (renderer) => cases.findIndex((c) => c.kind === "peer" && c.name.includes(renderer === "svg" ? "SVG" : "canvas"));
  for (const [renderer, i] of [["svg", peer("svg")], ["canvas", peer("canvas")]]) {
    const perTrial = oneRuns.map((x, t) => aboveFloorRatio(x.busy, runs[i][t].busy, floorRuns[t].busy));
    ratios[renderer] = { ratio: aboveFloorRatio(results[1].busy, results[i].busy, floor), perTrial: median(perTrial), min: Math.min(...perTrial), max: Math.max(...perTrial) };
  }
  const say = (r) => `${fmt(r.ratio, 2)}× (per trial: median ${fmt(r.perTrial, 2)}×, ${fmt(r.min, 2)}–${fmt(r.max, 2)}×), ${verdict(r.ratio <= JSXGRAPH_GOAL)}`;
  console.log(`  ratio: our one-segment drag's main-thread share above the floor ÷ ${jxg}'s (from the medians above), goal ≤ ${JSXGRAPH_GOAL}×:`);
  console.log(`    vs SVG (its default renderer): ${say(ratios.svg)}; vs its canvas renderer: ${say(ratios.canvas)}`);
  printExtrasAgainst(cases, runs, floorRuns);
  return { results, floor, ratios };
}
