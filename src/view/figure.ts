import type { QuinticSpline } from "../core/index";
import { segmentTime } from "../model/interval-time";
import { localTau } from "../model/knot-ops";
import type { AppState } from "../model/state";
import { clampView } from "../model/view-span";
import type { BasisTime } from "./basis-weights";
import type { Ctx2D } from "./ctx";
import { drawBasisPlot, type BasisPlotOptions } from "./draw-basis-plot";
import { uiFont } from "./label";
import { roleColor, type Palette } from "./palette";
import { renderScene } from "./render-scene";
import { stateScene } from "./state-scene";
import { viewportFromView } from "./viewport";

/** A legend key's shape: a role's handle (p, v, a), the curve's line, the cubic's dashed one or the septic's dash-dotted one. */
export type LegendShape = "p" | "v" | "a" | "curve" | "cubic" | "septic";

/** One legend entry: its shape and text. */
export interface LegendEntry {
  shape: LegendShape;
  text: string;
}

/** What a figure shows. Sizes in CSS px (a PNG multiplies them by its scale). */
export interface FigureSpec {
  state: AppState;
  /** new QuinticSpline(state.knots). */
  spline: QuinticSpline;
  palette: Palette;
  /** The stage's size: the figure is this wide; the stage shows state.view fitted into it, as on screen. */
  width: number;
  height: number;
  /** The basis plot under the stage (only when state.basis.visible). */
  basis: boolean;
  /** The legend under the stage; null or empty for none. */
  legend: readonly LegendEntry[] | null;
}

/** One part of a figure: a rectangle of it (CSS px) and how to draw it with its top left at (0, 0). */
export interface FigurePart {
  name: "stage" | "legend" | "basis";
  x: number;
  y: number;
  width: number;
  height: number;
  draw(ctx: Ctx2D): void;
}

/** Height of the figure's basis plot, CSS px. */
export const FIGURE_BASIS_HEIGHT = 200;
const LEGEND_FONT = uiFont(13);
const LEGEND_ROW = 22;
const LEGEND_PAD = 10;
const KEY = 14;

/** A size in CSS px: rounded into 1..10000, non-finite → `fallback`. */
const size = (x: number, fallback: number): number => (Number.isFinite(x) ? Math.max(1, Math.min(10000, Math.round(x))) : fallback);

/**
 * The figure in parts, top to bottom: the stage (the canvas's scene at rest, stateScene, for
 * state.view fitted into width × height; widened first if too small for its distance from the
 * origin, see clampView), then the legend (keys in rows, wrapped at the width with `ctx`'s
 * measureText), then the basis plot (FIGURE_BASIS_HEIGHT tall, as the panel draws it: the segment
 * under the cursor, exercise 3's interval). Drawn by drawFigureParts (a canvas) or into SVG groups.
 */
export function figureParts(spec: FigureSpec, ctx: Pick<Ctx2D, "measureText" | "font" | "save" | "restore">): { width: number; height: number; parts: FigurePart[] } {
  const W = size(spec.width, 800);
  const H = size(spec.height, 600);
  const { state, spline, palette } = spec;
  const parts: FigurePart[] = [];
  const vp = viewportFromView(clampView(state.view).view, W, H);
  parts.push({ name: "stage", x: 0, y: 0, width: W, height: H, draw: (c) => renderScene(c, stateScene(state, spline, vp, { ...palette })) });
  let y = H;
  if (spec.legend?.length) {
    const rows = legendRows(spec.legend, W, ctx);
    const height = 2 * LEGEND_PAD + rows.length * LEGEND_ROW;
    parts.push({ name: "legend", x: 0, y, width: W, height, draw: (c) => drawLegend(c, rows, W, height, palette) });
    y += height;
  }
  if (spec.basis && state.basis.visible) {
    const options = basisPlotOptions(state, spline, palette, W, FIGURE_BASIS_HEIGHT);
    parts.push({ name: "basis", x: 0, y, width: W, height: FIGURE_BASIS_HEIGHT, draw: (c) => void drawBasisPlot(c, options) });
    y += FIGURE_BASIS_HEIGHT;
  }
  return { width: W, height: y, parts };
}

