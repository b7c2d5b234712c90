import type { HandleId } from "../model/state";
import { renderScene, type Scene } from "../view/render-scene";
import { SegmentSampler } from "../view/segment-pieces";
import { LABEL_POSITIONS_MAX } from "../view/stage-model";
import { BackdropLayer } from "./backdrop-layer";
import { StillLayer } from "./still-layer";

/**
 * From this many knots a chain drag draws over a still layer. Beyond LABEL_POSITIONS_MAX handles
 * only hovered, focused and dragged handles carry labels, which the still layer never holds.
 */
const STILL_LAYER_KNOTS = LABEL_POSITIONS_MAX / 3 + 1;
/** Quiet time after a drag before the stage is redrawn in full (see settle), ms. */
const STAGE_SETTLE_MS = 400;
/** How long the pointer rests on a long chain's handle before its still layer is built (ms). */
const PREPARE_STILL_MS = 100;

/** The pointer as the stage renderer needs it: the handle pressed or dragged, the one hovered, and whether a gesture is under way. */
export interface StagePointer {
  readonly pressed: HandleId | null;
  readonly hovered: HandleId | null;
  readonly idle: boolean;
}

/** What the renderer asks of the element. */
export interface StageHost {
  /** Asks for a frame (the element's scheduler). */
  requestFrame(): void;
  /** The stage canvas's 2D context in CSS px, or null while it has no size. */
  context(): CanvasRenderingContext2D | null;
  /** The pointer now. */
  pointer(): StagePointer;
  /** The scene as a drag of `handle` will see it (the handle focused), for a still layer built ahead of the press; null when `handle` is gone. */
  sceneAhead(handle: HandleId): Scene | null;
}

/** A scene without the parts the renderer keeps between frames (backdrop and sampled curves). */
export type SceneParts = Omit<Scene, "backdrop" | "pieces">;

/**
 * The one owner of the main canvas's caches and their timers: the backdrop (grid) layer, the
 * per-segment samplers of both curves, the long chain's still layer with its warm-up, the timer
 * that builds that layer while the pointer rests on a handle and the one that settles the picture
 * after a drag, and the counters tests read. The element hands it a scene each frame.
 */
export class StageRenderer {
  readonly #backdrop = new BackdropLayer();
  readonly #still = new StillLayer();
  readonly #quinticPieces = new SegmentSampler();
  readonly #cubicPieces = new SegmentSampler();
  #settleTimer: ReturnType<typeof setTimeout> | undefined;
  #prepareTimer: ReturnType<typeof setTimeout> | undefined;

  constructor(private readonly host: StageHost) {}

  /** `parts` completed with the cached backdrop and curve pieces for its viewport. */
  compose(parts: SceneParts): Scene {
    const vp = parts.viewport;
    return {
      ...parts,
      backdrop: this.#backdrop.get(vp, parts.palette),
      pieces: { quintic: this.#quinticPieces.pieces(parts.spline, vp), cubic: parts.cubic && this.#cubicPieces.pieces(parts.cubic, vp) },
    };
  }

  /**
   * Draws `scene` on `ctx`: over the still layer while a long chain's knot is pressed or dragged
   * (and after, until the picture settles), else in full. Builds the layer ahead of a press when
   * the pointer rests on a handle.
   */
  draw(ctx: CanvasRenderingContext2D, scene: Scene): void {
    const pointer = this.host.pointer();
    const pressed = this.#pressedChainKnot(scene, pointer);
    if (!this.#still.draw(ctx, scene, pressed)) {
      // Forget a drag's layer, but keep one built ahead of a press (it is checked at the press);
      // where no layer may be used (segment mode, a short chain, overlays), free its memory.
      if (pressed === undefined && pointer.idle) this.#still.free();
      else if (this.#still.prepared === null || pressed === undefined) this.#still.drop();
      renderScene(ctx, scene);
    } else if (pressed === null) {
      this.#settle();
    }
    if (pressed === null) this.#prepareSoon(pointer);
  }

  /** A gesture ended: a press that never moved drew over the still layer and asks for no frame, so settle the picture too. */
  gestureEnded(): void {
    if (this.#still.holding && this.#settleTimer === undefined) this.#settle();
  }

  /** For flush(): at rest, a picture waiting to settle is settled now. */
  settleIfDue(): void {
    if (this.#settleTimer !== undefined && this.host.pointer().idle) this.#settleNow();
  }

  /** Stops both timers (the element is disconnected). */
  stop(): void {
    clearTimeout(this.#settleTimer);
    this.#settleTimer = undefined;
    clearTimeout(this.#prepareTimer);
    this.#prepareTimer = undefined;
  }

  /** Frames drawn over a still layer and still layers built so far (for tests). */
  get stats(): { layered: number; stillBuilds: number } {
    return { layered: this.#still.frames, stillBuilds: this.#still.builds };
  }

  /**
   * For StillLayer.draw: the knot of the chain handle pressed or being dragged; null when a still
   * layer may be used but no chain handle is pressed (a drag's layer is then reused while it
   * still fits and until the picture settles: the frame that ends a drag, a cursor moving; a
   * layer prepared ahead of a press is not); undefined when none may be (segment mode, fewer
   * than STILL_LAYER_KNOTS knots, overlays shown).
   */
  #pressedChainKnot(scene: Scene, pointer: StagePointer): number | null | undefined {
    if (!scene.piecewise || scene.spline.knots.length < STILL_LAYER_KNOTS) return undefined;
    if ((scene.overlays?.length ?? 0) > 0) return undefined;
    const d = pointer.pressed;
    return d && d.path === undefined ? d.knot : null;
  }

  /**
   * The pointer rests on a long chain's handle: build the still layer for its knot in a timer
   * task PREPARE_STILL_MS later, if it is still there, so that a press finds it ready instead of
   * spending its first frame on it (a layer that still fits costs nothing). Touch has no hover:
   * there the press builds it.
   */
  #prepareSoon(pointer: StagePointer): void {
    const h = pointer.hovered;
    if (!h || h.path !== undefined || !pointer.idle) return;
    clearTimeout(this.#prepareTimer);
    this.#prepareTimer = setTimeout(() => {
      this.#prepareTimer = undefined;
      const now = this.host.pointer();
      const ctx = this.host.context();
      if (!now.hovered || now.hovered.knot !== h.knot || now.hovered.path !== undefined || !now.idle || !ctx) return;
      // The scene as the drag will see it: drag-start focuses the handle it moves. (The press
      // frame sees no handle focused, the stage having taken the focus, which for the layer's
      // key is the same: the focus is on this knot's own handle either way.)
      const scene = this.host.sceneAhead(now.hovered);
      if (scene && this.#pressedChainKnot(scene, { ...now, pressed: null }) === null) this.#still.prepare(scene, h.knot);
    }, PREPARE_STILL_MS);
  }

  /**
   * A frame after a drag reused its still layer (cheap, so the drag's last frame is quick): once
   * things are quiet, redraw in full, so the picture at rest never depends on how it was reached
   * (the layered one may differ from it in anti-aliasing at redrawn edges).
   */
  #settle(): void {
    clearTimeout(this.#settleTimer);
    this.#settleTimer = setTimeout(() => {
      if (this.host.pointer().idle) this.#settleNow();
      else this.#settleTimer = undefined;
    }, STAGE_SETTLE_MS);
  }

  #settleNow(): void {
    clearTimeout(this.#settleTimer);
    this.#settleTimer = undefined;
    // Drawn in full from now on; the layer is kept for the next press on the same knot.
    this.#still.release();
    this.host.requestFrame();
  }
}
