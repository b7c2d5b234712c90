/**
 * The facts a description of a curve's shape is made of, computed from its polynomials (no
 * sampling where a root will do): ends and headings, extent, turning points in x and y,
 * inflections, cusps, a self-crossing, arc length, and the same in brief per segment.
 */

import { chordDeviation } from "./closest";
import { hypot } from "./float";
import { normSquared } from "./limits";
import type { PiecewiseCurve } from "./piecewise";
import { breakpoints, polyAdd, polyDerivative, polyEval, polyMul, polyRoots, segments, timeAt, type SegmentData } from "./poly";
import { selfIntersection, type SelfCrossing } from "./self-intersection";
import type { Vec2 } from "./vec";

/** A place on the curve: its time t (in [start, end]) and c(t). */
export interface CurveSpot {
  t: number;
  point: Vec2;
}

/** An end of the curve: where it is, which way it travels there (a unit vector) and its speed |c′|. */
export interface CurveEnd extends CurveSpot {
  /** The direction of travel: c′ normalised, or, where c′ = 0, the first derivative that isn't (signed so it points the way the curve moves); null for a curve that never moves. */
  heading: Vec2 | null;
  speed: number;
}

/** A turning point in x or y: x′ (or y′) changes sign there. */
export interface Turn extends CurveSpot {
  axis: "x" | "y";
  /** "max": the coordinate stops growing and falls (a local rightmost or top point); "min" the reverse. */
  kind: "max" | "min";
}

/** A brief of one segment of a chain (knot `index` to knot `index + 1`). */
export interface SegmentBrief {
  index: number;
  from: CurveSpot;
  to: CurveSpot;
  length: number;
  /** Turning points in x and in y, inflections and cusps with t in [t_index, t_index+1) (the last segment: its end too). */
  turnsX: number;
  turnsY: number;
  inflections: number;
  cusps: number;
}

/** Everything `describeCurve` finds; times in the curve's own t, lengths in its units. */
export interface CurveDescription {
  start: CurveEnd;
  end: CurveEnd;
  /** c(end) = c(start) to 1e-9 of the curve's size. */
  closed: boolean;
  /** Every point lies on the line through the ends, to 1e-9 of the chord (ends apart). */
  straight: boolean;
  /** The whole curve is one point (every coordinate the same to rounding). */
  point: boolean;
  /** The leftmost, rightmost, lowest and highest points (the earliest where tied). */
  extent: { left: CurveSpot; right: CurveSpot; bottom: CurveSpot; top: CurveSpot };
  /** Turning points in x and y, by t. */
  turns: Turn[];
  /** Where the signed curvature changes sign (the curve switches from turning left to right), by t. */
  inflections: CurveSpot[];
  /** Cusps: the speed drops below 1 % of the mean and the direction reverses (the challenge's test), by t. */
  cusps: CurveSpot[];
  /** The self-crossing with the smallest t0 (see `selfIntersection`), or null. */
  crossing: SelfCrossing | null;
  length: number;
  /** Per segment, for a chain of more than one segment; [] otherwise. */
  segments: SegmentBrief[];
}

/** Below this share of the mean speed, a reversal of direction counts as a cusp (as in the "Make a cusp" challenge). */
export const CUSP_SPEED_SHARE = 1e-2;

/** Turning points (or inflections) on one axis closer than this share of [start, end] cancel out: rounding near a double root. */
const PAIR_TIME_SHARE = 1e-9;

/**
 * Samples per segment for the crossing test (the description's and the loop challenge's): 128 up
 * to 64 segments, then fewer (at least 16), so a long chain's test stays near 8192 points.
 */
export function loopSamples(segmentCount: number): number {
  return Math.max(16, Math.min(128, Math.floor(8192 / Math.max(1, segmentCount))));
}

/** Roots in [0, 1] of a segment's polynomial, those within 1e-9 of an end moved onto it (a zero at a knot, found a rounding away). */
function roots(f: Float64Array): number[] {
  return polyRoots(f).map((r) => (r < 1e-9 ? 0 : r > 1 - 1e-9 ? 1 : r));
}

/** A per-segment polynomial and its breakpoints in [0, 1]: 0, its roots, 1. */
interface Cut {
  seg: SegmentData;
  f: Float64Array;
  cuts: number[];
}

/** `poly` on every segment, with its roots. */
function cutAll(segs: readonly SegmentData[], poly: (seg: SegmentData) => Float64Array): Cut[] {
  return segs.map((seg) => {
    const f = poly(seg);
    return { seg, f, cuts: breakpoints(roots(f)) };
  });
}

