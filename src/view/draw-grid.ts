import type { Ctx2D } from "./ctx";
import { drawLabel, uiFont } from "./label";
import { formatTick, niceStep } from "./nice-step";
import type { Palette } from "./palette";
import { MAX_TICKS, tickValues as ticks } from "./ticks";
import { visibleView, type Viewport } from "./viewport";

/** Grid steps (world units) for a viewport: major lines ~100 px apart, minor 4–5 per major. */
export function gridSteps(vp: Viewport): { major: number; minor: number } {
  const major = niceStep(100 / vp.scale, 1);
  const mant = Math.round(major / Math.pow(10, Math.floor(Math.log10(major) + 1e-9)));
  return { major, minor: major / (mant === 2 ? 4 : 5) };
}

/** Most lines of one family (minor or major, x or y) a grid draws; denser grids draw none. */
export const MAX_LINES = MAX_TICKS;

/** Crisp 1 px line position. */
const crisp = (v: number): number => Math.round(v) + 0.5;

function vLines(ctx: Ctx2D, xs: number[], vp: Viewport, color: string): void {
  if (xs.length === 0) return;
  ctx.strokeStyle = color;
  ctx.beginPath();
  for (const x of xs) {
    const sx = crisp(vp.originX + x * vp.scale);
    ctx.moveTo(sx, 0);
    ctx.lineTo(sx, vp.height);
  }
  ctx.stroke();
}

function hLines(ctx: Ctx2D, ys: number[], vp: Viewport, color: string): void {
  if (ys.length === 0) return;
  ctx.strokeStyle = color;
  ctx.beginPath();
  for (const y of ys) {
    const sy = crisp(vp.originY - y * vp.scale);
    ctx.moveTo(0, sy);
    ctx.lineTo(vp.width, sy);
  }
  ctx.stroke();
}

/**
 * Draws the world grid (minor and major lines), the x and y axes through 0 when visible, and
 * tick labels along the axes — pinned to the bottom/left edge when an axis is off-screen. y up.
 * Every loop is bounded (see tickValues): a view too small for its distance from 0 gets no grid
 * lines or labels, only the background (and axes when on-screen), never a hang.
 */
export function drawGrid(ctx: Ctx2D, vp: Viewport, palette: Palette): void {
  const v = visibleView(vp);
  const { major, minor } = gridSteps(vp);
  ctx.save();
  ctx.lineWidth = 1;
  ctx.setLineDash([]);
  if (minor * vp.scale >= 8) {
    const isMinor = (w: number): boolean => Math.abs(w / major - Math.round(w / major)) > 1e-6;
    vLines(ctx, ticks(v.xmin, v.xmax, minor).filter(isMinor), vp, palette.grid);
    hLines(ctx, ticks(v.ymin, v.ymax, minor).filter(isMinor), vp, palette.grid);
  }
  const xs = ticks(v.xmin, v.xmax, major);
  const ys = ticks(v.ymin, v.ymax, major);
  vLines(ctx, xs.filter((x) => Math.abs(x) > major * 1e-6), vp, palette.gridMajor);
  hLines(ctx, ys.filter((y) => Math.abs(y) > major * 1e-6), vp, palette.gridMajor);

  // Axes through 0 when on-screen.
  const ax = vp.originX;
  const ay = vp.originY;
  const xAxisOn = ay >= 0 && ay <= vp.height;
  const yAxisOn = ax >= 0 && ax <= vp.width;
  ctx.strokeStyle = palette.axis;
  ctx.lineWidth = 1.25;
  ctx.beginPath();
  if (xAxisOn) {
    ctx.moveTo(0, crisp(ay));
    ctx.lineTo(vp.width, crisp(ay));
  }
  if (yAxisOn) {
    ctx.moveTo(crisp(ax), 0);
    ctx.lineTo(crisp(ax), vp.height);
  }
  ctx.stroke();

  // Tick labels: x labels under the x axis (or at the bottom edge), y labels left of the y axis
  // (or at the left edge); kept inside the canvas.
  const font = uiFont(11);
  const style = { color: palette.textMuted, halo: palette.background, font };
  const labelY = Math.min(Math.max(xAxisOn ? ay + 4 : vp.height - 16, 4), vp.height - 16);
  for (const x of xs) {
    if (Math.abs(x) < major * 1e-6 && xAxisOn && yAxisOn) continue;
    const sx = vp.originX + x * vp.scale;
    if (sx < 12 || sx > vp.width - 12) continue;
    drawLabel(ctx, formatTick(x, major), sx, labelY, { ...style, align: "center", baseline: "top" });
  }
  const labelX = Math.min(Math.max(yAxisOn ? ax - 5 : 40, 40), vp.width - 4);
  for (const y of ys) {
    if (Math.abs(y) < major * 1e-6) continue;
    const sy = vp.originY - y * vp.scale;
    if (sy < 10 || sy > vp.height - 10) continue;
    drawLabel(ctx, formatTick(y, major), labelX, sy, { ...style, align: "right", baseline: "middle" });
  }
  if (xAxisOn && yAxisOn) {
    drawLabel(ctx, "0", ax - 5, ay + 4, { ...style, align: "right", baseline: "top" });
  }
  ctx.restore();
}
