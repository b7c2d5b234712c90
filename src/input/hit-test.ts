import type { HandleId } from "../model/state";
import type { Vec2 } from "./types";

/** Hit radius in CSS px: a 44 px touch target around each (smaller-drawn) handle. */
export const HIT_RADIUS = 22;

/** A handle as the hit test sees it: its id and its centre in CSS px. */
export interface HitPoint {
  readonly id: HandleId;
  readonly screen: Vec2;
}

/**
 * The handle nearest to `pointer` whose centre lies within `radius` CSS px (inclusive), or null.
 * On equal distance the later entry wins: pass handles in draw order, so the one drawn on top
 * is the one picked up. Entries with non-finite positions never hit.
 */
export function hitTest(points: readonly HitPoint[], pointer: Vec2, radius = HIT_RADIUS): HandleId | null {
  let best: HandleId | null = null;
  let bestD2 = radius * radius;
  for (const { id, screen } of points) {
    const dx = screen[0] - pointer[0];
    const dy = screen[1] - pointer[1];
    const d2 = dx * dx + dy * dy;
    if (d2 <= bestD2) {
      best = id;
      bestD2 = d2;
    }
  }
  return best;
}

/** The nearest point on a polyline: segment `index` (from vertex index to index + 1), `fraction` ∈ [0, 1] along it. */
export interface CurveHit {
  readonly index: number;
  readonly fraction: number;
  /** Distance from the pointer in CSS px. */
  readonly distance: number;
}

/**
 * The nearest point to `pointer` on the polyline `samples` (screen px, x/y interleaved),
 * if it lies within `radius` CSS px (inclusive); null otherwise or with fewer than two vertices.
 * Exact projection onto each segment, O(n). On ties the earliest segment wins, so a pointer
 * on a shared vertex reports the end (fraction 1) of the segment before it. Zero-length
 * segments report fraction 0. The caller maps (index, fraction) back to its curve parameter.
 */
export function hitCurve(samples: Float64Array, pointer: Vec2, radius = HIT_RADIUS): CurveHit | null {
  const n = samples.length >> 1;
  if (n < 2) return null;
  const [px, py] = pointer;
  let best: CurveHit | null = null;
  let bestD2 = radius * radius;
  for (let i = 0; i + 1 < n; i++) {
    const ax = samples[2 * i];
    const ay = samples[2 * i + 1];
    const ex = samples[2 * i + 2] - ax;
    const ey = samples[2 * i + 3] - ay;
    const len2 = ex * ex + ey * ey;
    let f = len2 > 0 ? ((px - ax) * ex + (py - ay) * ey) / len2 : 0;
    f = f < 0 ? 0 : f > 1 ? 1 : f;
    const dx = ax + f * ex - px;
    const dy = ay + f * ey - py;
    const d2 = dx * dx + dy * dy;
    if (d2 < bestD2 || (best === null && d2 <= bestD2)) {
      best = { index: i, fraction: f, distance: Math.sqrt(d2) };
      bestD2 = d2;
    }
  }
  return best;
}
