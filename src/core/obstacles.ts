/**
 * Obstacles: the time intervals during which a curve is inside axis-aligned rectangles.
 */

import { EPSILON } from "./float";
import { pushInterval, type TInterval } from "./intervals";
import type { PiecewiseCurve } from "./piecewise";
import { breakpoints, polyDerivative, polyEval, polyRoots, segments, timeAt } from "./poly";
import { describe, requireFinite } from "./validate";

/** An axis-aligned rectangle (an obstacle), world units, xmin ≤ xmax and ymin ≤ ymax. */
export interface Rect {
  xmin: number;
  ymin: number;
  xmax: number;
  ymax: number;
}

/** A time interval during which the curve is inside rectangle `index`. */
export interface ObstacleHit {
  index: number;
  t0: number;
  t1: number;
}

/**
 * How far outside rectangle r a point may be and still count as inside: 1e-12 × the larger side
 * (relative to the obstacle's own size) plus 16 ulps of the larger of its coordinates and the
 * segment's `magnitude` (Σ|cj|, which bounds the rounding of evaluating the curve). So at 1e9
 * a unit rectangle grows by ~4e-6, not by 1e-3.
 */
export function obstacleSlack(r: Rect, magnitude: number): number {
  const size = Math.max(r.xmax - r.xmin, r.ymax - r.ymin);
  const far = Math.max(Math.abs(r.xmin), Math.abs(r.xmax), Math.abs(r.ymin), Math.abs(r.ymax), magnitude);
  return 1e-12 * size + 16 * EPSILON * far;
}

function magnitudeOf(c: Float64Array): number {
  let s = 0;
  for (const v of c) s += Math.abs(v);
  return s;
}

function checkRect(value: unknown, field: string, where: string): Rect {
  if (typeof value !== "object" || value === null) {
    throw new TypeError(`${where}: ${field} must be a rectangle {xmin, ymin, xmax, ymax} (got ${describe(value)})`);
  }
  const r = value as Record<string, unknown>;
  const xmin = requireFinite(r.xmin, `${field}.xmin`, where), xmax = requireFinite(r.xmax, `${field}.xmax`, where);
  const ymin = requireFinite(r.ymin, `${field}.ymin`, where), ymax = requireFinite(r.ymax, `${field}.ymax`, where);
  if (!(xmin <= xmax)) throw new RangeError(`${where}: ${field}.xmax must be ≥ xmin (got ${xmax} < ${xmin})`);
  if (!(ymin <= ymax)) throw new RangeError(`${where}: ${field}.ymax must be ≥ ymin (got ${ymax} < ${ymin})`);
  return { xmin, ymin, xmax, ymax };
}

/**
 * The time intervals during which the curve is inside each rectangle, closed: a curve that only
 * touches the boundary counts as inside (a touch at one instant gives t0 = t1). Sorted by rectangle
 * index, then t0; intervals of one rectangle are disjoint and merged across knots.
 * Algorithm: per segment and rectangle, the breakpoints are the roots in τ of x − xmin, x − xmax,
 * y − ymin, y − ymax (every boundary crossing) and of x′, y′ (where a tangential touch would be);
 * "inside" is constant between breakpoints, so one test at each breakpoint and each gap's midpoint
 * decides it exactly. The inside test allows a slack (see `obstacleSlack`) of 1e-12 × the
 * rectangle's own size plus a few ulps of its coordinates, so that touches and a curve running
 * along an edge are not lost to rounding, while far from the origin a curve just outside is
 * still outside. Crossing times to ~1e-15·h (see the module note). Any finite rectangles (up to
 * the whole double range); throws TypeError/RangeError for a malformed one.
 */
export function obstacleHits(curve: PiecewiseCurve, rects: readonly Rect[]): ObstacleHit[] {
  const where = "obstacleHits";
  if (!Array.isArray(rects)) throw new TypeError(`${where}: rects must be an array (got ${describe(rects)})`);
  const rs = rects.map((r, i) => checkRect(r, `rects[${i}]`, where));
  const segs = segments(curve);
  const crit = segs.map((s) => [...polyRoots(polyDerivative(s.x, 1)), ...polyRoots(polyDerivative(s.y, 1))]);
  const out: ObstacleHit[] = [];
  rs.forEach((r, index) => {
    const list: TInterval[] = [];
    segs.forEach((seg, s) => {
      const roots: number[] = [...crit[s]];
      for (const [c, v] of [[seg.x, r.xmin], [seg.x, r.xmax], [seg.y, r.ymin], [seg.y, r.ymax]] as const) {
        const q = c.map((cj) => 0.5 * cj); // halved (exact): c0/2 − v/2 cannot overflow
        q[0] -= 0.5 * v;
        roots.push(...polyRoots(q));
      }
      const cuts = breakpoints(roots);
      const e = obstacleSlack(r, Math.max(magnitudeOf(seg.x), magnitudeOf(seg.y)));
      const inside = (tau: number): boolean => {
        const x = polyEval(seg.x, tau), y = polyEval(seg.y, tau);
        return x >= r.xmin - e && x <= r.xmax + e && y >= r.ymin - e && y <= r.ymax + e;
      };
      for (let j = 0; j < cuts.length; j++) {
        if (inside(cuts[j])) {
          const t = timeAt(seg, cuts[j]);
          pushInterval(list, t, t);
        }
        if (j + 1 < cuts.length && inside(0.5 * (cuts[j] + cuts[j + 1]))) {
          pushInterval(list, timeAt(seg, cuts[j]), timeAt(seg, cuts[j + 1]));
        }
      }
    });
    for (const iv of list) out.push({ index, t0: iv.t0, t1: iv.t1 });
  });
  return out;
}

