/**
 * Speed and acceleration limits of a motion (notes §9.2): where they are exceeded, the worst
 * values, the slowest interior point. See `analysis.ts` for the common algorithm.
 */

import { ldexp } from "./float";
import { pushInterval, type TInterval, type TValue } from "./intervals";
import type { PiecewiseCurve } from "./piecewise";
import { breakpoints, divPow, mulPow, polyAdd, polyDerivative, polyEval, polyMul, polyRoots, segments, timeAt, type SegmentData } from "./poly";
import { describe, requireFinite } from "./validate";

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

/** |d^k c/dτ^k|² · 2^−2e on a segment as a polynomial in τ (scaled: no overflow or underflow). */
export function normSquared(seg: SegmentData, k: number): Float64Array {
  const dx = polyDerivative(seg.sx, k), dy = polyDerivative(seg.sy, k);
  return polyAdd(polyMul(dx, dx), polyMul(dy, dy));
}

/** |d^k c/dt^k| on the segment from the scaled |d^k c/dτ^k|² value g; RangeError if beyond the double range. */
export function normValue(seg: SegmentData, g: number, k: number, where: string): number {
  const v = divPow(ldexp(Math.sqrt(Math.max(0, g)), seg.e), seg.h, k);
  if (!Number.isFinite(v)) {
    throw new RangeError(`${where}: |c${k === 1 ? "′" : "″"}(t)| on segment ${seg.i} exceeds the double range (±${describe(Number.MAX_VALUE)})`);
  }
  return v;
}

/** Maximum of |c^(k)| over [start, end]: at segment ends and at the roots of (|c^(k)|²)′. */
function worst(segs: readonly SegmentData[], k: number, where: string): TValue {
  let best: TValue | null = null;
  for (const seg of segs) {
    const g = normSquared(seg, k);
    for (const tau of breakpoints(polyRoots(polyDerivative(g, 1)))) {
      const t = timeAt(seg, tau);
      // evaluate in the segment itself (at t1 the curve would use the next one; equal for k ≤ 2 up to rounding)
      const v = normValue(seg, polyEval(g, tau), k, where);
      if (best === null || v > best.value) best = { t, value: v };
    }
  }
  return best as TValue;
}

/** Maximal intervals where |c^(k)(t)| > limit. */
function exceed(segs: readonly SegmentData[], k: number, limit: number): TInterval[] {
  const out: TInterval[] = [];
  for (const seg of segs) {
    const thr = mulPow(ldexp(limit, -seg.e), seg.h, k); // the limit in the scaled τ units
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
 * The squared norms are formed from coefficients scaled by a power of two, so any finite chain
 * works (coordinates from 1e−300 to 1e300). Throws RangeError for a limit that is not null or a
 * positive finite number, and where the worst speed or acceleration exceeds the double range.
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
    worstSpeed: worst(segs, 1, where),
    worstAcceleration: worst(segs, 2, where),
  };
}

/**
 * The slowest interior point: the smallest local minimum of the speed |c′| inside (start, end)
 * (the ends excluded: a curve may start or stop at rest), at the roots of (|dc/dτ|²)′ where
 * (|dc/dτ|²)″ ≥ 0 and at interior knots where the speed stops falling and starts rising; null
 * when the speed has no interior minimum (monotone, or rising then falling: its lowest values are
 * at the ends). Scaled like `limitViolations`: finite for any finite chain; RangeError if the
 * minimum speed itself exceeds the double range.
 */
export function interiorMinSpeed(curve: PiecewiseCurve): TValue | null {
  let best: TValue | null = null;
  let falling = false; // the previous segment's speed was falling (or level) at its end
  for (const seg of segments(curve)) {
    const g = normSquared(seg, 1), dg = polyDerivative(g, 1), ddg = polyDerivative(g, 2);
    // a root of g′ where g curves down is a maximum of the speed, not a slowest point
    const cands = polyRoots(dg).filter((x) => x > 0 && x < 1 && polyEval(ddg, x) >= 0);
    if (seg.i > 0 && falling && polyEval(dg, 0) >= 0) cands.push(0);
    falling = polyEval(dg, 1) <= 0;
    for (const tau of cands) {
      const value = normValue(seg, polyEval(g, tau), 1, "interiorMinSpeed");
      if (best === null || value < best.value) best = { t: timeAt(seg, tau), value };
    }
  }
  return best;
}

