import type { Vec2 } from "../core/index";
import type { Ctx2D } from "./ctx";
import { clampPx, isFinitePoint, MAX_PX, SHAPE_MARGIN } from "./safe";

/** Options for {@link drawArrow}. */
export interface ArrowStyle {
  color: string;
  width?: number;
  /** Arrowhead length in px. Default 10. */
  head?: number;
  /** Stop the arrowhead this many px short of `to` (e.g. a handle's radius). Default 0. */
  inset?: number;
  dash?: number[];
}

/**
 * Draws an arrow from `from` to `to` (CSS px) with a filled head. Skipped when either end is
 * non-finite or the arrow is shorter than its head; ends beyond ±MAX_PX are pulled in along the
 * arrow so its direction is kept.
 */
export function drawArrow(ctx: Ctx2D, from: Vec2, to: Vec2, style: ArrowStyle): void {
  if (!isFinitePoint(from[0], from[1]) || !isFinitePoint(to[0], to[1])) return;
  let dx = to[0] - from[0];
  let dy = to[1] - from[1];
  const len = Math.hypot(dx, dy);
  if (!Number.isFinite(len)) return;
  const head = style.head ?? 10;
  const inset = style.inset ?? 0;
  if (len < head + inset + 2) return;
  dx /= len;
  dy /= len;
  // The tip is where the eye looks: place it exactly, then pull a far-away origin in along the arrow.
  const tipX = clampPx(to[0] - dx * inset, SHAPE_MARGIN);
  const tipY = clampPx(to[1] - dy * inset, SHAPE_MARGIN);
  const back = Math.min(len - inset, MAX_PX);
  const fx = clampPx(tipX - dx * back);
  const fy = clampPx(tipY - dy * back);
  const baseX = tipX - dx * head;
  const baseY = tipY - dy * head;
  const w = head * 0.45;
  ctx.save();
  ctx.strokeStyle = style.color;
  ctx.fillStyle = style.color;
  ctx.lineWidth = style.width ?? 2;
  ctx.lineCap = "round";
  ctx.setLineDash(style.dash ?? []);
  ctx.beginPath();
  ctx.moveTo(fx, fy);
  ctx.lineTo(baseX + dx * 1, baseY + dy * 1);
  ctx.stroke();
  ctx.setLineDash([]);
  ctx.beginPath();
  ctx.moveTo(tipX, tipY);
  ctx.lineTo(baseX - dy * w, baseY + dx * w);
  ctx.lineTo(baseX + dy * w, baseY - dx * w);
  ctx.closePath();
  ctx.fill();
  ctx.restore();
}
