import type { QuinticSpline } from "../core/index";
import type { AppState } from "../model/state";
import { clampView } from "../model/view-span";
import { lightPalette, type Palette } from "./palette";
import { renderScene } from "./render-scene";
import { stateScene } from "./state-scene";
import { SvgCtx } from "./svg-ctx";
import { viewportFromView } from "./viewport";

export { escapeXml, svgNumber } from "./svg-text";

/** Options of exportSvg. */
export interface SvgOptions {
  /** Draw the grid, axes and tick labels (default true). */
  grid?: boolean;
  /** Draw handle labels (default true). */
  labels?: boolean;
  /** Document title (default "Quintic Hermite curve"). */
  title?: string;
  /** Colours (default lightPalette). */
  palette?: Readonly<Palette>;
}

/** A size in px for the document: rounded into 1..10000, non-finite → `fallback`. */
const size = (x: number, fallback: number): number => (Number.isFinite(x) ? Math.max(1, Math.min(10000, Math.round(x))) : fallback);

/**
 * The drawing as a standalone SVG document (UTF-8 text, `<svg xmlns=…>` root, width × height px
 * rounded into 1..10000; non-finite sizes give 800 × 600): the canvas's own scene (stateScene)
 * for state.view fitted with equal scale, centred, y up (widened first if too small for its
 * distance from the origin, see clampView), rendered by renderScene into a recording SvgCtx —
 * background, grid with axis numbers, cubic, curve, overlays (obstacles, limit and obstacle
 * highlights, comb, six points, figure 7), handle arrows, handles and labels, cursor. Every
 * number is finite (svgNumber), every text escaped. `spline` must be `new QuinticSpline(state.knots)`.
 */
export function exportSvg(state: AppState, spline: QuinticSpline, width: number, height: number, options: SvgOptions = {}): string {
  const W = size(width, 800);
  const H = size(height, 600);
  const vp = viewportFromView(clampView(state.view).view, W, H);
  const scene = stateScene(state, spline, vp, { ...(options.palette ?? lightPalette) }, { grid: options.grid, labels: options.labels });
  const ctx = new SvgCtx();
  renderScene(ctx, scene);
  return ctx.document(W, H, options.title ?? "Quintic Hermite curve");
}
