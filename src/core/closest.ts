/**
 * Distances: the point of a curve nearest to a point, and how far a curve strays from its chord.
 */

import { hypot, ldexp, maxExponent } from "./float";

/** |(x1 − x0, y1 − y0)| without overflow of the differences (formed halved where needed). */
function hypotHalved(x1: number, x0: number, y1: number, y0: number): number {
  const d = hypot(x1 - x0, y1 - y0);
  if (Number.isFinite(d)) return d;
  const r = 2 * hypot(0.5 * x1 - 0.5 * x0, 0.5 * y1 - 0.5 * y0);
  if (!Number.isFinite(r)) throw new RangeError(`closestPoint: the distance must be within ±${Number.MAX_VALUE} (got ${r})`);
  return r;
}
import type { PiecewiseCurve } from "./piecewise";
import { breakpoints, polyAdd, polyDerivative, polyEval, polyMul, polyRoots, segments, timeAt } from "./poly";
import { requireVec2 } from "./validate";
import type { Vec2 } from "./vec";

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
 * curve's size; ties go to the smallest t. Any finite p and chain (the products are formed
 * scaled by powers of two).
 */
export function closestPoint(curve: PiecewiseCurve, p: Vec2): ClosestPoint {
  const q = requireVec2(p, "p", "closestPoint");
  let best: ClosestPoint | null = null;
  for (const seg of segments(curve)) {
    // (c − p)·c′ with c − p scaled by 2^−s (s: its largest coefficient's exponent, halved
    // first so that c0 − p cannot overflow) and c′ by 2^−e: same roots, no overflow/underflow
    const hx = seg.x.map((v) => 0.5 * v), hy = seg.y.map((v) => 0.5 * v);
    hx[0] -= 0.5 * q[0];
    hy[0] -= 0.5 * q[1];
    const s = Math.max(maxExponent(hx, 0, hx.length), maxExponent(hy, 0, hy.length));
    const dx = hx.map((v) => ldexp(v, -s)), dy = hy.map((v) => ldexp(v, -s));
    const f = polyAdd(polyMul(dx, polyDerivative(seg.sx, 1)), polyMul(dy, polyDerivative(seg.sy, 1)));
    for (const tau of breakpoints(polyRoots(f))) {
      const point: Vec2 = [polyEval(seg.x, tau), polyEval(seg.y, tau)];
      const distance = hypotHalved(point[0], q[0], point[1], q[1]);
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
  const chord = hypot(c1[0] - c0[0], c1[1] - c0[1]);
  const segs = segments(curve);
  if (chord === 0) {
    let far = 0;
    for (const seg of segs) {
      const dx = Float64Array.from(seg.x), dy = Float64Array.from(seg.y);
      dx[0] -= c0[0];
      dy[0] -= c0[1];
      const s = Math.max(maxExponent(dx, 0, dx.length), maxExponent(dy, 0, dy.length));
      const sx = dx.map((v) => ldexp(v, -s)), sy = dy.map((v) => ldexp(v, -s));
      const g = polyAdd(polyMul(sx, sx), polyMul(sy, sy)); // |c − c0|² · 2^−2s
      for (const tau of breakpoints(polyRoots(polyDerivative(g, 1)))) far = Math.max(far, ldexp(Math.sqrt(Math.max(0, polyEval(g, tau))), s));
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

