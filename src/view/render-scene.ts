import type { CubicHermiteSpline, QuinticSpline } from "../core/index";
import type { Ctx2D } from "./ctx";
import { drawCubicPieces, drawCurvePieces, drawKnotTicks } from "./draw-curve";
import { drawCursor } from "./draw-cursor";
import { drawGrid } from "./draw-grid";
import { drawHandles, type HandleSprite } from "./draw-handles";
import type { Palette } from "./palette";
import { SegmentSampler, type Piece } from "./segment-pieces";
import type { Viewport } from "./viewport";

/** Everything the main canvas shows, in one config object (excalidraw's render-from-config). */
export interface Scene {
  viewport: Viewport;
  palette: Palette;
  spline: QuinticSpline;
  /** The cubic comparison curve (same p, v), or null when not shown. */
  cubic: CubicHermiteSpline | null;
  /** Handles in draw order (see `stageModel`). */
  handles: HandleSprite[];
  /** Global t of the cursor on the curve, or null for none. */
  cursorT: number | null;
  /** Piecewise mode: mark the interior knots on the curve. */
  piecewise: boolean;
  /**
   * A pre-rendered background + grid for this viewport and palette (a static layer, redrawn
   * only when the view, size or theme changes); drawn with drawImage instead of drawGrid.
   */
  backdrop?: CanvasImageSource | null;
  /** Draw the grid, axes and tick labels (default true; false leaves just the background). Ignored with a backdrop. */
  grid?: boolean;
  /** Draw c′(t), c″(t) arrows at the cursor. */
  cursorVectors?: boolean;
  /** Extra layers drawn over the curve and under the handles (limits, obstacles, comb, …). */
  overlays?: ((ctx: Ctx2D) => void)[];
  /** The curves' screen pieces, one per segment (a SegmentSampler's, reused between frames); sampled here when absent. */
  pieces?: ScenePieces;
}

/** The sampled segments of the quintic curve and of the cubic comparison (null when not shown). */
export interface ScenePieces {
  quintic: readonly Piece[];
  cubic: readonly Piece[] | null;
}

/**
 * Part of a scene (see render-region.ts): the segments, knot ticks and handles to draw, and
 * whether the cursor is. Overlays are not part of any selection (a scene drawn in parts has
 * none).
 */
export interface SceneSelection {
  segment(i: number): boolean;
  tick(i: number): boolean;
  sprite(s: HandleSprite): boolean;
  cursor: boolean;
}

/** The pieces of `scene`, from scene.pieces or freshly sampled. */
export function scenePieces(scene: Scene): ScenePieces {
  if (scene.pieces) return scene.pieces;
  return {
    quintic: new SegmentSampler().pieces(scene.spline, scene.viewport),
    cubic: scene.cubic ? new SegmentSampler().pieces(scene.cubic, scene.viewport) : null,
  };
}

/** The static layer: background fill and (unless `grid` is false) grid with axes and tick labels. */
export function drawBackdrop(ctx: Ctx2D, vp: Viewport, palette: Palette, grid = true): void {
  ctx.fillStyle = palette.background;
  ctx.fillRect(0, 0, vp.width, vp.height);
  if (grid) drawGrid(ctx, vp, palette);
}

/**
 * Draws the main canvas: background, grid, dashed cubic, quintic curve, knot ticks (piecewise),
 * arrows and handles, cursor. Reads `scene` only. The caller sizes the canvas to
 * width·dpr × height·dpr device px and calls `ctx.setTransform(dpr, 0, 0, dpr, 0, 0)` first: all
 * coordinates here are CSS px. With `only`, just that part (backdrop always; no overlays).
 */
export function renderScene(ctx: Ctx2D, scene: Scene, only?: SceneSelection): void {
  const { viewport: vp, palette } = scene;
  ctx.save();
  ctx.globalAlpha = 1;
  ctx.setLineDash([]);
  if (scene.backdrop) {
    ctx.drawImage(scene.backdrop, 0, 0, vp.width, vp.height);
  } else {
    drawBackdrop(ctx, vp, palette, scene.grid ?? true);
  }
  const pieces = scenePieces(scene);
  if (pieces.cubic) drawCubicPieces(ctx, pieces.cubic, palette, only?.segment);
  drawCurvePieces(ctx, pieces.quintic, palette, only?.segment);
  if (scene.piecewise) drawKnotTicks(ctx, scene.spline, vp, palette, only?.tick);
  if (!only) for (const overlay of scene.overlays ?? []) overlay(ctx);
  drawHandles(ctx, only ? scene.handles.filter(only.sprite) : scene.handles, palette);
  if (scene.cursorT !== null && Number.isFinite(scene.cursorT) && (!only || only.cursor)) {
    drawCursor(ctx, scene.spline, vp, scene.cursorT, palette, { vectors: scene.cursorVectors });
  }
  ctx.restore();
}
