/**
 * The drag benchmark's peer: JSXGraph 1.13 doing the applet's stage job (jsxgraph/main.js) at
 * our stage's place, size and view, q3 dragged by the same scripted pointer as our one-segment
 * drag, measured the same way (CDP TaskDuration share, the in-page probe's frames).
 */
import { newPage } from "./browser.mjs";
import { busyShare, debugFrames, frameFigures } from "./frames.mjs";
import { moveInCircle, restAndPress } from "./pointer.mjs";
import { installProbe } from "./probe.mjs";

const ALL_PLOTS = { visible: true, quintic: [true, true, true, true, true, true], cubic: true };

/** Our default page's stage with every plot shown: the canvas's page rectangle (CSS px) and the view. */
export async function stageGeometry(browser, url) {
  const { context, page } = await newPage(browser);
  try {
    await page.goto(`${url}index.html`);
    return await page.locator("quintic-hermite-applet").first().evaluate(async (el, basis) => {
      await customElements.whenDefined("quintic-hermite-applet");
      el.setState({ ...el.getState(), basis });
      await new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)));
      const canvas = el.shadowRoot.querySelector("canvas.scene") ?? el.shadowRoot.querySelector("canvas");
      if (!canvas) throw new Error("no stage canvas in the applet's shadow root");
      const r = canvas.getBoundingClientRect();
      return { left: r.left, top: r.top, w: r.width, h: r.height, view: el.getState().view };
    }, ALL_PLOTS);
  } finally {
    await context.close();
  }
}

/** The peer page's address for `renderer` ("svg" or "canvas") and stage geometry `g`. */
function peerUrl(url, renderer, g) {
  const v = g.view;
  const q = new URLSearchParams({ renderer, left: g.left, top: g.top, w: g.w, h: g.h, view: [v.xmin, v.xmax, v.ymin, v.ymax].join(",") });
  return `${url}jsxgraph/index.html?${q}`;
}

/**
 * Drags JSXGraph's q3 round the circle for `ms` milliseconds with `renderer`; returns the same
 * figures as our drag (no "drawn": JSXGraph redraws on every move, not per frame). Throws when
 * the board isn't on that renderer or q3 didn't follow the pointer, so a broken peer can't pass
 * for a fast one.
 */
export async function jsxgraphOnce(browser, url, geometry, renderer, ms) {
  const { context, page } = await newPage(browser);
  try {
    await page.addInitScript(installProbe);
    await page.goto(peerUrl(url, renderer, geometry));
    await page.waitForFunction(() => window.__jxg, null, { timeout: 30_000 });
    const used = await page.evaluate(() => window.__jxg.renderer);
    if (used !== renderer) throw new Error(`JSXGraph drew with its ${used} renderer, not ${renderer}`);
    await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
    const before = await page.evaluate(() => window.__jxg.point(3));
    const cdp = await context.newCDPSession(page);
    await cdp.send("Performance.enable", { timeDomain: "timeTicks" });
    await restAndPress(page, before);
    await page.evaluate(() => window.__qh.start());
    const m0 = await cdp.send("Performance.getMetrics");
    const sent = await moveInCircle(page, before, ms);
    await page.mouse.up();
    const m1 = await cdp.send("Performance.getMetrics");
    const w = await page.evaluate(async () => {
      await new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)));
      return { ...window.__qh.stop(), seen: window.__jxg.seen, after: window.__jxg.point(3) };
    });
    const moved = Math.hypot(w.after.X - before.X, w.after.Y - before.Y);
    if (w.seen.drags === 0 || w.seen.travel < 20 || !(moved > 1e-6)) {
      throw new Error(`JSXGraph's q3 did not follow the drag (${renderer}): ${w.seen.drags} drag events, ${w.seen.travel.toFixed(1)} px from its start at most (the pointer's circle reaches 120 px), (${before.X}, ${before.Y}) → (${w.after.X}, ${w.after.Y})`);
    }
    const share = busyShare(m0, m1);
    debugFrames(`jsxgraph ${renderer}`, w, share.elapsedMs);
    return { ...share, ...frameFigures(w), sent };
  } finally {
    await context.close();
  }
}
