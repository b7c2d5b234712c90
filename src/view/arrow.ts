import type { Vec2 } from "../core/index";
import type { Ctx2D } from "./ctx";
import { clampPx, isFinitePoint, MAX_PX, SHAPE_MARGIN } from "./safe";

/** Where an arrow's parts go (CSS px): the shaft from (fx, fy) to (sx, sy), the head's tip and base corners. */
export interface ArrowGeometry {
  fx: number; fy: number; sx: number; sy: number;
  tipX: number; tipY: number; lx: number; ly: number; rx: number; ry: number;
}

/**
 * The parts of an arrow from `from` to `to` (CSS px), or null when either end is non-finite or
 * the arrow is shorter than its head; ends beyond ±MAX_PX are pulled in along the arrow so its
 * direction is kept.
 */
export function arrowGeometry(from: Vec2, to: Vec2, head = 10, inset = 0): ArrowGeometry | null {
  if (!isFinitePoint(from[0], from[1]) || !isFinitePoint(to[0], to[1])) return null;
  let dx = to[0] - from[0];
  let dy = to[1] - from[1];
  const len = Math.hypot(dx, dy);
  if (!Number.isFinite(len) || len < head + inset + 2) return null;
  dx /= len;
  dy /= len;
  // The tip is where the eye looks: place it exactly, then pull a far-away origin in along the arrow.
  const tipX = clampPx(to[0] - dx * inset, SHAPE_MARGIN);
  const tipY = clampPx(to[1] - dy * inset, SHAPE_MARGIN);
  const back = Math.min(len - inset, MAX_PX);
  const baseX = tipX - dx * head;
  const baseY = tipY - dy * head;
  const w = head * 0.45;
  return {
    fx: clampPx(tipX - dx * back), fy: clampPx(tipY - dy * back),
    sx: baseX + dx, sy: baseY + dy,
    tipX, tipY,
    lx: baseX - dy * w, ly: baseY + dx * w,
    rx: baseX + dy * w, ry: baseY - dx * w,
  };
}

/** Adds an arrow's shaft (to stroke) to the current path. */
export function traceArrowShaft(ctx: Ctx2D, g: ArrowGeometry): void {
  ctx.moveTo(g.fx, g.fy);
  ctx.lineTo(g.sx, g.sy);
}

/** Adds an arrow's head (to fill) to the current path. */
export function traceArrowHead(ctx: Ctx2D, g: ArrowGeometry): void {
  ctx.moveTo(g.tipX, g.tipY);
  ctx.lineTo(g.lx, g.ly);
  ctx.lineTo(g.rx, g.ry);
  ctx.closePath();
}

/**
 * Draws arrows in one stroke (shafts: `width` px, round caps, dashed when `dash` is given) and
 * one fill (solid heads), in `color`; the caller saves and restores the context round it.
 */
export function drawArrows(ctx: Ctx2D, arrows: readonly ArrowGeometry[], color: string, width: number, dash: number[] = []): void {
  ctx.strokeStyle = ctx.fillStyle = color;
  ctx.lineWidth = width;
  ctx.lineCap = "round";
  ctx.setLineDash(dash);
  ctx.beginPath();
  for (const g of arrows) traceArrowShaft(ctx, g);
  ctx.stroke();
  ctx.setLineDash([]);
  ctx.beginPath();
  for (const g of arrows) traceArrowHead(ctx, g);
  ctx.fill();
}
