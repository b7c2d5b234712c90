import { figureParts, type FigureSpec } from "../view/figure";

/** Largest side of an exported PNG in device px (larger canvases fail in some browsers). */
export const MAX_PNG_SIDE = 8192;
/** Largest exported PNG in device px (Safari's canvas area limit is 4096 × 4096). */
export const MAX_PNG_AREA = 4096 * 4096;

/** The figure's size in CSS px (figureParts with a measuring context), for the dialog's size readout. */
export function figureSize(spec: FigureSpec): { width: number; height: number } {
  const ctx = document.createElement("canvas").getContext("2d");
  if (!ctx) return { width: 0, height: 0 };
  const { width, height } = figureParts(spec, ctx);
  return { width, height };
}

/** Whether a width × height CSS px figure fits a PNG at `scale` (MAX_PNG_SIDE, MAX_PNG_AREA). */
export function pngFits(width: number, height: number, scale: number): boolean {
  const w = Math.round(width * scale), h = Math.round(height * scale);
  return w <= MAX_PNG_SIDE && h <= MAX_PNG_SIDE && w * h <= MAX_PNG_AREA;
}

/**
 * The figure (figureParts: the stage, and as asked the legend and basis plot) as a PNG of
 * round(width × scale) × round(height × scale) device px: each part drawn on one canvas at `scale`
 * device px per CSS px, clipped to its rectangle. Null when the
 * browser gives no canvas or no PNG.
 */
export function figurePng(spec: FigureSpec, scale: number): Promise<Blob | null> {
  const canvas = document.createElement("canvas");
  const ctx = canvas.getContext("2d");
  if (!ctx) return Promise.resolve(null);
  const { width, height, parts } = figureParts(spec, ctx);
  canvas.width = Math.round(width * scale);
  canvas.height = Math.round(height * scale);
  ctx.setTransform(scale, 0, 0, scale, 0, 0);
  for (const part of parts) {
    ctx.save();
    ctx.translate(part.x, part.y);
    ctx.beginPath();
    ctx.rect(0, 0, part.width, part.height);
    ctx.clip();
    part.draw(ctx);
    ctx.restore();
  }
  return new Promise((resolve) => canvas.toBlob(resolve, "image/png"));
}
