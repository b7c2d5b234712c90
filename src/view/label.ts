import type { Ctx2D } from "./ctx";
import { clampPx, isFinitePoint } from "./safe";

/** The UI font stack at a size in CSS px. */
export function uiFont(px = 12, weight = ""): string {
  return `${weight ? weight + " " : ""}${px}px system-ui, -apple-system, "Segoe UI", Roboto, sans-serif`;
}

/** Options for {@link drawLabel}. */
export interface LabelStyle {
  color: string;
  /** Stroked behind the text so it stays readable over lines (usually the background colour). */
  halo: string;
  /** A canvas font (see uiFont). */
  font: string;
  /** Default "left". */
  align?: CanvasTextAlign;
  baseline: CanvasTextBaseline;
}

/** Draws `text` at (x, y) CSS px with a 3 px halo; skips non-finite positions. */
export function drawLabel(ctx: Ctx2D, text: string, x: number, y: number, style: LabelStyle): void {
  if (!text || !isFinitePoint(x, y)) return;
  const cx = clampPx(x);
  const cy = clampPx(y);
  ctx.save();
  ctx.font = style.font;
  ctx.textAlign = style.align ?? "left";
  ctx.textBaseline = style.baseline;
  ctx.lineJoin = "round";
  ctx.lineWidth = 3;
  ctx.strokeStyle = style.halo;
  ctx.strokeText(text, cx, cy);
  ctx.fillStyle = style.color;
  ctx.fillText(text, cx, cy);
  ctx.restore();
}
