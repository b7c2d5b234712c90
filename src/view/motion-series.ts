import { hornerDerivative, type Knot } from "../core/index";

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
  const out: MotionPiece[] = [];
  for (let i = 0; i + 1 < knots.length; i++) {
    const t0 = knots[i].t;
    const h = knots[i + 1].t - t0;
    const c = spline.coefficients(i);
    const hit = cached(order, i, n, t0, h, c);
    if (hit) {
      out.push(hit);
      continue;
    }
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
    out.push(remember(order, i, n, t0, h, c, { t: ts, v: vs }));
  }
  return out;
}

/**
 * Samples computed in earlier frames, per series (orders 1–3, curvature as 4) and segment,
 * with the segment's data they came from: a drag changes two segments of a chain, so the other
 * pieces are reused — compared by value (t0, h, n and the coefficients), so never stale.
 */
const pieceCache = new Map<number, { sig: Float64Array; piece: MotionPiece }[]>();

function signature(n: number, t0: number, h: number, c: { readonly x: ArrayLike<number>; readonly y: ArrayLike<number> }): Float64Array {
  const m = c.x.length;
  const sig = new Float64Array(3 + 2 * m);
  sig[0] = n;
  sig[1] = t0;
  sig[2] = h;
  for (let k = 0; k < m; k++) {
    sig[3 + k] = c.x[k];
    sig[3 + m + k] = c.y[k];
  }
  return sig;
}

function cached(series: number, i: number, n: number, t0: number, h: number, c: { readonly x: ArrayLike<number>; readonly y: ArrayLike<number> }): MotionPiece | null {
  const e = pieceCache.get(series)?.[i];
  if (!e) return null;
  const sig = e.sig;
  const m = c.x.length;
  if (sig.length !== 3 + 2 * m || sig[0] !== n || sig[1] !== t0 || sig[2] !== h) return null;
  for (let k = 0; k < m; k++) if (sig[3 + k] !== c.x[k] || sig[3 + m + k] !== c.y[k]) return null;
  return e.piece;
}

function remember(series: number, i: number, n: number, t0: number, h: number, c: { readonly x: ArrayLike<number>; readonly y: ArrayLike<number> }, piece: MotionPiece): MotionPiece {
  let list = pieceCache.get(series);
  if (!list) pieceCache.set(series, (list = []));
  list[i] = { sig: signature(n, t0, h, c), piece };
  return piece;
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
  return v.map((piece, i) => {
    const t0 = knots[i].t;
    const h = knots[i + 1].t - t0;
    const c = spline.coefficients(i);
    const hit = cached(CURVATURE, i, n, t0, h, c);
    if (hit) return hit;
    const vs = new Float64Array(piece.t.length);
    for (let k = 0; k < piece.t.length; k++) {
      const tau = (piece.t[k] - t0) / h;
      const x1 = hornerDerivative(c.x, 0, d, tau, 1) / h, y1 = hornerDerivative(c.y, 0, d, tau, 1) / h;
      const x2 = hornerDerivative(c.x, 0, d, tau, 2) / (h * h), y2 = hornerDerivative(c.y, 0, d, tau, 2) / (h * h);
      const sp = Math.hypot(x1, y1);
      vs[k] = sp === 0 ? Infinity : Math.abs(x1 * y2 - y1 * x2) / (sp * sp * sp);
    }
    return remember(CURVATURE, i, n, t0, h, c, { t: piece.t, v: vs });
  });
}

/** The curvature series' slot in the piece cache (after orders 1–3). */
const CURVATURE = 4;
