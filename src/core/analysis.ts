/**
 * Questions about a whole curve that motion planning asks (notes §9.2, "Motion and exercises"):
 * where does it exceed a speed or acceleration limit, where is it inside an obstacle, does it
 * cross itself, how close does it pass a point, how straight is it.
 *
 * Algorithm throughout: on every segment the quantity is a polynomial in the local τ ∈ [0, 1]
 * (e.g. |dc/dτ|² has degree 8 for a quintic), so crossings and extrema are that polynomial's
 * real roots (`polynomialRoots`: monotone pieces + safeguarded Newton to ~1 ulp in τ) instead of
 * sampled guesses: no crossing is missed however short, and times are accurate to ~1e-15·h
 * (well below the required 1e-9 in t; a tangential crossing — a double root — is
 * ill-conditioned and accurate to ~sqrt(ε)·h ≈ 1e-8·h). Accepts a `QuinticSpline` or a
 * `CubicHermiteSpline`; considers only t ∈ [start, end] (no extrapolation).
 */

import type { PiecewiseCurve } from "./piecewise";
import { breakpoints, polyAdd, polyDerivative, polyEval, polyMul, polyRoots, segments, timeAt, type SegmentData } from "./poly";
import { describe, requireFinite, requireVec2 } from "./validate";
import type { Vec2 } from "./vec";

/** A closed interval of global time, t0 ≤ t1 (t0 = t1 for a single instant). */
export interface TInterval {
  t0: number;
  t1: number;
}

/** A time and the value of some quantity there. */
export interface TValue {
  t: number;
  value: number;
}

/** Motion limits: maximum speed |c′| (length per unit t) and acceleration |c″| (per unit t²); null = no limit. */
export interface MotionLimits {
  speed: number | null;
  acceleration: number | null;
}

/** What `limitViolations` finds. */
export interface LimitReport {
  /** Maximal intervals where |c′(t)| > limits.speed, in increasing t ([] without a limit). */
  speed: TInterval[];
  /** Maximal intervals where |c″(t)| > limits.acceleration ([] without a limit). */
  acceleration: TInterval[];
  /** Where |c′| is largest on [start, end], and that maximum (computed with or without a limit). */
  worstSpeed: TValue;
  /** Where |c″| is largest on [start, end], and that maximum. */
  worstAcceleration: TValue;
}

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

/** |d^k c/dτ^k|² on a segment as a polynomial in τ. */
function normSquared(seg: SegmentData, k: number): Float64Array {
  const dx = polyDerivative(seg.x, k), dy = polyDerivative(seg.y, k);
  return polyAdd(polyMul(dx, dx), polyMul(dy, dy));
}

/** |d^k c/dt^k| at t (k = 1, 2), by hypot. */
function normAt(curve: PiecewiseCurve, t: number, k: number): number {
  const d = curve.derivative(t, k);
  return Math.hypot(d[0], d[1]);
}

/** Maximum of |c^(k)| over [start, end]: at segment ends and at the roots of (|c^(k)|²)′. */
function worst(curve: PiecewiseCurve, segs: readonly SegmentData[], k: number): TValue {
  let best: TValue = { t: curve.start, value: normAt(curve, curve.start, k) };
  for (const seg of segs) {
    const g = normSquared(seg, k);
    for (const tau of breakpoints(polyRoots(polyDerivative(g, 1)))) {
      const t = timeAt(seg, tau);
      // evaluate in the segment itself (at t1 the curve would use the next one; equal for k ≤ 2 up to rounding)
      const v = Math.sqrt(Math.max(0, polyEval(g, tau))) / Math.pow(seg.h, k);
      if (v > best.value) best = { t, value: v };
    }
  }
  return best;
}

/** Appends [a, b] to a sorted interval list, merging with the last one if they touch. */
function pushInterval(list: TInterval[], a: number, b: number): void {
  const last = list[list.length - 1];
  if (last !== undefined && a <= last.t1) last.t1 = Math.max(last.t1, b);
  else list.push({ t0: a, t1: b });
}

/** Maximal intervals where |c^(k)(t)| > limit. */
function exceed(segs: readonly SegmentData[], k: number, limit: number): TInterval[] {
  const out: TInterval[] = [];
  for (const seg of segs) {
    const thr = limit * Math.pow(seg.h, k);
    const thr2 = thr * thr;
    if (!Number.isFinite(thr2)) continue;
    const q = normSquared(seg, k);
    q[0] -= thr2;
    const cuts = breakpoints(polyRoots(q));
    for (let j = 0; j + 1 < cuts.length; j++) {
      if (polyEval(q, 0.5 * (cuts[j] + cuts[j + 1])) > 0) pushInterval(out, timeAt(seg, cuts[j]), timeAt(seg, cuts[j + 1]));
    }
  }
  return out;
}

function checkLimit(value: unknown, field: string, where: string): number | null {
  if (value === null || value === undefined) return null;
  const x = requireFinite(value, field, where);
  if (!(x > 0)) throw new RangeError(`${where}: ${field} must be positive or null (got ${describe(x)})`);
  return x;
}

