import type { Ctx2D } from "./ctx";
import { drawLabel, uiFont } from "./label";
import type { Palette } from "./palette";

/** A linear map between a data interval [d0, d1] and a pixel interval (either may be reversed). */
export interface LinearMap {
  readonly d0: number;
  readonly d1: number;
  /** Data → px. */
  toPx(d: number): number;
  /** Px → data. */
  fromPx(p: number): number;
}

/** The linear map taking d0 → p0 and d1 → p1 (a zero-width data interval is widened by 1). */
export function linearMap(d0: number, d1: number, p0: number, p1: number): LinearMap {
  const dd = d1 - d0 !== 0 && Number.isFinite(d1 - d0) ? d1 - d0 : 1;
  const dp = p1 - p0;
  return {
    d0,
    d1: d0 + dd,
    toPx: (d) => p0 + ((d - d0) / dd) * dp,
    fromPx: (p) => (dp === 0 ? d0 : d0 + ((p - p0) / dp) * dd),
  };
}

/** Plot rectangle in CSS px. */
export interface PlotRect {
  readonly left: number;
  readonly top: number;
  readonly right: number;
  readonly bottom: number;
}

/** Fills the whole panel with the background colour. */
export function clearPanel(ctx: Ctx2D, width: number, height: number, palette: Palette): void {
  ctx.save();
  ctx.globalAlpha = 1;
  ctx.fillStyle = palette.background;
  ctx.fillRect(0, 0, width, height);
  ctx.restore();
}

/** Horizontal gridlines at data values `ys` (labelled at the left) and vertical ones at `xs`. */
export function drawPlotGrid(
  ctx: Ctx2D,
  rect: PlotRect,
  x: LinearMap,
  y: LinearMap,
  xs: readonly { v: number; label?: string }[],
  ys: readonly { v: number; label?: string; strong?: boolean }[],
  palette: Palette,
): void {
  ctx.save();
  ctx.setLineDash([]);
  ctx.lineWidth = 1;
  const font = uiFont(11);
  for (const g of ys) {
    const py = Math.round(y.toPx(g.v)) + 0.5;
    if (!Number.isFinite(py)) continue;
    ctx.strokeStyle = g.strong ? palette.axis : palette.gridMajor;
    ctx.beginPath();
    ctx.moveTo(rect.left, py);
    ctx.lineTo(rect.right, py);
    ctx.stroke();
    if (g.label) drawLabel(ctx, g.label, rect.left - 5, py, { color: palette.textMuted, halo: palette.background, font, align: "right", baseline: "middle" });
  }
  for (const g of xs) {
    const px = Math.round(x.toPx(g.v)) + 0.5;
    if (!Number.isFinite(px)) continue;
    ctx.strokeStyle = palette.gridMajor;
    ctx.beginPath();
    ctx.moveTo(px, rect.top);
    ctx.lineTo(px, rect.bottom);
    ctx.stroke();
    if (g.label) drawLabel(ctx, g.label, px, rect.bottom + 4, { color: palette.textMuted, halo: palette.background, font, align: "center", baseline: "top" });
  }
  ctx.restore();
}
