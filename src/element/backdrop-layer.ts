import { drawBackdrop } from "../view/render-scene";
import type { Palette } from "../view/palette";
import type { Viewport } from "../view/viewport";

/**
 * The static layer of the main canvas (background + grid + tick labels), rendered into an
 * offscreen canvas and reused while the view, size, dpr and palette stay the same — so a handle
 * drag redraws only the curve and handles (excalidraw's static/interactive split).
 */
export class BackdropLayer {
  private canvas: HTMLCanvasElement | null = null;
  private key = "";

  /** The backdrop for `vp` and `palette`, re-rendered only when one of them changed. */
  get(vp: Viewport, palette: Palette): HTMLCanvasElement | null {
    const key = `${vp.width}x${vp.height}@${vp.dpr}:${vp.scale}:${vp.originX}:${vp.originY}:${palette.background}:${palette.grid}`;
    if (key === this.key && this.canvas) return this.canvas;
    this.canvas ??= document.createElement("canvas");
    const w = Math.max(1, Math.round(vp.width * vp.dpr));
    const h = Math.max(1, Math.round(vp.height * vp.dpr));
    if (this.canvas.width !== w) this.canvas.width = w;
    if (this.canvas.height !== h) this.canvas.height = h;
    const ctx = this.canvas.getContext("2d");
    if (!ctx) return null;
    ctx.setTransform(vp.dpr, 0, 0, vp.dpr, 0, 0);
    drawBackdrop(ctx, vp, palette);
    this.key = key;
    return this.canvas;
  }
}
