import type { Palette } from "../view/palette";
import { drawMotionBase, drawMotionTop, type MotionPlotModel, type MotionPlotOptions } from "../view/draw-motion-plot";
import { sizeKey } from "../view/viewport";
import { blit, offscreen } from "./offscreen";

/** Past this share of the segments changed, the still layer is rebuilt rather than patched. */
const REBUILD_SHARE = 0.25;

/**
 * The motion plot's still layer: the plot without titles and cursor, rendered into an offscreen
 * canvas. A frame blits it, redraws the x-strips of the segments whose samples changed since
 * (everything inside them, clipped), then draws titles and cursor on top — a long chain's drag
 * changes two segments, so two thin strips, not the whole plot with its thousands of points, are
 * stroked again. A panel whose scale changed is repainted into the layer on its own (a drag's
 * growing scales outgrow one panel at a time); the whole layer is rebuilt when the size,
 * palette, t range or sampling changes, or when many segments changed. Kept at rest too, so a
 * drag's first frame finds it built.
 */
export class MotionStill {
  #canvas: HTMLCanvasElement | null = null;
  #model: MotionPlotModel | null = null;
  #palette: Palette | null = null;
  #size = "";
  /** Whether a panel was repainted since the build (the layer then equals a build only up to anti-aliasing). */
  #patched = false;
  /** Whether the drawing a drag does over the layer has been run once, unseen (see build). */
  #warmed = false;
  /** Layers built and panels repainted so far (for tests). */
  builds = 0;
  repaints = 0;

  /**
   * Draws the plot for `m` on `ctx` (transformed to CSS px) over the still layer; false when there
   * is no canvas. `exact` (at rest): the picture is a full render's, so a layer that differs
   * from `m` in any way is rebuilt rather than patched.
   */
  draw(ctx: CanvasRenderingContext2D, o: MotionPlotOptions, m: MotionPlotModel, dpr: number, exact = false): boolean {
    const rescaled = this.#fits(o, dpr) ? rescaledPanels(this.#model!, m) : null;
    let changed = rescaled && changedSegments(this.#model!, m);
    const rebuild =
      rescaled === null || changed!.length > REBUILD_SHARE * m.panels[0].pieces.length || (exact && (this.#patched || rescaled.length > 0 || changed!.length > 0));
    if (rebuild) {
      if (!this.#build(o, m, dpr)) return false;
      changed = [];
    } else if (rescaled.length > 0) {
      this.#repaint(o, m, dpr, rescaled);
      changed = changedSegments(this.#model!, m);
    }
    blit(ctx, this.#canvas!);
    if (changed!.length > 0) {
      const strips = stripsOf(changed!, m, o.spline.knots);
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
    this.#model = null;
    this.#palette = null;
    this.#size = "";
  }

  #fits(o: MotionPlotOptions, dpr: number): boolean {
    return !!this.#model && !!this.#canvas && this.#palette === o.palette && this.#size === sizeKey(o.width, o.height, dpr);
  }

  #build(o: MotionPlotOptions, m: MotionPlotModel, dpr: number): boolean {
    const target = offscreen(this.#canvas, o.width, o.height, dpr);
    if (!target) return false;
    this.#canvas = target.canvas;
    drawMotionBase(target.ctx, o, m);
    this.#model = m;
    this.#palette = o.palette;
    this.#size = sizeKey(o.width, o.height, dpr);
    this.#patched = false;
    this.builds++;
    if (!this.#warmed && m.panels[0].pieces.length * REBUILD_SHARE >= 2) {
      // Once per layer (one per applet), for a chain long enough to be patched in strips: the drawing a drag's
      // frames do over the layer (strips, a panel on its own), done where no one sees it
      // (1 × 1 px) in a task of its own, so it is compiled before the first drag.
      this.#warmed = true;
      setTimeout(() => {
        const scratch = offscreen(null, 1, 1, 1);
        if (!scratch) return;
        drawMotionBase(scratch.ctx, o, m, nearStrips(stripsOf([0], m, o.spline.knots), m, o.spline.knots));
        drawMotionBase(scratch.ctx, o, m, undefined, (k) => k === 0);
      }, 0);
    }
    return true;
  }

  /** Paints panels `ks` of `m` into the layer, each within its band (see panelBand); the rest stays as it was. */
  #repaint(o: MotionPlotOptions, m: MotionPlotModel, dpr: number, ks: readonly number[]): void {
    const ctx = this.#canvas!.getContext("2d")!;
    ctx.save();
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    ctx.beginPath();
    for (const k of ks) {
      const [y0, y1] = panelBand(m, k, o.height);
      ctx.rect(0, y0, o.width, y1 - y0);
    }
    ctx.clip();
    drawMotionBase(ctx, o, m, undefined, (k) => ks.includes(k));
    ctx.restore();
    const old = this.#model!;
    this.#model = { ...old, panels: old.panels.map((p, k) => (ks.includes(k) ? m.panels[k] : p)) };
    this.#patched = true;
    this.repaints += ks.length;
  }
}

/**
 * The horizontal band (CSS px, [top, bottom]) that holds everything panel k draws in the base
 * layer — frame, knot lines, scale labels with their halos, 2 px lines — and nothing another
 * panel draws: half of the 8 px gap on each side; the last panel's reaches the canvas bottom,
 * where the t labels (redrawn with it) sit.
 */
export function panelBand(m: MotionPlotModel, k: number, height: number): [number, number] {
  const P = m.layout.panels;
  const top = k === 0 ? 0 : (P[k - 1].bottom + P[k].top) / 2;
  const bottom = k === P.length - 1 ? height : (P[k].bottom + P[k + 1].top) / 2;
  return [Math.round(top), Math.round(bottom)];
}

/**
 * The panels whose scale differs between `a` and `b`, when the two share everything else of
 * their frame (t range, samples per segment, segment count); null when they don't.
 */
export function rescaledPanels(a: MotionPlotModel, b: MotionPlotModel): number[] | null {
  if (a.layout.time.d0 !== b.layout.time.d0 || a.layout.time.d1 !== b.layout.time.d1) return null;
  if (a.per !== b.per || a.pxPerSegment !== b.pxPerSegment || a.panels.length !== b.panels.length) return null;
  if (a.panels.some((p, k) => p.pieces.length !== b.panels[k].pieces.length || p.rect.top !== b.panels[k].rect.top || p.rect.bottom !== b.panels[k].rect.bottom)) return null;
  // a comparison curve turned on or off, or recoloured (the theme): a new layer
  if (a.panels.some((p, k) => p.extra.length !== b.panels[k].extra.length || p.extra.some((e, j) => e.color !== b.panels[k].extra[j].color))) return null;
  const out: number[] = [];
  a.panels.forEach((p, k) => {
    if (p.vmax !== b.panels[k].vmax || p.step !== b.panels[k].step) out.push(k);
  });
  return out;
}

/** Segments whose samples in `m` differ from those in `still`, in any panel (pieces are reused by value, so identity tells). */
export function changedSegments(still: MotionPlotModel, m: MotionPlotModel): number[] {
  const out: number[] = [];
  for (let i = 0; i < m.panels[0].pieces.length; i++) {
    if (m.panels.some((p, k) => p.pieces[i] !== still.panels[k]?.pieces[i] || p.extra.some((e, j) => e.pieces[i] !== still.panels[k]?.extra[j]?.pieces[i]))) out.push(i);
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
