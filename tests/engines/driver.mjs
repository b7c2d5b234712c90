// The engine-neutral driver the checks use. Every adapter (adapters/*.mjs) returns an object:
//
//   open(url)              navigate and wait for the load event
//   reload()               reload the current page and wait for its load event
//   evaluate(fn, ...args)  run fn(...args) in the page (fn: a function or its source; args and the
//                          result are JSON); a returned promise is awaited
//   mouseDrag(from, to, steps)  left button: move to `from`, press, `steps` moves to `to`, release
//   click(point)           a left click at a viewport point
//   press(key)             one key, DOM key names, optionally with modifiers: "ArrowRight", "Shift+ArrowUp"
//   screenshot(path)       a PNG of the viewport
//   newTab(url)            open another tab (or window) of the same browser profile at url, wait
//                          for its load event, and make it the current one; returns its index
//   useTab(index)          make tab `index` (0: the first) the current one
//   closeOtherTabs()       close every tab but the first, which becomes the current one
//   close()                quit the browser (and anything started for it)
//
// Points are viewport CSS pixels { x, y }; the harness rounds them, so every engine gets the
// same whole-pixel pointer positions (WebDriver's pointer actions take integers).

/** The engines, in the order the suite runs them; one browser at a time. */
export const ENGINES = ["chromium", "gecko", "webkit"];

/** The viewport every engine is given. */
export const VIEWPORT = { width: 1280, height: 800 };

/** Starts the browser for `engine` and returns its driver. */
export async function launch(engine) {
  const adapter = await import(`./adapters/${engine}.mjs`);
  return adapter.launch({ viewport: VIEWPORT });
}

/** Source of a function call expression: (fn)(...args), args as JSON. */
export function callSource(fn, args) {
  return `(${String(fn)})(...${JSON.stringify(args)})`;
}

/** "Shift+ArrowUp" → { modifiers: ["Shift"], key: "ArrowUp" }. */
export function parseKey(combo) {
  const parts = combo.split("+");
  return { modifiers: parts.slice(0, -1), key: parts[parts.length - 1] };
}

/** The `steps` whole-pixel points from `from` (excluded) to `to` (included) of a straight drag. */
export function dragPath(from, to, steps) {
  return Array.from({ length: steps }, (_, k) => ({ x: Math.round(from.x + ((to.x - from.x) * (k + 1)) / steps), y: Math.round(from.y + ((to.y - from.y) * (k + 1)) / steps) }));
}

/** A straight mouse drag by a Playwright or Puppeteer `mouse` (same move/down/up API). */
export async function mouseDragWith(mouse, from, to, steps) {
  await mouse.move(from.x, from.y);
  await mouse.down();
  for (const p of dragPath(from, to, steps)) await mouse.move(p.x, p.y);
  await mouse.up();
}
