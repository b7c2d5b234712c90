import { curvatureComb, limitViolations, obstacleHits, parabolaAt, parabolaControls } from "../core/index";
import type { QuinticSpline } from "../core/index";
import { figure7Splines } from "../model/motion-commands";
import type { AppState, ObstacleState } from "../model/state";
import type { Ctx2D } from "../view/ctx";
import { drawComb, drawCurveIntervals, drawMovingParabola, drawObstacles, drawPointMarks } from "../view/draw-overlays";
import type { Palette } from "../view/palette";
import { visibleView, type Viewport } from "../view/viewport";

/** No obstacle is hit (the draft rectangle's preview). */
const NO_HITS: ReadonlySet<number> = new Set();

/** What the overlays found, for the canvas and for readouts. */
export interface Analysis {
  /** t-intervals where a motion limit is broken. */
  violations: { t0: number; t1: number }[];
  /** t-intervals where the curve is inside an obstacle, with the obstacle's index. */
  hits: { index: number; t0: number; t1: number }[];
}

/**
 * The canvas layers beyond curve and handles — broken motion limits and obstacle hits in the
 * warning colour, obstacles, the curvature comb, exercise 1's points, figure 7's parabola —
 * with the analysis cached per (knots, limits, obstacles) so a redraw recomputes nothing.
 */
export class SceneOverlays {
  private key: readonly unknown[] = [];
  private analysis: Analysis = { violations: [], hits: [] };
  /** Index of the selected obstacle (moved by drag, removed by Delete), or null. */
  selectedObstacle: number | null = null;

  /** Limit violations and obstacle hits for `state` (cached). */
  analyse(state: AppState, spline: QuinticSpline): Analysis {
    const key = [state.knots, state.limits, state.obstacles];
    if (key.every((k, i) => k === this.key[i])) return this.analysis;
    this.key = key;
    const limited = state.limits.speed !== null || state.limits.acceleration !== null;
    const report = limited ? limitViolations(spline, state.limits) : null;
    this.analysis = {
      violations: report ? [...report.speed, ...report.acceleration] : [],
      hits: state.obstacles.length ? obstacleHits(spline, state.obstacles) : [],
    };
    return this.analysis;
  }

  /** The overlay draw calls for renderScene, in order; `draft` is the obstacle being drawn (drawn last, just the rectangle). */
  layers(state: AppState, spline: QuinticSpline, vp: Viewport, palette: Palette, draft: ObstacleState | null = null): ((ctx: Ctx2D) => void)[] {
    const out: ((ctx: Ctx2D) => void)[] = [];
    const a = this.analyse(state, spline);
    if (state.obstacles.length) {
      const hit = new Set(a.hits.map((h) => h.index));
      out.push((ctx) => drawObstacles(ctx, state.obstacles, vp, palette, hit, this.selectedObstacle));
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
    const paths = figure7Splines(state);
    if (paths) {
      const t = Math.min(1, Math.max(0, state.t));
      const parabola = parabolaAt(paths, t, 48);
      const controls = parabolaControls(paths, t);
      out.push((ctx) => drawMovingParabola(ctx, paths, parabola, controls, vp, palette));
    }
    // The rectangle being drawn: no re-analysis of a preview state.
    if (draft) out.push((ctx) => drawObstacles(ctx, [draft], vp, palette, NO_HITS, 0, state.obstacles.length));
    return out;
  }
}
