/**
 * Start-up on a phone (issue 30): each page loaded under the phone profile (phone.mjs: Fast 3G,
 * 4× CPU slowdown, 390×844) in a fresh context, in a rotated order each round, gzipped from the
 * bench's server; its first frame timed from navigation by the paint probe (paint-probe.mjs).
 * The pages: a bare canvas drawing the default curve, JSXGraph 1.13 doing the same job (six
 * draggable points, the curve, the arrows, axes and grid), one applet alone on a page, the
 * standalone page (index.html), the lesson (its first applet's frame), and the standalone page
 * and the lesson with every script blocked (their own first paint, to see whether the script
 * delays it). The stage's place, size and view come from the applet at the same viewport.
 */
import { fmt, median, printTable, verdict } from "./harness.mjs";
import { installPaintProbe } from "./paint-probe.mjs";
import { newPhonePage, PHONE_LABEL, PHONE_VIEWPORT } from "./phone.mjs";

/** Targets of issue 30: the applet's first frame ÷ the bare page's, and ÷ JSXGraph's. */
export const TARGET = { bare: 2, jsxgraph: 0.4, blockedFcp: 1.1 };

/** The applet alone at the phone viewport, unthrottled: its stage canvas's place and size (CSS px) and view. */
async function stageGeometry(browser, url) {
  const { width, height, deviceScaleFactor } = PHONE_VIEWPORT;
  const context = await browser.newContext({ viewport: { width, height }, deviceScaleFactor, hasTouch: true });
  try {
    const page = await context.newPage();
    await page.goto(`${url}applet-only/index.html`);
    return await page.locator("quintic-hermite-applet").evaluate(async (el) => {
      await customElements.whenDefined("quintic-hermite-applet");
      await new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)));
      const canvas = el.shadowRoot.querySelector("canvas.scene") ?? el.shadowRoot.querySelector("canvas");
      if (!canvas) throw new Error("no stage canvas in the applet's shadow root");
      const r = canvas.getBoundingClientRect();
      const v = el.getState().view;
      return { left: r.left, top: r.top, w: r.width, h: r.height, view: [v.xmin, v.xmax, v.ymin, v.ymax].join(",") };
    });
  } finally {
    await context.close();
  }
}

/**
 * The pages of one round, in the first round's order, at stage geometry `g`: `applet` rows are
 * held to the targets; `blocked` pages load with every script blocked, timed to FCP.
 */
function pages(g) {
  const q = new URLSearchParams({ left: g.left, top: g.top, w: g.w, h: g.h, view: g.view });
  return [
    { key: "bare", label: "bare canvas, the same curve", path: `bare-curve/index.html?${q}` },
    { key: "jsxgraph", label: "JSXGraph 1.13.3 (SVG), the same job", path: `jsxgraph/index.html?${q}` },
    { key: "alone", label: "one applet alone on a page", path: "applet-only/index.html", applet: true },
    { key: "app", label: "standalone page (index.html)", path: "index.html", applet: true },
    { key: "lesson", label: "lesson (lesson.html), first applet", path: "lesson.html" },
    { key: "appBlocked", label: "standalone page, scripts blocked", path: "index.html", blocked: true },
    { key: "lessonBlocked", label: "lesson, scripts blocked", path: "lesson.html", blocked: true },
  ];
}

/**
 * Loads `p` under the phone profile; resolves to its FCP and, unless its scripts are blocked,
 * when its first frame was drawn and rendered (ms from navigation). Throws when it never draws.
 */
async function load(browser, url, p) {
  const { context, page, cdp } = await newPhonePage(browser);
  try {
    // Blocked in the browser's network stack: page.route would send every request through
    // Playwright's interception, which delays the page it measures.
    if (p.blocked) await cdp.send("Network.setBlockedURLs", { urls: ["*.js"] });
    await page.addInitScript(installPaintProbe);
    await page.goto(url + p.path, { waitUntil: "load", timeout: 60_000 });
    return await page.evaluate((blocked) => {
      const seen = (type, name) =>
        new Promise((resolve) => {
          const find = (list) => list.find((e) => e.name === name);
          const now = find(performance.getEntriesByType(type));
          if (now) return resolve(now.startTime);
          const o = new PerformanceObserver((l) => { const e = find(l.getEntries()); if (e) { o.disconnect(); resolve(e.startTime); } });
          o.observe({ type, buffered: true });
        });
      const timeout = new Promise((_, reject) => setTimeout(() => reject(new Error(`no ${blocked ? "first paint" : "first frame"} within 60 s`)), 60_000));
      const all = Promise.all([seen("paint", "first-contentful-paint"), blocked ? null : seen("mark", "qh:drawn"), blocked ? null : seen("mark", "qh:painted")]);
      return Promise.race([all, timeout]).then(([fcp, drawn, frame]) => ({ fcp, drawn, frame }));
    }, !!p.blocked);
  } finally {
    await context.close();
  }
}

