/**
 * The start-up probe, installed before any page script: it marks `qh:drawn` when a page's first
 * frame has been drawn (the end of the requestAnimationFrame callback in which an applet's
 * drawStats().frames first counts one; a peer page calls `window.__qhDrawn()` after drawing) and
 * `qh:painted` when the browser has rendered that frame (style, layout and paint done: a task
 * posted from the frame's rAF callbacks runs after its rendering step).
 */

/** Source of the init script (a function, serialized by Playwright's addInitScript). */
export function installPaintProbe() {
  const raf = window.requestAnimationFrame.bind(window);
  const afterRendering = () => {
    const ch = new MessageChannel();
    ch.port1.onmessage = () => performance.mark("qh:painted");
    ch.port2.postMessage(0);
  };
  let drawn = false;
  const markDrawn = (inFrame) => {
    if (drawn) return;
    drawn = true;
    performance.mark("qh:drawn");
    // Inside a rAF callback this frame's rendering is still to come; from a task, the next frame's.
    if (inFrame) afterRendering();
    else raf(afterRendering);
  };
  window.__qhDrawn = () => markDrawn(false);
  window.requestAnimationFrame = (cb) =>
    raf((ts) => {
      try {
        cb(ts);
      } finally {
        if (!drawn && [...document.querySelectorAll("quintic-hermite-applet")].some((el) => el.drawStats?.().frames > 0)) markDrawn(true);
      }
    });
}
