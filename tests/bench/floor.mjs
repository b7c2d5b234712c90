/**
 * The floor under any canvas applet on this machine: a bare page whose pointermove redraws a
 * stage-sized canvas (clear, a 200-point curve, six dots) in the next frame. Its main-thread
 * busy share for the same scripted moves is what the drag figures are read against.
 */
import { newPage } from "./browser.mjs";
import { busyShare, droppedFrames, gapsOf } from "./frames.mjs";
import { moveInCircle } from "./pointer.mjs";

const PAGE = `<canvas width="905" height="565" style="display:block"></canvas><script>
  const ctx = document.querySelector("canvas").getContext("2d");
  let pending = false, px = 0, py = 0;
  addEventListener("pointermove", (e) => { px = e.clientX; py = e.clientY; if (pending) return; pending = true; requestAnimationFrame(() => {
    pending = false; ctx.clearRect(0, 0, 905, 565); ctx.lineWidth = 2.5; ctx.beginPath();
    for (let i = 0; i <= 200; i++) { const t = i / 200; ctx.lineTo(100 + 700 * t, 300 + (py - 300) * Math.sin(Math.PI * t)); }
    ctx.stroke(); for (let i = 0; i < 6; i++) { ctx.beginPath(); ctx.arc(100 + 140 * i, px % 500, 7, 0, 7); ctx.fill(); }
  }); });
</script>`;

/** One `ms`-long circle of moves over the bare canvas: its busy share and dropped frames. */
export async function floorOnce(browser, ms) {
  const { context, page } = await newPage(browser);
  try {
    await page.setContent(PAGE);
    const cdp = await context.newCDPSession(page);
    await cdp.send("Performance.enable", { timeDomain: "timeTicks" });
    await page.mouse.move(400, 300);
    const m0 = await cdp.send("Performance.getMetrics");
    await page.evaluate(() => { window.__ticks = []; const tick = (ts) => { window.__ticks.push(ts); if (window.__ticks.length < 100000) requestAnimationFrame(tick); }; requestAnimationFrame(tick); });
    await moveInCircle(page, { x: 400, y: 300 }, ms);
    const m1 = await cdp.send("Performance.getMetrics");
    const ticks = await page.evaluate(() => window.__ticks.splice(0));
    return { ...busyShare(m0, m1), dropped: droppedFrames(gapsOf(ticks)) };
  } finally {
    await context.close();
  }
}