/**
 * Where the motion breaks the limits: the maximal intervals of global t ∈ [start, end] where the
 * speed |c′(t)| exceeds `limits.speed` (strictly) and where |c″(t)| exceeds
 * `limits.acceleration`, plus the largest speed and acceleration over the curve and where they
 * occur. Intervals are sorted, disjoint, merged across knots; merely touching a limit is not a
 * violation. Algorithm: roots of |dc/dτ|² − (L·h)² (resp. |d²c/dτ²|² − (L·h²)²) per segment;
 * the worst values at the roots of the derivative of the squared norm and at segment ends
 * (exact up to rounding, ~1e-15 relative in value; unlike sampling, never misses a narrow peak).
 * Throws RangeError for a limit that is not null or a positive finite number.
 */
export function limitViolations(curve: PiecewiseCurve, limits: MotionLimits): LimitReport {
  const where = "limitViolations";
  if (typeof limits !== "object" || limits === null) {
    throw new TypeError(`${where}: limits must be an object {speed, acceleration} (got ${describe(limits)})`);
  }
  const ls = checkLimit(limits.speed, "limits.speed", where);
  const la = checkLimit(limits.acceleration, "limits.acceleration", where);
  const segs = segments(curve);
  return {
    speed: ls === null ? [] : exceed(segs, 1, ls),
    acceleration: la === null ? [] : exceed(segs, 2, la),
    worstSpeed: worst(curve, segs, 1),
    worstAcceleration: worst(curve, segs, 2),
  };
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
 * decides it exactly. The inside test allows a slack of 1e-12 × (1 + the rectangle's largest
 * coordinate magnitude) so that touches and a curve running along an edge are not lost to
 * rounding. Crossing times to ~1e-15·h (see the module note). Throws for a malformed rectangle.
 */
export function obstacleHits(curve: PiecewiseCurve, rects: readonly Rect[]): ObstacleHit[] {
  const where = "obstacleHits";
  if (!Array.isArray(rects)) throw new TypeError(`${where}: rects must be an array (got ${describe(rects)})`);
  const rs = rects.map((r, i) => checkRect(r, `rects[${i}]`, where));
  const segs = segments(curve);
  const crit = segs.map((s) => [...polyRoots(polyDerivative(s.x, 1)), ...polyRoots(polyDerivative(s.y, 1))]);
  const out: ObstacleHit[] = [];
  rs.forEach((r, index) => {
    const e = 1e-12 * (1 + Math.max(Math.abs(r.xmin), Math.abs(r.xmax), Math.abs(r.ymin), Math.abs(r.ymax)));
    const list: TInterval[] = [];
    segs.forEach((seg, s) => {
      const roots: number[] = [...crit[s]];
      for (const [c, v] of [[seg.x, r.xmin], [seg.x, r.xmax], [seg.y, r.ymin], [seg.y, r.ymax]] as const) {
        const q = Float64Array.from(c);
        q[0] -= v;
        roots.push(...polyRoots(q));
      }
      const cuts = breakpoints(roots);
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

/** The point of the curve nearest to a given point. */
export interface ClosestPoint {
  t: number;
  point: Vec2;
  distance: number;
}

/**
 * The point of the curve (t ∈ [start, end]) nearest to `p`: the best of the segment ends and the
 * roots of (c(τ) − p)·c′(τ) per segment (degree 9 for a quintic). Exact up to rounding — which
 * near a repeated root (the curve stopping, v = a = 0, close to p) grows to about 1e-8 of the
 * curve's size; ties go to the smallest t.
 */
export function closestPoint(curve: PiecewiseCurve, p: Vec2): ClosestPoint {
  const q = requireVec2(p, "p", "closestPoint");
  let best: ClosestPoint | null = null;
  for (const seg of segments(curve)) {
    const dx = Float64Array.from(seg.x), dy = Float64Array.from(seg.y);
    dx[0] -= q[0];
    dy[0] -= q[1];
    const f = polyAdd(polyMul(dx, polyDerivative(seg.x, 1)), polyMul(dy, polyDerivative(seg.y, 1)));
    for (const tau of breakpoints(polyRoots(f))) {
      const point: Vec2 = [polyEval(seg.x, tau), polyEval(seg.y, tau)];
      const distance = Math.hypot(point[0] - q[0], point[1] - q[1]);
      if (best === null || distance < best.distance) best = { t: timeAt(seg, tau), point, distance };
    }
  }
  return best as ClosestPoint;
}

/** How far a curve strays from its chord c(start) → c(end). */
export interface ChordDeviation {
  /** |c(end) − c(start)|. */
  chord: number;
  /** max over t of the distance of c(t) from the chord's line (0 if the chord is degenerate, see below). */
  maxOffset: number;
  /** min and max over t of the signed position along the chord, (c(t) − c(start))·u, u the chord's unit vector: [0, chord] if the curve never overshoots the ends. */
  along: [number, number];
}

/**
 * The curve's deviation from its chord, exactly (extrema of the polynomials cross(c − c0, u) and
 * (c − c0)·u per segment, at segment ends and the roots of their derivatives). For a chord of
 * length 0 the direction u is undefined: maxOffset is then the largest distance from c(start)
 * and along = [0, 0].
 */
export function chordDeviation(curve: PiecewiseCurve): ChordDeviation {
  const c0 = curve.point(curve.start), c1 = curve.point(curve.end);
  const chord = Math.hypot(c1[0] - c0[0], c1[1] - c0[1]);
  const segs = segments(curve);
  if (chord === 0) {
    let far = 0;
    for (const seg of segs) {
      const dx = Float64Array.from(seg.x), dy = Float64Array.from(seg.y);
      dx[0] -= c0[0];
      dy[0] -= c0[1];
      const g = polyAdd(polyMul(dx, dx), polyMul(dy, dy));
      for (const tau of breakpoints(polyRoots(polyDerivative(g, 1)))) far = Math.max(far, Math.sqrt(Math.max(0, polyEval(g, tau))));
    }
    return { chord, maxOffset: far, along: [0, 0] };
  }
  const ux = (c1[0] - c0[0]) / chord, uy = (c1[1] - c0[1]) / chord;
  let maxOffset = 0, lo = 0, hi = chord;
  for (const seg of segs) {
    const n = seg.x.length;
    const off = new Float64Array(n), al = new Float64Array(n);
    for (let j = 0; j < n; j++) {
      const x = seg.x[j] - (j === 0 ? c0[0] : 0), y = seg.y[j] - (j === 0 ? c0[1] : 0);
      off[j] = x * uy - y * ux;
      al[j] = x * ux + y * uy;
    }
    for (const tau of breakpoints(polyRoots(polyDerivative(off, 1)))) maxOffset = Math.max(maxOffset, Math.abs(polyEval(off, tau)));
    for (const tau of breakpoints(polyRoots(polyDerivative(al, 1)))) {
      const a = polyEval(al, tau);
      lo = Math.min(lo, a);
      hi = Math.max(hi, a);
    }
  }
  return { chord, maxOffset, along: [lo, hi] };
}

/**
 * The smallest speed |c′| over the open interval (start, end) (the ends excluded: a curve may
 * start or stop at rest), found at the roots of (|dc/dτ|²)′ and at interior knots; null for a
 * curve with no such interior candidate (then the speed is monotone on the single segment).
 */
export function interiorMinSpeed(curve: PiecewiseCurve): TValue | null {
  let best: TValue | null = null;
  for (const seg of segments(curve)) {
    const g = normSquared(seg, 1);
    const cands = polyRoots(polyDerivative(g, 1)).filter((x) => x > 0 && x < 1);
    if (seg.i > 0) cands.push(0);
    for (const tau of cands) {
      const value = Math.sqrt(Math.max(0, polyEval(g, tau))) / seg.h;
      if (best === null || value < best.value) best = { t: timeAt(seg, tau), value };
    }
  }
  return best;
}

/** Where the curve crosses itself (the crossing with the smallest t0), see `selfIntersection`. */
export interface SelfCrossing {
  /** The two times, t0 < t1, with c(t0) ≈ c(t1) (to the polyline's accuracy). */
  t0: number;
  t1: number;
  /** The crossing point of the two polyline pieces. */
  point: Vec2;
}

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
 * The crossing of the curve with itself with the smallest t0, or null. The curve is sampled at `samplesPerSegment`
 * (default 128) equal τ steps per segment; two non-adjacent pieces of that polyline that cross
 * properly (strictly opposite sides both ways) are a crossing. Touching, collinear overlap and
 * pieces sharing an end do not count, so a cusp, a curve retracing a straight line, or a closed
 * curve meeting its start is not a crossing. A loop smaller than about one sampling step can be
 * missed; times are those of the polyline crossing (error ~ the square of the step). Pairs are
 * found with a uniform grid over the bounding box (about one piece per cell), so typically O(n).
 */
export function selfIntersection(curve: PiecewiseCurve, samplesPerSegment = 128): SelfCrossing | null {
  const ts = sampleTimes(curve, samplesPerSegment);
  const n = ts.length;
  const pts = curve.sample(ts, new Float64Array(2 * n));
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
    const i0 = cell(Math.min(ax, bx), xmin, cw), i1 = cell(Math.max(ax, bx), xmin, cw);
    const j0 = cell(Math.min(ay, by), ymin, ch), j1 = cell(Math.max(ay, by), ymin, ch);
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
        const o1 = orient(ax, ay, bx, by, cx, cy), o2 = orient(ax, ay, bx, by, dx, dy);
        if (!(o1 * o2 < 0)) continue;
        const o3 = orient(cx, cy, dx, dy, ax, ay), o4 = orient(cx, cy, dx, dy, bx, by);
        if (!(o3 * o4 < 0)) continue;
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
  if (best === null) return null;
  return { t0: best.t0, t1: best.t1, point: best.point };
}

/** Whether the curve crosses itself (see `selfIntersection`; same sampling and rules). */
export function selfIntersects(curve: PiecewiseCurve, samplesPerSegment = 128): boolean {
  return selfIntersection(curve, samplesPerSegment) !== null;
}
