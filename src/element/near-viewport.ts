import { onPrintChange } from "./print-media";

/** How far ahead of the viewport (in viewport heights) an applet starts its work. */
export const NEAR_SCREENS = 1;

interface Waiter {
  el: Element;
  prepare: () => void;
  start: () => void;
  /** Still to be measured (in the next batch), or observed until it nears. */
  state: "queued" | "observed" | "done";
  io?: IntersectionObserver;
}

/** The applets connected in this task, measured together in one microtask (see whenNear). */
let queue: Waiter[] = [];
/** Every applet still waiting (queued or observed): printing starts them all. */
const waiting = new Set<Waiter>();
let printWatched = false;

/** A printed page shows every applet: those still waiting start when printing starts (and draw in it, see print-media.ts). */
function startAllForPrint(printing: boolean): void {
  if (!printing) return;
  for (const w of [...waiting]) {
    if (w.state === "queued") w.prepare();
    go(w);
  }
}

/**
 * Once per task: prepares every applet connected in it (DOM writes only), then reads all their
 * boxes (one layout for the page instead of one per applet: nine on the lesson), then starts
 * the near ones and observes the rest.
 */
function measure(): void {
  const batch = queue;
  queue = [];
  const live = batch.filter((w) => w.state === "queued");
  for (const w of live) w.prepare();
  const vh = globalThis.innerHeight || 800;
  const far = live.map((w) => {
    const r = w.el.getBoundingClientRect();
    return r.height > 0 && (r.top > vh * (1 + NEAR_SCREENS) || r.bottom < -vh * NEAR_SCREENS);
  });
  live.forEach((w, i) => {
    if (!far[i] || typeof IntersectionObserver === "undefined") return go(w);
    w.state = "observed";
    w.io = new IntersectionObserver((entries) => entries.some((e) => e.isIntersecting) && go(w), { rootMargin: `${NEAR_SCREENS * 100}% 0px` });
    w.io.observe(w.el);
  });
}

function go(w: Waiter): void {
  waiting.delete(w);
  if (w.state === "done") return;
  w.state = "done";
  w.io?.disconnect();
  w.start();
}

/**
 * Runs `start` when `el` is on screen or near it (within NEAR_SCREENS viewport heights, or not
 * laid out at all): in a microtask for an applet near at connect, else once it scrolls that near
 * (IntersectionObserver), so an applet far below the fold of a long lesson does no work until the
 * reader gets close. `prepare` runs first in any case, before `el` is measured: the DOM writes
 * that give a waiting applet its started height (so the page doesn't jump when it starts).
 * Returns `cancel` (stop waiting) and `now` (start at once if still waiting: a test's flush()).
 * Printing starts every applet still waiting.
 */
export function whenNear(el: Element, prepare: () => void, start: () => void): { cancel(): void; now(): void } {
  const w: Waiter = { el, prepare, start, state: "queued" };
  if (!printWatched) onPrintChange(startAllForPrint);
  printWatched = true;
  if (queue.length === 0) queueMicrotask(measure);
  queue.push(w);
  waiting.add(w);
  return {
    cancel: () => {
      waiting.delete(w);
      w.state = "done";
      w.io?.disconnect();
    },
    now: () => {
      if (w.state === "queued") w.prepare();
      go(w);
    },
  };
}