/** The sign changes of a per-segment polynomial along the chain: times and the sign before each change. */
function signChanges(all: readonly Cut[], pair: number): { t: number; before: number }[] {
  const out: { t: number; before: number }[] = [];
  let sign = 0;
  let at = 0;
  for (const { seg, f, cuts } of all) {
    for (let k = 0; k + 1 < cuts.length; k++) {
      const s = Math.sign(polyEval(f, 0.5 * (cuts[k] + cuts[k + 1])));
      if (s === 0) continue;
      if (sign !== 0 && s !== sign) {
        const last = out[out.length - 1];
        if (last !== undefined && at - last.t <= pair && last.before === s) out.pop();
        else out.push({ t: at, before: sign });
      }
      sign = s;
      at = timeAt(seg, cuts[k + 1]);
    }
  }
  return out;
}

/**
 * Whether the direction of travel really reverses at t (a cusp, not just slowing down on a
 * smooth path): c′(t − δ)·c′(t + δ) < 0 for some δ = (end − start)·2^−k, k = 3..40 (ends clamped).
 */
export function reversesAt(curve: PiecewiseCurve, t: number): boolean {
  const span = curve.end - curve.start;
  for (let k = 3; k <= 40; k++) {
    const d = span * Math.pow(2, -k);
    const a = curve.derivative(Math.max(curve.start, t - d), 1);
    const b = curve.derivative(Math.min(curve.end, t + d), 1);
    if (a[0] * b[0] + a[1] * b[1] < 0) return true;
  }
  return false;
}

/** The curve's direction of travel at an end: the first derivative of order 1..5 that isn't negligible, signed for travel. */
function heading(curve: PiecewiseCurve, t: number, atEnd: boolean, size: number): Vec2 | null {
  const span = curve.end - curve.start;
  for (let k = 1; k <= Math.min(5, curve.degree); k++) {
    const d = curve.derivative(t, k);
    const n = hypot(d[0], d[1]);
    // negligible: moving less than 1e-9 of the curve's size over the whole span at this order
    if (!(n * Math.pow(span, k) > 1e-9 * size)) continue;
    // arriving at a stop, c(t) − c(end) ≈ d·(t − end)^k / k!: travel points along (−1)^(k+1)·d
    const s = atEnd && k % 2 === 0 ? -1 : 1;
    return [(s * d[0]) / n, (s * d[1]) / n];
  }
  return null;
}

/**
 * The polyline crossing (times to ~ the sampling step squared) polished by Newton's method on
 * c(t0) = c(t1), J = [c′(t0), −c′(t1)]; kept as found when the iteration doesn't settle within
 * 1e-12 of the curve's size, near where it began (a crossing at a tangency or a knot's kink).
 */
function refineCrossing(curve: PiecewiseCurve, found: SelfCrossing | null, size: number): SelfCrossing | null {
  if (found === null) return null;
  let { t0, t1 } = found;
  const reach = 0.05 * (curve.end - curve.start);
  for (let k = 0; k < 8; k++) {
    const p = curve.point(t0), q = curve.point(t1);
    const rx = p[0] - q[0], ry = p[1] - q[1];
    if (hypot(rx, ry) <= 1e-12 * size) {
      return t0 < t1 ? { t0, t1, point: p } : found;
    }
    const a = curve.derivative(t0, 1), b = curve.derivative(t1, 1);
    const det = -a[0] * b[1] + a[1] * b[0];
    if (!(Math.abs(det) > 0)) return found;
    t0 += (rx * b[1] - ry * b[0]) / det;
    t1 += (a[1] * rx - a[0] * ry) / det;
    // wandered off (or not a number): the polyline's answer stands
    if (!(Math.abs(t0 - found.t0) <= reach && Math.abs(t1 - found.t1) <= reach && t0 >= curve.start && t1 <= curve.end)) return found;
  }
  return found;
}

/**
 * Describes a curve (any finite `PiecewiseCurve`, t ∈ [start, end]):
 * - ends: c(start), c(end), the heading there (see `CurveEnd`) and the speed;
 * - extent: the extreme points in x and y, from the ends, the knots and the roots of x′ and y′
 *   per segment (exact up to rounding, as `bounds`);
 * - turning points: where x′ or y′ changes sign (polynomial roots per segment, a zero at a knot
 *   included; a pair closer than 1e-9 of the span, rounding round a double root, cancels);
 * - inflections: sign changes of x′y″ − y′x″, the same way;
 * - cusps: interior minima of the speed (roots of (|c′|²)′, and knots) below `CUSP_SPEED_SHARE`
 *   of the mean speed where the direction reverses;
 * - the self-crossing `selfIntersection` finds (a crossing by more than rounding; retracing and
 *   touching don't count), sampled as the loop challenge samples, its times polished by Newton's
 *   method (to rounding; see `refineCrossing`);
 * - the arc length (relative error ≲ 1e-9), and a brief of each segment of a chain.
 * Throws a RangeError where a speed overflows the double range.
 */