/** Median and range of a list, as "median (min–max)". */
function spread(xs, digits = 2) {
  return `${fmt(median(xs), digits)} (${fmt(Math.min(...xs), digits)}–${fmt(Math.max(...xs), digits)})`;
}

/**
 * Runs `rounds` rounds (default 5, smoke 1) of every page in a rotated order; prints the median
 * times, the applet rows' per-round ratios to the bare page and to JSXGraph against issue 30's
 * targets, and the standalone page's and the lesson's FCP ÷ their FCP with scripts blocked.
 * Returns the medians and ratios.
 */
export async function runPhoneStartupBench(browser, url, opts = {}) {
  const rounds = opts.rounds ?? (opts.smoke ? 1 : 5);
  const g = await stageGeometry(browser, url);
  const list = pages(g);
  const got = Object.fromEntries(list.map((p) => [p.key, []]));
  for (let r = 0; r < rounds; r++) {
    for (let k = 0; k < list.length; k++) {
      const p = list[(k + r) % list.length];
      got[p.key].push(await load(browser, url, p));
    }
  }
  const per = (key, over, f = "frame") => got[key].map((x, i) => x[f] / got[over][i][f]);
  const m = (key, f) => fmt(median(got[key].map((x) => x[f])), 0);
  const rows = list.map((p) => {
    const framed = !p.blocked;
    const xBare = framed ? median(per(p.key, "bare")) : NaN;
    const xJsx = framed ? median(per(p.key, "jsxgraph")) : NaN;
    const target = p.applet ? `≤ ${TARGET.bare}× bare, ≤ ${TARGET.jsxgraph}× JSXGraph` : "";
    const status = p.applet ? `${verdict(xBare <= TARGET.bare)}, ${verdict(xJsx <= TARGET.jsxgraph)}` : "";
    return [p.label, m(p.key, "fcp"), framed ? m(p.key, "drawn") : "", framed ? m(p.key, "frame") : "", framed ? fmt(xBare) : "", framed ? fmt(xJsx) : "", target, status];
  });
  printTable(`Start-up on a phone: ${PHONE_LABEL}; median of ${rounds} round${rounds > 1 ? "s" : ""} in a rotated order, fresh contexts, ms from navigation`, ["page", "FCP", "drawn", "first frame", "× bare", "× JSXGraph", "target", "status"], rows);
  console.log(`  stage: ${fmt(g.w, 0)}×${fmt(g.h, 0)} CSS px at (${fmt(g.left, 0)}, ${fmt(g.top, 0)}), the applet's own at this viewport; the bare and JSXGraph pages draw there`);
  console.log("  drawn: the first frame's drawing done (its rAF callback; the peers' drawing code); first frame: that frame rendered (style, layout, paint)");
  console.log(`  ratios: per round, then the median; applet ÷ bare per round ${spread(per("alone", "bare"))}× alone, ${spread(per("app", "bare"))}× standalone`);
  const fcpBlocked = {};
  for (const [key, blocked, name] of [["app", "appBlocked", "standalone page"], ["lesson", "lessonBlocked", "lesson"]]) {
    const ratios = per(key, blocked, "fcp");
    const late = median(got[key].map((x, i) => x.fcp - got[blocked][i].fcp));
    fcpBlocked[key] = median(ratios);
    console.log(`  first paint, ${name}: FCP ÷ its FCP with scripts blocked ${spread(ratios)}× (${fmt(Math.abs(late), 0)} ms ${late >= 0 ? "later" : "earlier"}, median); unaffected (≤ ${TARGET.blockedFcp}×): ${verdict(fcpBlocked[key] <= TARGET.blockedFcp)}`);
  }
  const med = (key) => median(got[key].map((x) => x.frame));
  return {
    rounds,
    frame: { bare: med("bare"), jsxgraph: med("jsxgraph"), alone: med("alone"), app: med("app"), lesson: med("lesson") },
    ratio: { aloneBare: median(per("alone", "bare")), aloneJsx: median(per("alone", "jsxgraph")), appBare: median(per("app", "bare")), appJsx: median(per("app", "jsxgraph")) },
    fcpBlocked,
  };
}
