import type { Ctx2D } from "./ctx";
import { clampPx, MAX_PX } from "./safe";

/** Line style for {@link strokePolyline}. */
export interface StrokeStyle {
  color: string;
  width: number;
  /** Dash pattern in px; solid when absent. */
  dash?: number[];
  alpha?: number;
}

/**
 * Clips segment a→b to the square ±MAX_PX (Liang–Barsky) so huge coordinates never reach the
 * canvas yet lines keep their direction. Returns [u0, u1] along the segment or null when outside.
 */
function clipParams(ax: number, ay: number, bx: number, by: number): [number, number] | null {
  let u0 = 0;
  let u1 = 1;
  const dx = bx - ax;
  const dy = by - ay;
  const p = [-dx, dx, -dy, dy];
  const q = [ax + MAX_PX, MAX_PX - ax, ay + MAX_PX, MAX_PX - ay];
  for (let i = 0; i < 4; i++) {
    if (p[i] === 0) {
      if (q[i] < 0) return null;
    } else {
      const r = q[i] / p[i];
      if (p[i] < 0) {
        if (r > u1) return null;
        if (r > u0) u0 = r;
      } else {
        if (r < u0) return null;
        if (r < u1) u1 = r;
      }
    }
  }
  return [u0, u1];
}

/**
 * Adds an x,y-interleaved polyline to the current path: non-finite points break it into pieces
 * and segments are clipped to ±MAX_PX px. Does not begin or stroke the path.
 */
export function tracePolyline(ctx: Ctx2D, pts: ArrayLike<number>): void {
  let penDown = false; // the path's current point equals the previous sample
  for (let i = 2; i + 1 < pts.length; i += 2) {
    const ax = pts[i - 2], ay = pts[i - 1], bx = pts[i], by = pts[i + 1];
    if (!(Number.isFinite(ax) && Number.isFinite(ay) && Number.isFinite(bx) && Number.isFinite(by))) {
      penDown = false;
      continue;
    }
    if (Math.abs(ax) <= MAX_PX && Math.abs(ay) <= MAX_PX && Math.abs(bx) <= MAX_PX && Math.abs(by) <= MAX_PX) {
      // Within the square: nothing to clip (the usual case, kept free of allocations).
      if (!penDown) ctx.moveTo(ax, ay);
      ctx.lineTo(bx, by);
      penDown = true;
      continue;
    }
    const c = clipParams(ax, ay, bx, by);
    if (!c) {
      penDown = false;
      continue;
    }
    const [u0, u1] = c;
    // clampPx only absorbs the rounding of the clip.
    if (!penDown || u0 > 0) ctx.moveTo(clampPx(ax + u0 * (bx - ax)), clampPx(ay + u0 * (by - ay)));
    ctx.lineTo(clampPx(ax + u1 * (bx - ax)), clampPx(ay + u1 * (by - ay)));
    penDown = u1 === 1;
  }
}

/** Strokes an x,y-interleaved polyline (CSS px) in `style`; see {@link tracePolyline}. */
export function strokePolyline(ctx: Ctx2D, pts: ArrayLike<number>, style: StrokeStyle): void {
  strokePolylines(ctx, [pts], style);
}

/**
 * Strokes several polylines as one path (one stroke: where they overlap, as where a polyline
 * crosses itself, nothing is drawn twice; round caps and joins make a polyline cut into pieces
 * look the same as a whole one when solid).
 */
export function strokePolylines(ctx: Ctx2D, lines: readonly ArrayLike<number>[], style: StrokeStyle): void {
  const drawn = lines.filter((pts) => pts.length >= 4);
  if (drawn.length === 0) return;
  ctx.save();
  ctx.strokeStyle = style.color;
  ctx.lineWidth = style.width;
  ctx.lineJoin = "round";
  ctx.lineCap = "round";
  ctx.setLineDash(style.dash ?? []);
  if (style.alpha !== undefined) ctx.globalAlpha = style.alpha;
  ctx.beginPath();
  for (const pts of drawn) tracePolyline(ctx, pts);
  ctx.stroke();
  ctx.restore();
}
