/** Device pixels per CSS px of a canvas laid out for print (at least; a sharper screen keeps its own). */
export const PRINT_DPR = 2;

type PrintListener = (printing: boolean) => void;

/** Subscribers in subscription order (a Set: one added while others are told is told too). */
const listeners = new Set<PrintListener>();
let printing = false;
let watching = false;

/**
 * Whether the page is being laid out for print: from `beforeprint` (or the print media query
 * turning on) until `afterprint` (or the query turning off).
 */
export function isPrinting(): boolean {
  return printing;
}

function tell(next: boolean, force = false): void {
  if (next === printing && !force) return;
  printing = next;
  for (const listener of listeners) listener(next);
}

/**
 * Calls `listener` (synchronously, in subscription order) whenever printing starts or ends, and
 * again when the print layout arrives; returns the unsubscribe function. Chromium fires
 * `beforeprint` while the layout is still the screen's, then turns `matchMedia("print")` on with
 * the print layout in place (and paints the page for print after that listener returns, so what is
 * drawn there is printed); Gecko prints a copy taken after `beforeprint`. Listeners redraw
 * synchronously in both: no animation frame runs while a page prints.
 */
export function onPrintChange(listener: PrintListener): () => void {
  watch();
  listeners.add(listener);
  return () => listeners.delete(listener);
}

function watch(): void {
  if (watching || typeof globalThis.addEventListener !== "function") return;
  watching = true;
  const query = globalThis.matchMedia?.("print");
  globalThis.addEventListener("beforeprint", () => tell(true));
  globalThis.addEventListener("afterprint", () => tell(!!query?.matches));
  // Told even when beforeprint already said so: this is when the print layout is in place.
  query?.addEventListener("change", (ev) => tell(ev.matches, ev.matches));
}
