import { sameKnot, type Knot } from "../core/index";
import { handleKey } from "../model/handles";
import { snapToPixels } from "../view/box";
import { isLiveSprite, liveParts, liveRegion, regionSelection, stillSelection, type LiveParts } from "../view/render-region";
import type { Palette } from "../view/palette";
import { renderScene, scenePieces, type Scene } from "../view/render-scene";
import { viewportKey } from "../view/viewport";
import { blit, offscreen } from "./offscreen";

/** Side of the scratch canvas the drag's drawing is first run on (CSS px). */
const WARM_PX = 300;

/**
 * The still layer of a long chain's drag (see render-region.ts): everything but the dragged
 * knot's parts, rendered once into an offscreen canvas — ahead of the press (prepare) or when
 * the drag starts — and kept after it for the next press; each frame of the drag blits it and
 * redraws the small region the moving parts cover. Rebuilt whenever anything it shows
 * changes: the view, size, palette, cubic overlay, the dragged knot, any other knot (by value),
 * or any still handle's label, lock or presence. Only for scenes without overlays or legend.
 */
export class StillLayer {
  #canvas: HTMLCanvasElement | null = null;
  #key = "";
  #knots: readonly Knot[] = [];
  #palette: Palette | null = null;
  #live: LiveParts | null = null;
  #preparedKnot: number | null = null;
  /** Whether one layered frame has been drawn unseen, so the drag's code is compiled (see prepare). */
  #warmed = false;
  /** Still layers built so far, and frames drawn over one (for tests). */
  builds = 0;
  frames = 0;

  /**
   * Draws `scene` on `ctx` (already transformed to CSS px) with knot `knot`'s parts live —
   * building the still layer for it when needed — or, for `knot` null, with the live knot of the
   * layer there is, if it was drawn over (a drag's, not one prepared or released) and still fits
   * the scene. Returns false when it drew nothing (no `knot` and no such layer, `knot` undefined,
   * or no canvas): then the caller renders in full.
   * The picture equals renderScene(ctx, scene) up to anti-aliasing at redrawn edges.
   */
  draw(ctx: CanvasRenderingContext2D, scene: Scene, knot: number | null | undefined): boolean {
    if (knot === undefined || (scene.overlays?.length ?? 0) > 0) return false;
    const pieces = scenePieces(scene);
    const vp = scene.viewport;
    let still: HTMLCanvasElement | null;
    if (knot === null) {
      if (!this.#live || this.prepared !== null) return false;
      still = this.#fits(scene, this.#live) ? this.#canvas : null;
    } else {
      still = this.#ensure(scene, liveParts(knot, pieces.quintic.length));
      this.#preparedKnot = null;
    }
    const live = this.#live;
    if (!still || !live) return false;
    blit(ctx, still);
    this.frames++;
    const region = snapToPixels(liveRegion(scene, pieces, live), vp.width, vp.height, vp.dpr);
    if (!region) return true;
    ctx.save();
    ctx.beginPath();
    ctx.rect(region.x0, region.y0, region.x1 - region.x0, region.y1 - region.y0);
    ctx.clip();
    renderScene(ctx, scene, regionSelection(scene, pieces, live, region));
    ctx.restore();
    return true;
  }

  /**
   * Builds the still layer for knot `knot`'s parts ahead of a press on them, drawing nothing:
   * draw(…, knot) then finds it ready if nothing it shows changed meanwhile. Until then frames
   * without a pressed knot don't use it.
   */
  prepare(scene: Scene, knot: number): void {
    if ((scene.overlays?.length ?? 0) > 0) return;
    if (!this.#ensure(scene, liveParts(knot, scenePieces(scene).quintic.length))) return;
    this.#preparedKnot = knot;
    if (!this.#warmed) {
      // Once per layer (one per applet): one layered frame drawn where no one sees it, so the code a drag runs is
      // compiled now and not in the page's first drag. The scratch canvas is as large as a
      // GPU-backed one (a tiny canvas is kept in software, and copying the layer onto it would
      // read the layer back from the GPU).
      this.#warmed = true;
      const scratch = offscreen(null, WARM_PX, WARM_PX, 1);
      try {
        if (scratch && this.draw(scratch.ctx, scene, knot)) this.frames--;
      } finally {
        this.#preparedKnot = knot;
      }
    }
  }

  /**
   * Stops drawing over the layer (frames without a pressed knot render in full again) but keeps
   * it, as if prepared for its knot: a press there finds it ready if it still fits.
   */
  release(): void {
    if (this.#live) this.#preparedKnot = this.#live.knot;
  }

  /** The knot of a layer built ahead of a press or released (see prepare, release) and not drawn over since; else null. */
  get prepared(): number | null {
    return this.#preparedKnot;
  }

  /** Whether a still layer is held that the frames on screen are drawn over (until release or drop). */
  get holding(): boolean {
    return this.#live !== null && this.prepared === null;
  }

  /** Forgets the still layer: the next press builds a fresh one (the canvas is kept for it). */
  drop(): void {
    this.#key = "";
    this.#knots = [];
    this.#palette = null;
    this.#live = null;
    this.#preparedKnot = null;
  }

  /** Forgets the still layer and lets its canvas go (none will be used for a while). */
  free(): void {
    this.drop();
    this.#canvas = null;
  }

  /** Whether the layer built for `live` shows exactly the still part of `scene`. */
  #fits(scene: Scene, live: LiveParts): boolean {
    return !!this.#canvas && this.#palette === scene.palette && this.#key === this.#keyOf(scene, live) && this.#sameStillKnots(scene.spline.knots, live);
  }

  #ensure(scene: Scene, live: LiveParts): HTMLCanvasElement | null {
    if (this.#live && this.#fits(scene, live)) return this.#canvas;
    this.drop();
    const vp = scene.viewport;
    const target = offscreen(this.#canvas, vp.width, vp.height, vp.dpr);
    if (!target) return null;
    this.#canvas = target.canvas;
    renderScene(target.ctx, scene, stillSelection(live));
    this.#key = this.#keyOf(scene, live);
    this.#palette = scene.palette;
    this.#knots = scene.spline.knots;
    this.#live = live;
    this.builds++;
    return this.#canvas;
  }

  /** Everything the still layer depends on but the knots and the palette: view, layers, live knot, still handles. */
  #keyOf(scene: Scene, live: LiveParts): string {
    const vp = scene.viewport;
    let sprites = "";
    for (const s of scene.handles) if (!isLiveSprite(s, live)) sprites += `${handleKey(s.id)}${s.label ? `=${s.label}` : ""}${s.locked ? "!" : ""},`;
    return [viewportKey(vp), scene.cubic !== null, scene.piecewise, live.knot, live.segTo, sprites].join("|");
  }

  #sameStillKnots(knots: readonly Knot[], live: LiveParts): boolean {
    if (knots.length !== this.#knots.length) return false;
    for (let i = 0; i < knots.length; i++) if (i !== live.knot && knots[i] !== this.#knots[i] && !sameKnot(knots[i], this.#knots[i])) return false;
    return true;
  }
}
