import type { DoubleClickCurve } from "./double-click";
import { nearestT } from "./nearest-t";
import type { Vec2 } from "./types";

/** A press within this many CSS px of the t cursor's marker (and nearer it than any handle) takes the marker. */
export const CURSOR_HIT_RADIUS = 18;

/**
 * Where a dragged t cursor goes: the t of the curve point nearest `pos` (CSS px; `toScreen` maps
 * world to CSS px) on the segment of `t` and its two neighbours, so the marker slides along the
 * curve (it does not jump to a far part that passes near, and a long chain costs three segments
 * per move). nearestT per segment: 48 samples, then golden-section refinement. `t` itself when
 * nothing is finite.
 */
export function scrubCursorT(curve: DoubleClickCurve, toScreen: (p: Vec2) => Vec2, pos: Vec2, t: number): number {
  const knots = curve.knots;
  const i = curve.segmentIndex(t);
  let best: { t: number; distance: number } | null = null;
  for (let k = Math.max(0, i - 1); k <= Math.min(knots.length - 2, i + 1); k++) {
    const hit = nearestT((u) => toScreen(curve.point(u)), knots[k].t, knots[k + 1].t, pos, 48);
    if (hit && (!best || hit.distance < best.distance)) best = hit;
  }
  return best ? best.t : t;
}
