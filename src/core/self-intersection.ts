/**
 * Whether and where a curve crosses itself, on a dense polyline.
 */

import { ldexp, maxExponent } from "./float";
import type { PiecewiseCurve } from "./piecewise";
import { describe } from "./validate";
import { vertexCrossing } from "./vertex-crossing";
import type { Vec2 } from "./vec";

/** Where the curve crosses itself (the crossing with the smallest t0), see `selfIntersection`. */
export interface SelfCrossing {
  /** The two times, t0 < t1, with c(t0) ≈ c(t1) (to the polyline's accuracy). */
  t0: number;
  t1: number;
  /** The crossing point of the two polyline pieces. */
  point: Vec2;
}

/**
 * The rounding margin of `selfIntersection`, as a fraction of the polyline's largest coordinate:
 * sides decided by less are rounding noise (2⁻⁴⁰ ≈ 9.1e-13, about 4000 units in the last place,
 * room for the error of evaluating the samples).
 */
export const CROSSING_MARGIN = 2 ** -40;

/** Sample times: per segment τ = j / n (j = 0..n − 1), then `end`; knots exactly. */
export function sampleTimes(curve: PiecewiseCurve, samplesPerSegment: number): Float64Array {
  if (!Number.isInteger(samplesPerSegment) || samplesPerSegment < 1 || samplesPerSegment > 1e6) {
    throw new RangeError(`sampleTimes: samplesPerSegment must be a whole number in 1..1e6 (got ${describe(samplesPerSegment)})`);
  }
  const n = samplesPerSegment, m = curve.segmentCount;
  const ts = new Float64Array(m * n + 1);
  for (let i = 0; i < m; i++) {
    const t0 = curve.knots[i].t, h = curve.knots[i + 1].t - t0;
    for (let j = 0; j < n; j++) ts[i * n + j] = j === 0 ? t0 : t0 + (h * j) / n;
  }
  ts[m * n] = curve.end;
  return ts;
}

/**
 * The crossing of the curve with itself with the smallest t0, or null.
 *
 * What counts: the curve *crosses* itself, from one side to the other, by more than rounding.
 * The curve is sampled at `samplesPerSegment` (default 128) equal τ steps per segment (knots
 * exactly), and every side is decided in coordinates scaled to the polyline's largest |x| or
 * |y|, M (a power of two, so the answer is the same for the curve scaled by any power of two):
 * - two non-adjacent pieces cross when each one's ends lie on strictly opposite sides of the
 *   other's line, every end farther from that line than δ = `CROSSING_MARGIN` · M;
 * - the polyline passing through one of its own vertices (within δ) counts when the vertex's
 *   neighbours lie on opposite sides by more than δ (see `vertexCrossing`; e.g. a figure-8
 *   crossing exactly at a knot).
 * Hence not crossings: a curve that runs back along itself (retracing a line or an arc: its two
 * passes are within rounding of each other), one that touches itself at a point (a tangency,
 * or an end lying on the curve), a closed curve meeting its start, a cusp, and a degenerate
 * curve (every sample within δ of one point). A loop smaller than about one sampling step can
 * be missed; times are those of the polyline crossing (error ~ the square of the step). Pairs
 * are found with a uniform grid over the bounding box (about one piece per cell), so
 * typically O(n). Any finite chain.
 */
