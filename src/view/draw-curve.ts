import type { Knot, Vec2 } from "../core/index";
import type { Ctx2D } from "./ctx";
import type { Palette } from "./palette";
import { strokePolyline } from "./polyline";
import { clampPx, isFinitePoint, SHAPE_MARGIN } from "./safe";
import { sampleSpline, type PointCurve } from "./sample-curve";
import { toScreen, type Viewport } from "./viewport";

export { strokePolyline, type StrokeStyle } from "./polyline";

/** What the curve drawing needs of a spline (QuinticSpline and CubicHermiteSpline both fit). */
export interface DrawableCurve extends PointCurve {
  readonly knots: readonly Knot[];
  derivative(t: number, order: number): Vec2;
}

/** Draws the quintic curve: adaptively sampled, 3 px, palette.curve. */
export function drawCurve(ctx: Ctx2D, spline: PointCurve, vp: Viewport, palette: Palette): void {
  strokePolyline(ctx, sampleSpline(spline, vp), { color: palette.curve, width: 3 });
}

/** Draws the cubic comparison curve: dashed, 1.75 px, palette.cubic. */
export function drawCubicCurve(ctx: Ctx2D, spline: PointCurve, vp: Viewport, palette: Palette): void {
  strokePolyline(ctx, sampleSpline(spline, vp), { color: palette.cubic, width: 1.75, dash: [7, 5] });
}

/**
 * Marks the interior knots of a chain (piecewise mode) with short ticks across the curve
 * (perpendicular to the screen tangent; a small ring where the tangent vanishes).
 */
export function drawKnotTicks(ctx: Ctx2D, spline: DrawableCurve, vp: Viewport, palette: Palette): void {
  const knots = spline.knots;
  if (knots.length < 3) return;
  ctx.save();
  ctx.strokeStyle = palette.curve;
  ctx.lineWidth = 2;
  ctx.lineCap = "round";
  ctx.setLineDash([]);
  ctx.beginPath();
  for (let i = 1; i < knots.length - 1; i++) {
    const [sx, sy] = toScreen(vp, knots[i].p);
    if (!isFinitePoint(sx, sy)) continue;
    const d = spline.derivative(knots[i].t, 1);
    let nx = d[1];
    let ny = d[0]; // screen normal of (dx, -dy) is (dy, dx)
    const len = Math.hypot(nx, ny);
    const x = clampPx(sx, SHAPE_MARGIN);
    const y = clampPx(sy, SHAPE_MARGIN);
    if (!(len > 0) || !Number.isFinite(len)) {
      ctx.moveTo(x + 4, y);
      ctx.arc(x, y, 4, 0, 2 * Math.PI);
      continue;
    }
    nx = (nx / len) * 11;
    ny = (ny / len) * 11;
    ctx.moveTo(x - nx, y - ny);
    ctx.lineTo(x + nx, y + ny);
  }
  ctx.stroke();
  ctx.restore();
}
