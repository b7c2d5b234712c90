import type { Knot, Vec2 } from "../core/index";
import type { Ctx2D } from "./ctx";
import type { Palette } from "./palette";
import { strokePolylines } from "./polyline";
import { clampPx, isFinitePoint, SHAPE_MARGIN } from "./safe";
import type { PointCurve } from "./sample-curve";
import type { Piece } from "./segment-pieces";
import { toScreen, type Viewport } from "./viewport";

export { strokePolyline, type StrokeStyle } from "./polyline";

const ALL = (): boolean => true;

/** What the curve drawing needs of a spline (QuinticSpline and CubicHermiteSpline both fit). */
export interface DrawableCurve extends PointCurve {
  readonly knots: readonly Knot[];
  derivative(t: number, order: number): Vec2;
}

/** Draws the quintic curve from its pieces (see SegmentSampler), those `keep` accepts, in one stroke. */
export function drawCurvePieces(ctx: Ctx2D, pieces: readonly Piece[], palette: Palette, keep: (i: number) => boolean = ALL): void {
  strokePolylines(ctx, pieces.filter((_, i) => keep(i)).map((p) => p.pts), { color: palette.curve, width: 3 });
}

/**
 * Draws the cubic comparison curve from its pieces, those `keep` accepts: dashed, 1.75 px,
 * palette.cubic, in one stroke with each piece its own subpath — so the dashes start afresh at
 * every knot, and a segment's dashes depend on that segment alone.
 */
export function drawCubicPieces(ctx: Ctx2D, pieces: readonly Piece[], palette: Palette, keep: (i: number) => boolean = ALL): void {
  strokePolylines(ctx, pieces.filter((_, i) => keep(i)).map((p) => p.pts), { color: palette.cubic, width: 1.75, dash: [7, 5] });
}

/** The septic comparison's dash: dash-dotted, so it reads apart from the cubic's dashes. */
export const SEPTIC_DASH: readonly number[] = [10, 3, 2, 3];

/** Draws the septic comparison curve from its pieces: dash-dotted, 1.75 px, palette.septic, each piece its own subpath (as the cubic). */
export function drawSepticPieces(ctx: Ctx2D, pieces: readonly Piece[], palette: Palette): void {
  strokePolylines(ctx, pieces.map((p) => p.pts), { color: palette.septic, width: 1.75, dash: [...SEPTIC_DASH] });
}

/**
 * Marks the interior knots of a chain (piecewise mode) with short ticks across the curve
 * (perpendicular to the screen tangent; a small ring where the tangent vanishes).
 */
export function drawKnotTicks(ctx: Ctx2D, spline: DrawableCurve, vp: Viewport, palette: Palette, keep: (i: number) => boolean = ALL): void {
  const knots = spline.knots;
  if (knots.length < 3) return;
  ctx.save();
  ctx.strokeStyle = palette.curve;
  ctx.lineWidth = 2;
  ctx.lineCap = "round";
  ctx.setLineDash([]);
  ctx.beginPath();
  for (let i = 1; i < knots.length - 1; i++) {
    if (!keep(i)) continue;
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
