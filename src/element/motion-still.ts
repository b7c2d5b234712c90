import type { Palette } from "../view/palette";
import { drawMotionBase, drawMotionTop, type MotionPlotModel, type MotionPlotOptions } from "../view/draw-motion-plot";
import { blit, offscreen } from "./offscreen";

/** Past this share of the segments changed, the still layer is rebuilt rather than patched. */
const REBUILD_SHARE = 0.25;

/**
 * The motion plot's still layer, used while a drag or playback runs: the plot without titles and
 * cursor, rendered once into an offscreen canvas. A frame blits it, redraws the x-strips of the
 * segments whose samples changed since (everything inside them, clipped), then draws titles and
 * cursor on top — a long chain's drag changes two segments, so two thin strips, not the whole
 * plot with its thousands of points, are stroked again. Rebuilt when the size, palette, samples
 * per segment or any panel's scale changes, or when many segments changed.
 */
export class MotionStill {
  private canvas: HTMLCanvasElement | null = null;
  private model: MotionPlotModel | null = null;
  private palette: Palette | null = null;
  private size = "";

  /** Draws the plot for `m` on `ctx` (transformed to CSS px) over the still layer; false when there is no canvas. */
  draw(ctx: CanvasRenderingContext2D, o: MotionPlotOptions, m: MotionPlotModel, dpr: number): boolean {
    let changed = this.fits(o, m, dpr) ? changedSegments(this.model!, m) : null;
    if (changed === null || changed.length > REBUILD_SHARE * m.panels[0].pieces.length) {
      if (!this.build(o, m, dpr)) return false;
      changed = [];
    }
    blit(ctx, this.canvas!);
    if (changed.length > 0) {
      const strips = stripsOf(changed, m, o.spline.knots);
      ctx.save();
      ctx.beginPath();
      for (const [a, b] of strips) ctx.rect(a, 0, b - a, o.height);
      ctx.clip();
      drawMotionBase(ctx, o, m, nearStrips(strips, m, o.spline.knots));
      ctx.restore();
    }
    drawMotionTop(ctx, o, m);
    return true;
  }

  /** Forgets the still layer (the plot is drawn in full from now on). */
  drop(): void {
    this.model = null;
    this.palette = null;
    this.size = "";
  }

  private fits(o: MotionPlotOptions, m: MotionPlotModel, dpr: number): boolean {
    return !!this.model && !!this.canvas && this.palette === o.palette && this.size === `${o.width}x${o.height}@${dpr}` && sameFrame(this.model, m);
  }

  private build(o: MotionPlotOptions, m: MotionPlotModel, dpr: number): boolean {
    const target = offscreen(this.canvas, o.width, o.height, dpr);
    if (!target) return false;
    this.canvas = target.canvas;
    drawMotionBase(target.ctx, o, m);
    this.model = m;
    this.palette = o.palette;
    this.size = `${o.width}x${o.height}@${dpr}`;
    return true;
  }

}

/**
 * Whether two models share their frame — t range, samples per segment, segment count and every
 * panel's scale — so that only segments whose samples changed look different.
 */
export function sameFrame(a: MotionPlotModel, b: MotionPlotModel): boolean {
  if (a.layout.time.d0 !== b.layout.time.d0 || a.layout.time.d1 !== b.layout.time.d1) return false;
  if (a.per !== b.per || a.pxPerSegment !== b.pxPerSegment || a.panels.length !== b.panels.length) return false;
  return a.panels.every((p, k) => p.vmax === b.panels[k].vmax && p.step === b.panels[k].step && p.pieces.length === b.panels[k].pieces.length);
}

/** Segments whose samples in `m` differ from those in `still`, in any panel (pieces are reused by value, so identity tells). */
export function changedSegments(still: MotionPlotModel, m: MotionPlotModel): number[] {
  const out: number[] = [];
  for (let i = 0; i < m.panels[0].pieces.length; i++) {
    if (m.panels.some((p, k) => p.pieces[i] !== still.panels[k]?.pieces[i])) out.push(i);
  }
  return out;
}

/** The x-strips (whole px, [left, right]) over segments `changed`, 3 px wider each side for the 2 px lines. */
export function stripsOf(changed: readonly number[], m: MotionPlotModel, knots: readonly { t: number }[]): [number, number][] {
  return changed.map((i) => [Math.floor(m.layout.tToX(knots[i].t) - 3), Math.ceil(m.layout.tToX(knots[i + 1].t) + 3)]);
}

/** Which segments a redraw of `strips` draws: those reaching into a strip or within 3 px of one (a dense plot's envelope joins neighbours). */
export function nearStrips(strips: readonly [number, number][], m: MotionPlotModel, knots: readonly { t: number }[]): (i: number) => boolean {
  return (i) => {
    const a = m.layout.tToX(knots[i].t), b = m.layout.tToX(knots[i + 1].t);
    return strips.some(([s0, s1]) => a <= s1 + 3 && b >= s0 - 3);
  };
}
