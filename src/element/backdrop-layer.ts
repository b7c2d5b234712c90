import { drawBackdrop } from "../view/render-scene";
import type { Palette } from "../view/palette";
import { viewportKey, type Viewport } from "../view/viewport";
import { offscreen } from "./offscreen";
import { isPrinting } from "./print-media";

/**
 * The static layer of the main canvas (background + grid + tick labels), rendered into an
 * offscreen canvas and reused while the view, size, dpr and palette stay the same — so a handle
 * drag redraws only the curve and handles (excalidraw's static/interactive split). None while
 * the page prints: the grid is drawn on the canvas itself then, so a browser that prints a canvas
 * as vector graphics (Chromium) prints its lines and numbers as such.
 */
export class BackdropLayer {
  #canvas: HTMLCanvasElement | null = null;
  #key = "";

  /** The backdrop for `vp` and `palette`, re-rendered only when one of them changed; null while printing. */
  get(vp: Viewport, palette: Palette): HTMLCanvasElement | null {
    if (isPrinting()) return null;
    const key = `${viewportKey(vp)}:${palette.background}:${palette.grid}`;
    if (key === this.#key && this.#canvas) return this.#canvas;
    const target = offscreen(this.#canvas, vp.width, vp.height, vp.dpr);
    if (!target) return null;
    this.#canvas = target.canvas;
    drawBackdrop(target.ctx, vp, palette);
    this.#key = key;
    return this.#canvas;
  }
}
