import { boxAround, boxOfPoints, intersects, outset, union, type Box } from "./box";
import { HANDLE_RADIUS, labelPlacement, type HandleSprite } from "./draw-handles";
import type { SceneSelection, Scene, ScenePieces } from "./render-scene";
import { toScreen } from "./viewport";

/**
 * Drawing a long chain while one knot is dragged, in two layers (a dirty-rectangle scheme): a
 * still layer holds everything that does not move, and each frame redraws only the region the
 * moving parts cover — and, inside it, every still element that touches it, in the usual order,
 * so the picture equals a full render of the scene.
 *
 * The moving ("live") parts while knot k is dragged: segments k − 1 and k (the only ones whose
 * knots change), k's tick, k's handles, any hovered, focused or dragged handle, and the cursor.
 */
export interface LiveParts {
  /** The dragged knot. */
  readonly knot: number;
  /** Live segments are [segFrom, segTo). */
  readonly segFrom: number;
  readonly segTo: number;
}

/** The live parts of a chain of `segments` segments while knot `knot` is dragged. */
export function liveParts(knot: number, segments: number): LiveParts {
  return { knot, segFrom: Math.max(0, knot - 1), segTo: Math.min(segments, knot + 1) };
}

/** Whether sprite `s` belongs to the live parts: knot k's own handles, or hovered, focused or dragged. */
export function isLiveSprite(s: HandleSprite, live: LiveParts): boolean {
  return (s.id.knot === live.knot && s.id.path === undefined) || !!(s.hovered || s.focused || s.active);
}

/** What the still layer shows: the scene without its live parts and without the cursor. */
export function stillSelection(live: LiveParts): SceneSelection {
  return {
    segment: (i) => i < live.segFrom || i >= live.segTo,
    tick: (i) => i !== live.knot,
    sprite: (s) => !isLiveSprite(s, live),
    cursor: false,
  };
}

/** Stroke half-widths plus anti-aliasing, px: quintic 3 px wide, cubic 1.75 px, ticks 11 px long with round caps. */
const CURVE_MARGIN = 3;
const CUBIC_MARGIN = 2.5;
const TICK_REACH = 13;
/** A handle's reach from its centre: grown radius (+25 %), halo (+7), focus ring and lock mark. */
const SPRITE_REACH = HANDLE_RADIUS * 1.25 + 10;
/** Arrow shafts 2 px and heads 9 px long and 8 px wide. */
const ARROW_MARGIN = 6;
/** The cursor's ring: radius 9, a 5 px halo stroke. */
const CURSOR_REACH = 13;

/** The box a sprite can paint: shape, halo, rings, its arrow and its label (labels estimated at 8 px a character). */
export function spriteBox(s: HandleSprite): Box | null {
  let b = boxAround(s.screen[0], s.screen[1], SPRITE_REACH);
  if (s.from) b = union(b, outset(boxOfPoints([s.from[0], s.from[1], s.screen[0], s.screen[1]]), ARROW_MARGIN));
  if (s.label) {
    const l = labelPlacement(s);
    // Stacked labels move down by 14 px a step (up to 8 steps), see drawHandles.
    const w = 8 * s.label.length + 6;
    b = union(b, { x0: l.x - w, y0: l.y - 20, x1: l.x + w, y1: l.y + 20 + 8 * 14 });
  }
  return b;
}

function pieceBox(pieces: ScenePieces, i: number): Box | null {
  const q = outset(pieces.quintic[i]?.box ?? null, CURVE_MARGIN);
  const c = pieces.cubic ? outset(pieces.cubic[i]?.box ?? null, CUBIC_MARGIN) : null;
  return union(q, c);
}

function tickBox(scene: Scene, i: number): Box | null {
  const k = scene.spline.knots[i];
  if (!scene.piecewise || !k || i === 0 || i === scene.spline.knots.length - 1) return null;
  const [x, y] = toScreen(scene.viewport, k.p);
  return boxAround(x, y, TICK_REACH);
}

function cursorBox(scene: Scene): Box | null {
  const t = scene.cursorT;
  if (t === null || !Number.isFinite(t)) return null;
  const vp = scene.viewport;
  const c = scene.spline.point(t);
  const [x, y] = toScreen(vp, c);
  let b = boxAround(x, y, CURSOR_REACH);
  if (scene.cursorVectors) {
    for (const order of [1, 2]) {
      const d = scene.spline.derivative(t, order);
      const tip = toScreen(vp, [c[0] + d[0], c[1] + d[1]]);
      b = union(b, outset(boxOfPoints([x, y, tip[0], tip[1]]), ARROW_MARGIN));
    }
  }
  return b;
}

/** The box the live parts paint this frame (CSS px, not yet snapped to pixels); null when nothing shows. */
export function liveRegion(scene: Scene, pieces: ScenePieces, live: LiveParts): Box | null {
  let b: Box | null = null;
  for (let i = live.segFrom; i < live.segTo; i++) b = union(b, pieceBox(pieces, i));
  b = union(b, tickBox(scene, live.knot));
  for (const s of scene.handles) if (isLiveSprite(s, live)) b = union(b, spriteBox(s));
  return union(b, cursorBox(scene));
}

/**
 * What is redrawn inside `region`: the live parts and every still segment, tick and handle that
 * touches it (the caller clips to the region, so the rest of them stays as the still layer has it).
 */
export function regionSelection(scene: Scene, pieces: ScenePieces, live: LiveParts, region: Box): SceneSelection {
  const isLiveSegment = (i: number): boolean => i >= live.segFrom && i < live.segTo;
  return {
    segment: (i) => isLiveSegment(i) || intersects(pieceBox(pieces, i), region),
    tick: (i) => i === live.knot || intersects(tickBox(scene, i), region),
    sprite: (s) => isLiveSprite(s, live) || intersects(spriteBox(s), region),
    cursor: true,
  };
}
