import { HermiteSpline, QuinticSpline, curvatureComb, limitViolations, obstacleHits, parabolaAt, parabolaControls, type Vec2 } from "../core/index";
import { fromAppTime, segmentTime, timeKnots } from "../model/interval-time";
import { figure7Splines } from "../model/motion-commands";
import type { AppState } from "../model/state";
import type { Ctx2D } from "./ctx";
import { drawSepticPieces } from "./draw-curve";
import { drawComb, drawCurveIntervals, drawMovingParabola, drawObstacles, drawPointMarks } from "./draw-overlays";
import { SegmentSampler, type Piece } from "./segment-pieces";
import type { Palette } from "./palette";
import { visibleView, type Viewport } from "./viewport";

/** What the overlays found: t-intervals of broken motion limits, and of obstacle hits (with the obstacle's index). */
export interface OverlayAnalysis {
  violations: { t0: number; t1: number }[];
  hits: { index: number; t0: number; t1: number }[];
}

/**
 * Limit violations and obstacle hits of `spline` (= new QuinticSpline(state.knots)) for `state`,
 * as intervals of its parameter; uncached. Limits hold in the applet's time: with exercise 3's
 * interval they are checked on the curve in t (|dc/dt| = |dc/dτ|/h) and mapped back to τ.
 */
export function analyseOverlays(state: AppState, spline: QuinticSpline): OverlayAnalysis {
  const limited = state.limits.speed !== null || state.limits.acceleration !== null;
  const timed = segmentTime(state) ? new QuinticSpline(timeKnots(state)) : spline;
  const report = limited ? limitViolations(timed, state.limits) : null;
  const back = (iv: { t0: number; t1: number }) => (timed === spline ? iv : { t0: fromAppTime(state, iv.t0), t1: fromAppTime(state, iv.t1) });
  return {
    violations: report ? [...report.speed, ...report.acceleration].map(back) : [],
    hits: state.obstacles.length ? obstacleHits(spline, state.obstacles) : [],
  };
}

/** Options of {@link overlayLayers}. */
export interface OverlayOptions {
  /** A cached analyseOverlays(state, spline); computed when absent. */
  analysis?: OverlayAnalysis;
  /** Index of the obstacle drawn as selected (dashed), or null. */
  selectedObstacle?: number | null;
  /** Points a started challenge asks the curve to pass through (drawn as labelled targets). */
  targets?: readonly Vec2[];
  /** The septic comparison's screen pieces (state.basis.septic; a SegmentSampler's, kept between frames); sampled here when absent. */
  septic?: readonly Piece[];
}

/**
 * The scene's overlay layers for `state` (Scene.overlays), in drawing order: the septic comparison
 * curve (state.basis.septic: the C³ degree-7 Hermite chain of the knots' p, v, a and jerk j,
 * dash-dotted), obstacles (hit ones
 * in the warning colour), the curve redrawn thick where a limit is broken or an obstacle hit,
 * the curvature comb (if state.comb; teeth up to 0.12 × the visible span), exercise 1's six
 * points, figure 7's paths with the parabola at state.t (while t ∈ [0, 1]). Pure: the canvas
 * (through the element) and the SVG export can share it.
 */
export function overlayLayers(state: AppState, spline: QuinticSpline, vp: Viewport, palette: Palette, o: OverlayOptions = {}): ((ctx: Ctx2D) => void)[] {
  const out: ((ctx: Ctx2D) => void)[] = [];
  const a = o.analysis ?? analyseOverlays(state, spline);
  if (state.basis.septic) {
    const pieces = o.septic ?? new SegmentSampler().pieces(new HermiteSpline(state.knots, 3), vp);
    out.push((ctx) => drawSepticPieces(ctx, pieces, palette));
  }
  if (state.obstacles.length) {
    const hit = new Set(a.hits.map((h) => h.index));
    out.push((ctx) => drawObstacles(ctx, state.obstacles, vp, palette, hit, o.selectedObstacle ?? null));
  }
  if (a.violations.length || a.hits.length) out.push((ctx) => drawCurveIntervals(ctx, spline, vp, [...a.violations, ...a.hits], palette));
  if (state.comb) {
    const v = visibleView(vp);
    const span = Math.min(v.xmax - v.xmin, v.ymax - v.ymin);
    const teeth = curvatureComb(spline, 24, 0.01 * span * span, 0.12 * span);
    out.push((ctx) => drawComb(ctx, teeth, vp, palette));
  }
  if (state.sixPoints) {
    const points = state.sixPoints.points;
    out.push((ctx) => drawPointMarks(ctx, points, vp, palette));
  }
  if (o.targets?.length) {
    const targets = o.targets;
    out.push((ctx) => drawPointMarks(ctx, targets, vp, palette, "target ", "", false));
  }
  // The parabola's paths run over t ∈ [0, 1]: past it (a chain's later segments) it is not
  // drawn, rather than left frozen at its end while the cursor runs on.
  const paths = state.t >= 0 && state.t <= 1 ? figure7Splines(state) : null;
  if (paths) {
    const t = state.t;
    const parabola = parabolaAt(paths, t, 48);
    const controls = parabolaControls(paths, t);
    out.push((ctx) => drawMovingParabola(ctx, paths, parabola, controls, vp, palette));
  }
  return out;
}