export function selfIntersection(curve: PiecewiseCurve, samplesPerSegment = 128): SelfCrossing | null {
  const ts = sampleTimes(curve, samplesPerSegment);
  const n = ts.length;
  const pts = curve.sample(ts, new Float64Array(2 * n));
  // scale the polyline to coordinates below 2 (exact: a power of two), so that the orientation
  // products neither overflow nor underflow; the crossing point is scaled back
  const e = maxExponent(pts, 0, 2 * n);
  let m = 0;
  for (let k = 0; k < 2 * n; k++) {
    pts[k] = ldexp(pts[k], -e);
    m = Math.max(m, Math.abs(pts[k]));
  }
  const delta = CROSSING_MARGIN * m;
  let xmin = Infinity, xmax = -Infinity, ymin = Infinity, ymax = -Infinity;
  for (let k = 0; k < n; k++) {
    xmin = Math.min(xmin, pts[2 * k]); xmax = Math.max(xmax, pts[2 * k]);
    ymin = Math.min(ymin, pts[2 * k + 1]); ymax = Math.max(ymax, pts[2 * k + 1]);
  }
  const pieces = n - 1;
  const g = Math.max(1, Math.ceil(Math.sqrt(pieces)));
  const cw = (xmax - xmin) / g || 1, ch = (ymax - ymin) / g || 1;
  const cell = (v: number, lo: number, w: number): number => Math.min(g - 1, Math.max(0, Math.floor((v - lo) / w)));
  const grid = new Map<number, number[]>();
  for (let k = 0; k < pieces; k++) {
    const ax = pts[2 * k], ay = pts[2 * k + 1], bx = pts[2 * k + 2], by = pts[2 * k + 3];
    // the piece's box grown by δ, so that a vertex within δ of it finds it in the vertex's cell
    const i0 = cell(Math.min(ax, bx) - delta, xmin, cw), i1 = cell(Math.max(ax, bx) + delta, xmin, cw);
    const j0 = cell(Math.min(ay, by) - delta, ymin, ch), j1 = cell(Math.max(ay, by) + delta, ymin, ch);
    for (let i = i0; i <= i1; i++) {
      for (let j = j0; j <= j1; j++) {
        const key = i * g + j;
        const list = grid.get(key);
        if (list === undefined) grid.set(key, [k]);
        else list.push(k);
      }
    }
  }
  const orient = (ax: number, ay: number, bx: number, by: number, cx: number, cy: number): number =>
    (bx - ax) * (cy - ay) - (by - ay) * (cx - ax);
  let best: (SelfCrossing & { t0Index: number }) | null = null;
  for (const list of grid.values()) {
    for (let u = 0; u < list.length; u++) {
      for (let w = u + 1; w < list.length; w++) {
        const k = Math.min(list[u], list[w]), m = Math.max(list[u], list[w]);
        if (m - k < 2) continue;
        if (best !== null && k >= best.t0Index) continue;
        const ax = pts[2 * k], ay = pts[2 * k + 1], bx = pts[2 * k + 2], by = pts[2 * k + 3];
        const cx = pts[2 * m], cy = pts[2 * m + 1], dx = pts[2 * m + 2], dy = pts[2 * m + 3];
        // orient(a, b, c) = |ab| · (signed distance of c from line ab)
        const o1 = orient(ax, ay, bx, by, cx, cy), o2 = orient(ax, ay, bx, by, dx, dy);
        if (!(o1 * o2 < 0)) continue;
        const o3 = orient(cx, cy, dx, dy, ax, ay), o4 = orient(cx, cy, dx, dy, bx, by);
        if (!(o3 * o4 < 0)) continue;
        const ab = delta * Math.hypot(bx - ax, by - ay), cd = delta * Math.hypot(dx - cx, dy - cy);
        if (!(Math.abs(o1) > ab && Math.abs(o2) > ab && Math.abs(o3) > cd && Math.abs(o4) > cd)) continue;
        const s = o3 / (o3 - o4); // along k
        const r = o1 / (o1 - o2); // along m
        const found = {
          t0: ts[k] + s * (ts[k + 1] - ts[k]),
          t1: ts[m] + r * (ts[m + 1] - ts[m]),
          point: [ax + s * (bx - ax), ay + s * (by - ay)] as Vec2,
          t0Index: k,
        };
        if (best === null || k < best.t0Index || (k === best.t0Index && found.t1 < best.t1)) best = found;
      }
    }
  }
  const lookup = (x: number, y: number): readonly number[] => grid.get(cell(x, xmin, cw) * g + cell(y, ymin, ch)) ?? [];
  const atVertex = vertexCrossing(pts, n, ts, lookup, delta);
  if (atVertex !== null && (best === null || atVertex.t0 < best.t0 || (atVertex.t0 === best.t0 && atVertex.t1 < best.t1))) {
    return { t0: atVertex.t0, t1: atVertex.t1, point: [ldexp(atVertex.x, e), ldexp(atVertex.y, e)] };
  }
  if (best === null) return null;
  return { t0: best.t0, t1: best.t1, point: [ldexp(best.point[0], e), ldexp(best.point[1], e)] };
}

/** Whether the curve crosses itself (see `selfIntersection`; same sampling and rules). */
export function selfIntersects(curve: PiecewiseCurve, samplesPerSegment = 128): boolean {
  return selfIntersection(curve, samplesPerSegment) !== null;
}
