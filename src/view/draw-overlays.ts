import type { Vec2 } from "../core/index";
import type { Ctx2D } from "./ctx";
import { drawLabel, uiFont } from "./label";
import type { Palette } from "./palette";
import { strokePolyline } from "./polyline";
import { clampPx, isFinitePoint } from "./safe";
import { sampleCurve } from "./sample-curve";
import { toScreen, type Viewport } from "./viewport";

/** A curve the overlays can evaluate (QuinticSpline, CubicHermiteSpline). */
export interface OverlayCurve {
  point(t: number): Vec2;
}

/** An axis-aligned rectangle in world units. */
export interface WorldRect {
  xmin: number;
  ymin: number;
  xmax: number;
  ymax: number;
}

/**
 * Redraws the parts of the curve over t-intervals (e.g. where a motion limit is broken or the
 * curve is inside an obstacle) thick, in the warning colour, adaptively sampled (0.25 px).
 */
export function drawCurveIntervals(ctx: Ctx2D, curve: OverlayCurve, vp: Viewport, intervals: readonly { t0: number; t1: number }[], palette: Palette): void {
  for (const { t0, t1 } of intervals) {
    if (!(t1 >= t0)) continue;
    const pts = t1 > t0 ? sampleCurve((t) => toScreen(vp, curve.point(t)), t0, t1) : Float64Array.from([...toScreen(vp, curve.point(t0)), ...toScreen(vp, curve.point(t0))]);
    strokePolyline(ctx, pts, { color: palette.warning, width: 5, alpha: 0.9 });
  }
}

/**
 * Obstacles: translucent rectangles with an outline; hit ones (the curve passes through) in the
 * warning colour, the selected one dashed. Labels count from `numberFrom` + 1.
 */
export function drawObstacles(ctx: Ctx2D, rects: readonly WorldRect[], vp: Viewport, palette: Palette, hit: ReadonlySet<number>, selected: number | null, numberFrom = 0): void {
  ctx.save();
  rects.forEach((r, i) => {
    const [x0, y0] = toScreen(vp, [r.xmin, r.ymax]);
    const [x1, y1] = toScreen(vp, [r.xmax, r.ymin]);
    if (!isFinitePoint(x0, y0) || !isFinitePoint(x1, y1)) return;
    const x = clampPx(x0), y = clampPx(y0), w = clampPx(x1) - x, h = clampPx(y1) - y;
    const color = hit.has(i) ? palette.warning : palette.textMuted;
    ctx.globalAlpha = 0.16;
    ctx.fillStyle = color;
    ctx.fillRect(x, y, w, h);
    ctx.globalAlpha = 1;
    ctx.strokeStyle = color;
    ctx.lineWidth = selected === i ? 2.5 : 1.5;
    ctx.setLineDash(selected === i ? [6, 4] : []);
    ctx.beginPath();
    ctx.rect(x, y, w, h);
    ctx.stroke();
    ctx.setLineDash([]);
    drawLabel(ctx, hit.has(i) ? `obstacle ${numberFrom + i + 1}: hit` : `obstacle ${numberFrom + i + 1}`, x + 4, y + 4, { color, halo: palette.background, font: uiFont(11, "600"), baseline: "top" });
  });
  ctx.restore();
}

/** The curvature comb: teeth (x, y, x′, y′ world quadruples, see core curvatureComb) and their tip line. */
export function drawComb(ctx: Ctx2D, teeth: Float64Array, vp: Viewport, palette: Palette): void {
  const n = Math.floor(teeth.length / 4);
  if (n === 0) return;
  ctx.save();
  ctx.strokeStyle = palette.textMuted;
  ctx.globalAlpha = 0.55;
  ctx.lineWidth = 1;
  ctx.beginPath();
  const tips = new Float64Array(2 * n);
  for (let i = 0; i < n; i++) {
    const a = toScreen(vp, [teeth[4 * i], teeth[4 * i + 1]]);
    const b = toScreen(vp, [teeth[4 * i + 2], teeth[4 * i + 3]]);
    tips[2 * i] = b[0];
    tips[2 * i + 1] = b[1];
    if (!isFinitePoint(a[0], a[1]) || !isFinitePoint(b[0], b[1])) continue;
    ctx.moveTo(clampPx(a[0]), clampPx(a[1]));
    ctx.lineTo(clampPx(b[0]), clampPx(b[1]));
  }
  ctx.stroke();
  ctx.restore();
  strokePolyline(ctx, tips, { color: palette.textMuted, width: 1.25, alpha: 0.8 });
}

/** Marks world points (e.g. exercise 1's six points) as rings with labels "P0".."P5" (prefix, index, suffix; `numbered` false: prefix alone). */
export function drawPointMarks(ctx: Ctx2D, points: readonly Vec2[], vp: Viewport, palette: Palette, prefix = "P", suffix = "", numbered = true): void {
  ctx.save();
  points.forEach((p, i) => {
    const [x, y] = toScreen(vp, p);
    if (!isFinitePoint(x, y)) return;
    ctx.strokeStyle = palette.cursor;
    ctx.lineWidth = 2;
    ctx.beginPath();
    ctx.arc(clampPx(x), clampPx(y), 6, 0, 2 * Math.PI);
    ctx.stroke();
    drawLabel(ctx, numbered ? `${prefix}${i}${suffix}` : prefix.trim(), clampPx(x) + 8, clampPx(y) + 8, { color: palette.cursor, halo: palette.background, font: uiFont(11, "600"), baseline: "top" });
  });
  ctx.restore();
}

/** Figure 7: the three control-point paths (thin) and the parabola with its control polygon at the current t. */
export function drawMovingParabola(ctx: Ctx2D, paths: readonly OverlayCurve[], parabola: Float64Array, controls: readonly Vec2[], vp: Viewport, palette: Palette): void {
  for (const path of paths) {
    strokePolyline(ctx, sampleCurve((t) => toScreen(vp, path.point(t)), 0, 1), { color: palette.textMuted, width: 1.5, dash: [4, 4] });
  }
  const screen = new Float64Array(parabola.length);
  for (let i = 0; i < parabola.length; i += 2) {
    const [x, y] = toScreen(vp, [parabola[i], parabola[i + 1]]);
    screen[i] = x;
    screen[i + 1] = y;
  }
  const poly = new Float64Array(controls.flatMap((c) => [...toScreen(vp, c)]));
  strokePolyline(ctx, poly, { color: palette.cubic, width: 1.25, dash: [2, 3] });
  strokePolyline(ctx, screen, { color: palette.cursor, width: 3 });
  // The notes' p0(t), p1(t), p2(t): "(t)" tells them from the Hermite data p0, p1.
  drawPointMarks(ctx, controls, vp, palette, "p", "(t)");
}
