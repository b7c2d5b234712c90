/** How far ahead of the viewport (in viewport heights) an applet starts its work. */
export const NEAR_SCREENS = 1;

/**
 * Runs `start` now when `el` is on screen or near it (within NEAR_SCREENS viewport heights, or
 * not laid out at all), else once it scrolls that near (IntersectionObserver), so an applet far
 * below the fold of a long lesson does no work until the reader gets close. Returns `cancel`
 * (stop waiting) and `now` (start at once if still waiting: a test's flush() on such an applet).
 */
export function whenNear(el: Element, start: () => void): { cancel(): void; now(): void } {
  const r = el.getBoundingClientRect();
  const vh = globalThis.innerHeight || 800;
  const far = r.height > 0 && (r.top > vh * (1 + NEAR_SCREENS) || r.bottom < -vh * NEAR_SCREENS);
  if (!far || typeof IntersectionObserver === "undefined") {
    start();
    return { cancel: () => undefined, now: () => undefined };
  }
  let waiting = true;
  const go = (): void => {
    if (!waiting) return;
    waiting = false;
    io.disconnect();
    start();
  };
  const io = new IntersectionObserver((entries) => entries.some((e) => e.isIntersecting) && go(), { rootMargin: `${NEAR_SCREENS * 100}% 0px` });
  io.observe(el);
  return {
    cancel: () => {
      waiting = false;
      io.disconnect();
    },
    now: go,
  };
}
