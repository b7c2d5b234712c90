/**
 * An offscreen canvas of width × height CSS px at `dpr` (reusing `canvas` when given, resized
 * only when its size changed, which also clears it) and its 2D context transformed to CSS px;
 * null where no 2D context is to be had.
 */
export function offscreen(canvas: HTMLCanvasElement | null, width: number, height: number, dpr: number): { canvas: HTMLCanvasElement; ctx: CanvasRenderingContext2D } | null {
  const c = canvas ?? document.createElement("canvas");
  const w = Math.max(1, Math.round(width * dpr));
  const h = Math.max(1, Math.round(height * dpr));
  if (c.width !== w) c.width = w;
  if (c.height !== h) c.height = h;
  const ctx = c.getContext("2d");
  if (!ctx) return null;
  ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
  return { canvas: c, ctx };
}

/** Copies `source` onto `ctx`'s canvas pixel for pixel (no resampling at a fractional dpr), top left. */
export function blit(ctx: CanvasRenderingContext2D, source: HTMLCanvasElement): void {
  ctx.save();
  ctx.setTransform(1, 0, 0, 1, 0, 0);
  ctx.drawImage(source, 0, 0);
  ctx.restore();
}
