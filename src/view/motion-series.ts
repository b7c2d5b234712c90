import { hornerDerivative, type Knot } from "../core/index";
import { SegmentCache } from "./segment-cache";

/** What the motion plot needs of a spline (QuinticSpline fits). */
export interface MotionCurve {
  readonly knots: readonly Knot[];
  readonly degree: number;
  readonly start: number;
  readonly end: number;
  coefficients(i: number): { readonly x: ArrayLike<number>; readonly y: ArrayLike<number> };
  derivative(t: number, order: number): readonly [number, number];
}

/** Samples of |c^(k)| on one segment's closed interval [t_i, t_{i+1}]. */
export interface MotionPiece {
  readonly t: Float64Array;
  readonly v: Float64Array;
}

/**
 * |d^k c/dt^k| sampled on each segment separately, `perSegment` + 1 uniform samples on its
 * closed interval, from that segment's own polynomial (so at an interior knot the left piece ends
 * with the left limit and the right piece starts with the right limit: c‴ jumps show as jumps).
 */
export function motionSeries(spline: MotionCurve, order: number, perSegment = 64): MotionPiece[] {
  const knots = spline.knots;
  const d = spline.degree;
  const n = Math.max(1, Math.floor(perSegment));
  // one cache per series and degree: a comparison curve (cubic, septic) has the quintic's knots
  return seriesCache(order + 8 * d).values(`${n}`, knots, (i) => {
    const t0 = knots[i].t;
    const h = knots[i + 1].t - t0;
    const c = spline.coefficients(i);
    const s = Math.pow(h, order);
    const ts = new Float64Array(n + 1);
    const vs = new Float64Array(n + 1);
    for (let k = 0; k <= n; k++) {
      const tau = k / n;
      ts[k] = k === n ? knots[i + 1].t : t0 + tau * h;
      const x = hornerDerivative(c.x, 0, d, tau, order) / s;
      const y = hornerDerivative(c.y, 0, d, tau, order) / s;
      vs[k] = Math.hypot(x, y);
    }
    return { t: ts, v: vs };
  });
}

/**
 * Samples computed in earlier frames, per series (orders 1–3, curvature as 4, plus 8 × the degree) and segment: a
 * drag changes two segments of a chain, so the other pieces are reused — kept while the
 * segment's knots and the sample count are the same by value, so never stale (a segment's
 * polynomial is a function of its two knots).
 */
const caches = new Map<number, SegmentCache<MotionPiece>>();

function seriesCache(series: number): SegmentCache<MotionPiece> {
  let c = caches.get(series);
  if (!c) caches.set(series, (c = new SegmentCache()));
  return c;
}

/**
 * |κ(t)| = |x′y″ − y′x″| / |c′|³ sampled like {@link motionSeries} (per segment, closed
 * intervals); where |c′| = 0 (a cusp) the value is Infinity and the plot leaves a gap.
 */
export function curvatureSeries(spline: MotionCurve, perSegment = 64): MotionPiece[] {
  const v = motionSeries(spline, 1, perSegment);
  const knots = spline.knots;
  const d = spline.degree;
  const n = Math.max(1, Math.floor(perSegment));
  return seriesCache(CURVATURE + 8 * d).values(`${n}`, knots, (i) => {
    const piece = v[i];
    const t0 = knots[i].t;
    const h = knots[i + 1].t - t0;
    const c = spline.coefficients(i);
    const vs = new Float64Array(piece.t.length);
    for (let k = 0; k < piece.t.length; k++) {
      const tau = (piece.t[k] - t0) / h;
      const x1 = hornerDerivative(c.x, 0, d, tau, 1) / h, y1 = hornerDerivative(c.y, 0, d, tau, 1) / h;
      const x2 = hornerDerivative(c.x, 0, d, tau, 2) / (h * h), y2 = hornerDerivative(c.y, 0, d, tau, 2) / (h * h);
      vs[k] = curvatureMagnitude(x1, y1, x2, y2);
    }
    return { t: piece.t, v: vs };
  });
}

/** |κ| = |x′y″ − y′x″| / |c′|³ from the first two derivatives (Infinity where c′ = 0). */
export function curvatureMagnitude(x1: number, y1: number, x2: number, y2: number): number {
  const sp = Math.hypot(x1, y1);
  return sp === 0 ? Infinity : Math.abs(x1 * y2 - y1 * x2) / (sp * sp * sp);
}

/** The curvature series' slot in the piece cache (after orders 1–3). */
const CURVATURE = 4;
