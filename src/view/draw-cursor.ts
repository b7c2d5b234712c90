import type { Vec2 } from "../core/index";
import { arrowGeometry, drawArrows } from "./arrow";
import type { Ctx2D } from "./ctx";
import type { Palette } from "./palette";
import { clampPx, isFinitePoint, SHAPE_MARGIN } from "./safe";
import { toScreen, type Viewport } from "./viewport";

/** What the cursor needs of a spline. */
export interface CursorCurve {
  point(t: number): Vec2;
  derivative(t: number, order: number): Vec2;
}

/** Options for {@link drawCursor}. */
export interface CursorOptions {
  /** Also draw c′(t) and c″(t) as dashed arrows from c(t) (world vectors, like the handles). */
  vectors?: boolean;
}

/**
 * Marks c(t) with a ring and a dot in palette.cursor; with `vectors`, dashed arrows to
 * c(t) + c′(t) (velocity colour) and c(t) + c″(t) (acceleration colour). Non-finite: nothing.
 */
export function drawCursor(
  ctx: Ctx2D,
  spline: CursorCurve,
  vp: Viewport,
  t: number,
  palette: Palette,
  opts: CursorOptions = {},
): void {
  if (!Number.isFinite(t)) return;
  const c = spline.point(t);
  const s = toScreen(vp, c);
  if (!isFinitePoint(s[0], s[1])) return;
  if (opts.vectors) {
    const v = spline.derivative(t, 1);
    const a = spline.derivative(t, 2);
    const tip = (d: Vec2): Vec2 => toScreen(vp, [c[0] + d[0], c[1] + d[1]]);
    ctx.save();
    for (const [d, color] of [[a, palette.acceleration], [v, palette.velocity]] as const) {
      const g = arrowGeometry(s, tip(d), 8);
      if (g) drawArrows(ctx, [g], color, 1.75, [5, 3]);
    }
    ctx.restore();
  }
  const x = clampPx(s[0], SHAPE_MARGIN);
  const y = clampPx(s[1], SHAPE_MARGIN);
  ctx.save();
  ctx.setLineDash([]);
  ctx.lineWidth = 5;
  ctx.strokeStyle = palette.background;
  ctx.beginPath();
  ctx.arc(x, y, 9, 0, 2 * Math.PI);
  ctx.stroke();
  ctx.lineWidth = 2.5;
  ctx.strokeStyle = palette.cursor;
  ctx.stroke();
  ctx.fillStyle = palette.cursor;
  ctx.beginPath();
  ctx.arc(x, y, 3, 0, 2 * Math.PI);
  ctx.fill();
  ctx.restore();
}
