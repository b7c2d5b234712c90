import type { QuinticSpline } from "../core/index";
import type { AppState } from "../model/state";
import { clampView } from "../model/view-span";
import { lightPalette, type Palette } from "./palette";
import { renderScene } from "./render-scene";
import { stateScene } from "./state-scene";
import { figureParts, type FigureSpec } from "./figure";
import { svgDocument, SvgCtx } from "./svg-ctx";
import { svgNumber } from "./svg-text";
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

/**
 * The whole figure (figureParts: the stage, and as asked the legend and the basis plot, stacked)
 * as a standalone SVG document of the figure's size in px: each part drawn through its own
 * SvgCtx into a group moved to its place and clipped to its rectangle (clip path ids "stage",
 * "legend", "basis"; the parts' own drawing uses no clip), as the canvas clips. Text widths are SvgCtx's approximation (legend wrapping).
 */
export function exportFigureSvg(spec: FigureSpec, title = "Quintic Hermite curve"): string {
  const { width, height, parts } = figureParts(spec, new SvgCtx());
  const body: string[] = [];
  for (const part of parts) {
    const ctx = new SvgCtx();
    part.draw(ctx);
    const n = svgNumber;
    body.push(
      `<clipPath id="${part.name}"><rect x="0" y="0" width="${n(part.width)}" height="${n(part.height)}"/></clipPath>`,
      `<g transform="translate(${n(part.x)} ${n(part.y)})" clip-path="url(#${part.name})">`,
      ...ctx.elements(),
      "</g>",
    );
  }
  return svgDocument(width, height, title, body);
}
