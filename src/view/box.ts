/** An axis-aligned box in CSS px (x0 ≤ x1, y0 ≤ y1). */
export interface Box {
  x0: number;
  y0: number;
  x1: number;
  y1: number;
}

/** The bounding box of an x,y-interleaved point list (non-finite points skipped), or null when none is finite. */
export function boxOfPoints(pts: ArrayLike<number>): Box | null {
  let x0 = Infinity, y0 = Infinity, x1 = -Infinity, y1 = -Infinity;
  for (let i = 0; i + 1 < pts.length; i += 2) {
    const x = pts[i], y = pts[i + 1];
    if (!Number.isFinite(x) || !Number.isFinite(y)) continue;
    if (x < x0) x0 = x;
    if (x > x1) x1 = x;
    if (y < y0) y0 = y;
    if (y > y1) y1 = y;
  }
  return x0 <= x1 ? { x0, y0, x1, y1 } : null;
}

/** The box `b` grown by `m` px on every side (null stays null). */
export function outset(b: Box | null, m: number): Box | null {
  return b && { x0: b.x0 - m, y0: b.y0 - m, x1: b.x1 + m, y1: b.y1 + m };
}

/** The smallest box holding both (either may be null). */
export function union(a: Box | null, b: Box | null): Box | null {
  if (!a) return b;
  if (!b) return a;
  return { x0: Math.min(a.x0, b.x0), y0: Math.min(a.y0, b.y0), x1: Math.max(a.x1, b.x1), y1: Math.max(a.y1, b.y1) };
}

/** Whether the two boxes share any point (touching counts); false when either is null. */
export function intersects(a: Box | null, b: Box | null): boolean {
  return !!a && !!b && a.x0 <= b.x1 && b.x0 <= a.x1 && a.y0 <= b.y1 && b.y0 <= a.y1;
}

/** The box of a circle of radius r round (x, y); null for a non-finite centre. */
export function boxAround(x: number, y: number, r: number): Box | null {
  return Number.isFinite(x) && Number.isFinite(y) ? { x0: x - r, y0: y - r, x1: x + r, y1: y + r } : null;
}

/**
 * `b` clipped to the canvas (0..width × 0..height CSS px) and rounded outwards to whole device
 * pixels (dpr), so a clip to it has no anti-aliased edge; null when nothing is left.
 */
export function snapToPixels(b: Box | null, width: number, height: number, dpr: number): Box | null {
  if (!b) return null;
  const x0 = Math.max(0, Math.floor(b.x0 * dpr) / dpr);
  const y0 = Math.max(0, Math.floor(b.y0 * dpr) / dpr);
  const x1 = Math.min(width, Math.ceil(b.x1 * dpr) / dpr);
  const y1 = Math.min(height, Math.ceil(b.y1 * dpr) / dpr);
  return x0 < x1 && y0 < y1 ? { x0, y0, x1, y1 } : null;
}
