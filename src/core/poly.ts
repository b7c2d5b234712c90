/**
 * Small dense-polynomial helpers (power basis, coefficient j of τ^j at index j) for the
 * analyses (`limits.ts`, `obstacles.ts`, `closest.ts`). Internal to the core; not re-exported.
 */

import { ldexp, maxExponent, MIN_NORMAL } from "./float";
import { rootsOf } from "./measure";
import { horner } from "./segment";
import type { PiecewiseCurve } from "./piecewise";

/** Coefficients of the k-th derivative of Σ c[j] τ^j (length max(1, n − k)). */
export function polyDerivative(c: ArrayLike<number>, k: number): Float64Array {
  const n = c.length;
  const out = new Float64Array(Math.max(1, n - k));
  for (let j = k; j < n; j++) {
    let f = 1;
    for (let r = 0; r < k; r++) f *= j - r;
    out[j - k] = c[j] * f;
  }
  return out;
}

/** The product of two polynomials. */
export function polyMul(a: ArrayLike<number>, b: ArrayLike<number>): Float64Array {
  const out = new Float64Array(a.length + b.length - 1);
  for (let i = 0; i < a.length; i++) for (let j = 0; j < b.length; j++) out[i + j] += a[i] * b[j];
  return out;
}

/** The sum of two polynomials. */
export function polyAdd(a: ArrayLike<number>, b: ArrayLike<number>): Float64Array {
  const out = new Float64Array(Math.max(a.length, b.length));
  for (let i = 0; i < a.length; i++) out[i] += a[i];
  for (let i = 0; i < b.length; i++) out[i] += b[i];
  return out;
}

/** Σ c[j] x^j by Horner. */
export function polyEval(c: ArrayLike<number>, x: number): number {
  return horner(c, 0, c.length - 1, x);
}

/** Real roots in [lo, hi] (ascending) of Σ c[j] τ^j; [] for the zero polynomial. */
export function polyRoots(c: ArrayLike<number>, lo = 0, hi = 1): number[] {
  return rootsOf(c, 0, c.length - 1, lo, hi);
}

/**
 * One segment of a piecewise curve as plain data: times, width, x(τ), y(τ) coefficients, and
 * the same scaled by 2^−e (e the exponent of the largest coefficient of τ¹ and up, c0 set to 0):
 * products of derivatives formed from `sx`, `sy` neither overflow nor underflow.
 */
export interface SegmentData {
  i: number;
  t0: number;
  t1: number;
  h: number;
  x: Float64Array;
  y: Float64Array;
  e: number;
  sx: Float64Array;
  sy: Float64Array;
}

/** The curve's segments (copies of the coefficients, and their scaled derivative parts). */
export function segments(curve: PiecewiseCurve): SegmentData[] {
  const out: SegmentData[] = [];
  for (let i = 0; i < curve.segmentCount; i++) {
    const c = curve.coefficients(i);
    const t0 = curve.knots[i].t, t1 = curve.knots[i + 1].t;
    const e = Math.max(maxExponent(c.x, 1, c.x.length - 1), maxExponent(c.y, 1, c.y.length - 1));
    const scaled = (a: Float64Array): Float64Array => a.map((v, j) => (j === 0 ? 0 : ldexp(v, -e)));
    out.push({ i, t0, t1, h: t1 - t0, x: Float64Array.from(c.x), y: Float64Array.from(c.y), e, sx: scaled(c.x), sy: scaled(c.y) });
  }
  return out;
}

/** x / h^k without intermediate overflow or underflow of h^k (h > 0). */
export function divPow(x: number, h: number, k: number): number {
  const s = Math.pow(h, k);
  if (Number.isFinite(s) && s >= MIN_NORMAL) return x / s;
  for (let j = 0; j < k; j++) x /= h;
  return x;
}

/** x · h^k, stepwise (h > 0): overflows only if the result does. */
export function mulPow(x: number, h: number, k: number): number {
  for (let j = 0; j < k; j++) x *= h;
  return x;
}

/** Global time of local τ in a segment: exactly t0 at τ = 0 and t1 at τ = 1. */
export function timeAt(seg: SegmentData, tau: number): number {
  if (tau <= 0) return seg.t0;
  if (tau >= 1) return seg.t1;
  return Math.min(seg.t1, seg.t0 + tau * seg.h);
}

/** Sorted, de-duplicated numbers within [0, 1], always including 0 and 1. */
export function breakpoints(extra: readonly number[]): number[] {
  const all = [0, 1, ...extra.filter((x) => x >= 0 && x <= 1)].sort((a, b) => a - b);
  const out: number[] = [];
  for (const x of all) if (out.length === 0 || x !== out[out.length - 1]) out.push(x);
  return out;
}