export function describeCurve(curve: PiecewiseCurve): CurveDescription {
  const segs = segments(curve);
  const spot = (t: number): CurveSpot => ({ t, point: curve.point(t) });
  const span = curve.end - curve.start;
  const pair = PAIR_TIME_SHARE * span;
  const dx = cutAll(segs, (seg) => polyDerivative(seg.sx, 1));
  const dy = cutAll(segs, (seg) => polyDerivative(seg.sy, 1));

  // extremes: the ends, knots and roots of x′, y′, evaluated in the curve (the nearer end's expansion)
  const extent = { left: spot(curve.start), right: spot(curve.start), bottom: spot(curve.start), top: spot(curve.start) };
  for (const [axis, all] of [[0, dx], [1, dy]] as const) {
    for (const { seg, cuts } of all) {
      for (const tau of cuts) {
        const s = spot(timeAt(seg, tau));
        const v = s.point[axis];
        if (axis === 0 && v < extent.left.point[0]) extent.left = s;
        if (axis === 0 && v > extent.right.point[0]) extent.right = s;
        if (axis === 1 && v < extent.bottom.point[1]) extent.bottom = s;
        if (axis === 1 && v > extent.top.point[1]) extent.top = s;
      }
    }
  }
  const size = Math.max(extent.right.point[0] - extent.left.point[0], extent.top.point[1] - extent.bottom.point[1]);

  const turns: Turn[] = [];
  for (const [axis, all] of [["x", dx], ["y", dy]] as const) {
    for (const c of signChanges(all, pair)) turns.push({ ...spot(c.t), axis, kind: c.before > 0 ? "max" : "min" });
  }
  turns.sort((p, q) => p.t - q.t);

  const cross = cutAll(segs, (seg) => {
    const ddx = polyDerivative(seg.sx, 2), ddy = polyDerivative(seg.sy, 2);
    return polyAdd(polyMul(polyDerivative(seg.sx, 1), ddy), polyMul(polyDerivative(seg.sy, 1), ddx).map((v) => -v));
  });
  const inflections = signChanges(cross, pair).map((c) => spot(c.t));

  const length = curve.arcLength();
  const mean = span > 0 ? length / span : 0;
  const cusps: CurveSpot[] = [];
  for (const seg of segs) {
    const g = normSquared(seg, 1), dg = polyDerivative(g, 1), ddg = polyDerivative(g, 2);
    const taus = polyRoots(dg).filter((x) => x > 0 && x < 1 && polyEval(ddg, x) >= 0);
    if (seg.i > 0) taus.unshift(0);
    for (const tau of taus) {
      const t = timeAt(seg, tau);
      const v = curve.derivative(t, 1);
      if (hypot(v[0], v[1]) < CUSP_SPEED_SHARE * mean && reversesAt(curve, t)) {
        if (cusps.length === 0 || t - cusps[cusps.length - 1].t > pair) cusps.push(spot(t));
      }
    }
  }

  const end = (t: number, atEnd: boolean): CurveEnd => {
    const v = curve.derivative(t, 1);
    const speed = hypot(v[0], v[1]);
    // a velocity in range can have a speed past it (fuzz seed −1684745979)
    if (!Number.isFinite(speed)) throw new RangeError(`describeCurve: the speed at t = ${t} overflows the double range`);
    return { ...spot(t), heading: heading(curve, t, atEnd, size), speed };
  };
  const start = end(curve.start, false), finish = end(curve.end, true);
  const gap = hypot(finish.point[0] - start.point[0], finish.point[1] - start.point[1]);
  // a straight curve bends nowhere: the chord's test (more roots) only when nothing bends
  const chord = inflections.length === 0 ? chordDeviation(curve) : null;

  const briefs: SegmentBrief[] = [];
  if (curve.segmentCount > 1) {
    // each place counts for the segment it lies in (a knot: the one that starts there; the end: the last)
    const count = (spots: readonly CurveSpot[], keep: (s: CurveSpot) => boolean = () => true): number[] => {
      const n = new Array<number>(curve.segmentCount).fill(0);
      for (const s of spots) if (keep(s)) n[curve.segmentIndex(s.t)]++;
      return n;
    };
    const tx = count(turns, (p) => (p as Turn).axis === "x"), ty = count(turns, (p) => (p as Turn).axis === "y");
    const ti = count(inflections), tc = count(cusps);
    for (const seg of segs) {
      briefs.push({ index: seg.i, from: spot(seg.t0), to: spot(seg.t1), length: curve.arcLength(seg.t0, seg.t1), turnsX: tx[seg.i], turnsY: ty[seg.i], inflections: ti[seg.i], cusps: tc[seg.i] });
    }
  }

  return {
    start,
    end: finish,
    closed: gap <= 1e-9 * size,
    straight: chord !== null && chord.chord > 0 && chord.maxOffset <= 1e-9 * chord.chord,
    point: size === 0,
    extent,
    turns,
    inflections,
    cusps,
    crossing: refineCrossing(curve, selfIntersection(curve, loopSamples(curve.segmentCount)), size),
    length,
    segments: briefs,
  };
}
