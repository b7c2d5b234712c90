import { HIT_RADIUS } from "./hit-test";
import { nearestT } from "./nearest-t";
import type { Vec2 } from "./types";

/** A curve as a double click needs it: its knot times and its point at global t. */
export interface DoubleClickCurve {
  readonly knots: readonly { readonly t: number }[];
  point(t: number): Vec2;
  segmentIndex(t: number): number;
}

/** What a double click in piecewise mode does: split the segment at t (shape unchanged), append a knot at the pointer, or nothing. */
export type DoubleClickAction = { readonly kind: "split"; readonly t: number } | { readonly kind: "append" } | null;

/**
 * A double click at `pos` (CSS px; `toScreen` maps world to CSS px): within HIT_RADIUS of the
 * curve it splits the segment there — unless that is within 1e-3 of the segment's width from a
 * knot, where it does nothing; elsewhere it appends a knot at the pointer. Nearest points come
 * from nearestT per segment (48 samples, then golden-section refinement).
 */
export function doubleClickAction(curve: DoubleClickCurve, toScreen: (p: Vec2) => Vec2, pos: Vec2): DoubleClickAction {
  const knots = curve.knots;
  let best: { t: number; distance: number } | null = null;
  for (let k = 0; k + 1 < knots.length; k++) {
    const hit = nearestT((t) => toScreen(curve.point(t)), knots[k].t, knots[k + 1].t, pos, 48);
    if (hit && (!best || hit.distance < best.distance)) best = hit;
  }
  if (!best || best.distance > HIT_RADIUS) return { kind: "append" };
  const seg = curve.segmentIndex(best.t);
  const t0 = knots[seg].t;
  const t1 = knots[seg + 1].t;
  const margin = (t1 - t0) * 1e-3;
  return best.t > t0 + margin && best.t < t1 - margin ? { kind: "split", t: best.t } : null;
}
