import { HermiteSpline, type Knot, type QuinticSpline, type Vec2 } from "../core/index";
import type { AppState, ObstacleState } from "../model/state";
import type { Ctx2D } from "../view/ctx";
import { drawObstacles } from "../view/draw-overlays";
import { analyseOverlays, overlayLayers, type OverlayAnalysis } from "../view/overlay-layers";
import type { Palette } from "../view/palette";
import { SegmentSampler, type Piece } from "../view/segment-pieces";
import type { Viewport } from "../view/viewport";

/** No obstacle is hit (the draft rectangle's preview). */
const NO_HITS: ReadonlySet<number> = new Set();

/**
 * The canvas's overlay layers (view/overlay-layers.ts, shared with the SVG export) with their
 * analysis — broken motion limits, obstacle hits — cached per (knots, limits, obstacles, interval, mode), so a
 * redraw recomputes nothing; plus the obstacle being drawn.
 */
export class SceneOverlays {
  #key: readonly unknown[] = [];
  #analysis: OverlayAnalysis = { violations: [], hits: [] };
  /** Index of the selected obstacle (moved by drag, removed by Delete), or null. */
  selectedObstacle: number | null = null;
  /** Points the started challenges ask for (drawn as targets). */
  targets: readonly Vec2[] = [];
  #septicOf: { knots: readonly Knot[]; spline: HermiteSpline | null } | null = null;
  readonly #septicPieces = new SegmentSampler();

  /** The septic comparison's pieces on `vp` (its chain built once per knots array, its segments kept by value), or undefined when not shown. */
  #septic(state: AppState, vp: Viewport): readonly Piece[] | undefined {
    if (!state.basis.septic) return undefined;
    if (this.#septicOf?.knots !== state.knots) {
      let spline: HermiteSpline | null = null;
      try {
        spline = new HermiteSpline(state.knots, 3);
      } catch {
        spline = null; // data the quintic holds but the septic's j·h³ overflows: nothing drawn
      }
      this.#septicOf = { knots: state.knots, spline };
    }
    const spline = this.#septicOf.spline;
    return spline ? this.#septicPieces.pieces(spline, vp) : [];
  }

  /** Limit violations and obstacle hits for `state` (cached). */
  analyse(state: AppState, spline: QuinticSpline): OverlayAnalysis {
    // the interval and mode too: limits hold in the applet's time (exercise 3's interval)
    const key = [state.knots, state.limits, state.obstacles, state.interval, state.mode];
    if (key.every((k, i) => k === this.#key[i])) return this.#analysis;
    this.#key = key;
    this.#analysis = analyseOverlays(state, spline);
    return this.#analysis;
  }

  /** The overlay draw calls for renderScene, in order; `draft` is the obstacle being drawn (drawn last, just the rectangle). */
  layers(state: AppState, spline: QuinticSpline, vp: Viewport, palette: Palette, draft: ObstacleState | null = null): ((ctx: Ctx2D) => void)[] {
    const out = overlayLayers(state, spline, vp, palette, { analysis: this.analyse(state, spline), selectedObstacle: this.selectedObstacle, targets: this.targets, septic: this.#septic(state, vp) });
    // The rectangle being drawn: no re-analysis of a preview state.
    if (draft) out.push((ctx) => drawObstacles(ctx, [draft], vp, palette, NO_HITS, 0, state.obstacles.length));
    return out;
  }
}
