/**
 * A screen coordinate (CSS px) kept finite and within what browsers lay out (±1e5), for the
 * transforms and sizes of the buttons laid over the canvas; a non-finite one goes to −1000
 * (off the canvas).
 */
export function clampPx(v: number): number {
  if (!Number.isFinite(v)) return -1000;
  return Math.max(-1e5, Math.min(1e5, v));
}

/** A CSS transform that moves a button to (x, y) CSS px (clamped, see clampPx), to 0.1 px. */
export function translatePx(x: number, y: number): string {
  return `translate(${clampPx(x).toFixed(1)}px, ${clampPx(y).toFixed(1)}px)`;
}