/**
 * What the basis panel plots for `state` in a width × height plot: the shown functions, the cursor
 * as the local τ of its segment (named in piecewise mode), exercise 3's time axis and scaling.
 */
export function basisPlotOptions(state: AppState, spline: QuinticSpline, palette: Palette, width: number, height: number): BasisPlotOptions {
  const i = spline.segmentIndex(state.t);
  const m = segmentTime(state);
  const time: BasisTime | null = m && { ...m, scaled: state.basis.scaled };
  return {
    width,
    height,
    palette,
    quintic: state.basis.quintic,
    cubic: state.basis.cubic,
    septic: state.basis.septic,
    derivative: state.basis.derivative,
    t: localTau(state.knots, i, state.t),
    segmentLabel: state.mode === "piecewise" ? `segment ${i} (knots ${i}–${i + 1})` : undefined,
    time,
  };
}

interface LegendKey {
  entry: LegendEntry;
  x: number;
}

/** The legend's keys placed in rows no wider than `width` (each key: its shape, 5 px, its text; 16 px between keys). */
function legendRows(entries: readonly LegendEntry[], width: number, ctx: Pick<Ctx2D, "measureText" | "font" | "save" | "restore">): LegendKey[][] {
  ctx.save();
  ctx.font = LEGEND_FONT;
  const rows: LegendKey[][] = [[]];
  let x = LEGEND_PAD;
  for (const entry of entries) {
    const w = KEY + 5 + ctx.measureText(entry.text).width;
    if (x > LEGEND_PAD && x + w > width - LEGEND_PAD) {
      rows.push([]);
      x = LEGEND_PAD;
    }
    rows[rows.length - 1].push({ entry, x });
    x += w + 16;
  }
  ctx.restore();
  return rows;
}

function drawLegend(ctx: Ctx2D, rows: LegendKey[][], width: number, height: number, palette: Palette): void {
  ctx.save();
  ctx.fillStyle = palette.background;
  ctx.fillRect(0, 0, width, height);
  ctx.font = LEGEND_FONT;
  ctx.textBaseline = "middle";
  ctx.textAlign = "left";
  rows.forEach((row, r) => {
    const cy = LEGEND_PAD + r * LEGEND_ROW + LEGEND_ROW / 2;
    for (const { entry, x } of row) {
      drawKey(ctx, entry.shape, x, cy, palette);
      ctx.fillStyle = palette.textMuted;
      ctx.fillText(entry.text, x + KEY + 5, cy);
    }
  });
  ctx.restore();
}

/** A legend key (14 × 14 px, centred on y) in the legend's own shapes (element/legend.ts). */
function drawKey(ctx: Ctx2D, shape: LegendShape, x: number, y: number, palette: Palette): void {
  ctx.save();
  ctx.beginPath();
  if (shape === "curve" || shape === "cubic" || shape === "septic") {
    ctx.setLineDash(shape === "cubic" ? [3, 2] : shape === "septic" ? [6, 2, 1.5, 2] : []);
    ctx.strokeStyle = shape === "cubic" ? palette.cubic : shape === "septic" ? palette.septic : palette.curve;
    ctx.lineWidth = 2.5;
    ctx.moveTo(x + 1, y);
    ctx.lineTo(x + 13, y);
    ctx.stroke();
  } else {
    ctx.fillStyle = roleColor(palette, shape);
    if (shape === "p") ctx.arc(x + 7, y, 5, 0, 2 * Math.PI);
    else if (shape === "v") ctx.rect(x + 2.5, y - 4.5, 9, 9);
    else {
      ctx.moveTo(x + 7, y - 5.5);
      ctx.lineTo(x + 12.5, y + 5);
      ctx.lineTo(x + 1.5, y + 5);
      ctx.closePath();
    }
    ctx.fill();
  }
  ctx.restore();
}
