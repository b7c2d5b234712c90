/** Screen coordinates handed to a canvas are kept within ±MAX_PX CSS px (huge values misrender). */
export const MAX_PX = 1e6;

/**
 * `v` clamped to ±(MAX_PX − margin); non-finite values become 0 (callers skip non-finite points
 * first). Pass a margin when shapes are drawn around the point, so they stay within ±MAX_PX too.
 */
export function clampPx(v: number, margin = 0): number {
  if (!Number.isFinite(v)) return 0;
  const m = MAX_PX - margin;
  return v > m ? m : v < -m ? -m : v;
}

/** Margin for the centre of a shape (handle, cursor, arrowhead, tick) drawn around a point. */
export const SHAPE_MARGIN = 1000;

/** True when both coordinates are finite numbers. */
export function isFinitePoint(x: number, y: number): boolean {
  return Number.isFinite(x) && Number.isFinite(y);
}
