/**
 * One Hermite segment as power-basis coefficients in its local parameter τ ∈ [0, 1], and
 * Horner evaluation of a polynomial and its derivatives.
 *
 * A segment from knot k0 to knot k1 with h = k1.t − k0.t is the unit Hermite curve of the
 * data p0, v0·h, a0·h², a1·h², v1·h, p1 (chain rule: d/dτ = h·d/dt), so its τ-derivatives
 * of order k divided by h^k are the t-derivatives.
 */

import type { Knot } from "./knot";
import type { Vec2 } from "./vec";

/** Highest polynomial degree the evaluators support (9: the Hermite segments of degree 2k + 1, k ≤ 4). */
export const MAX_DEGREE = 9;

/** `FALLING[k * (MAX_DEGREE + 1) + j] = j·(j−1)···(j−k+1)`: the factor of c_j τ^(j−k) in the k-th derivative. */
export const FALLING: Float64Array = (() => {
  const f = new Float64Array((MAX_DEGREE + 1) * (MAX_DEGREE + 1));
  for (let k = 0; k <= MAX_DEGREE; k++) {
    for (let j = k; j <= MAX_DEGREE; j++) {
      let v = 1;
      for (let m = 0; m < k; m++) v *= j - m;
      f[k * (MAX_DEGREE + 1) + j] = v;
    }
  }
  return f;
})();

/** `Σ_{j=0..degree} c[offset + j] x^j` by Horner's rule, any degree. No validation. */
export function horner(c: ArrayLike<number>, offset: number, degree: number, x: number): number {
  let r = c[offset + degree];
  for (let j = degree - 1; j >= 0; j--) r = r * x + c[offset + j];
  return r;
}

/**
 * The `order`-th derivative at `x` of `Σ_{j=0..degree} c[offset + j] x^j`, by Horner's rule on the
 * differentiated coefficients (degree ≤ MAX_DEGREE = 9). Orders above the degree give 0. No validation of
 * the arguments; RangeError if the value overflows (|x| or the coefficients too large).
 */
export function hornerDerivative(
  c: ArrayLike<number>,
  offset: number,
  degree: number,
  x: number,
  order: number,
): number {
  const r = uncheckedHornerDerivative(c, offset, degree, x, order);
  if (r - r !== 0) {
    throw new RangeError(`hornerDerivative: the order-${order} value at x = ${x} must be within ±${Number.MAX_VALUE} (got ${r})`);
  }
  return r;
}

/** `hornerDerivative` without the overflow check (callers check their own results). */
export function uncheckedHornerDerivative(c: ArrayLike<number>, offset: number, degree: number, x: number, order: number): number {
  if (order > degree) return 0;
  const row = order * (MAX_DEGREE + 1);
  let r = 0;
  for (let j = degree; j >= order; j--) r = r * x + c[offset + j] * FALLING[row + j];
  return r;
}

/**
 * Writes the power-basis coefficients of the quintic segment k0 → k1 in τ ∈ [0, 1] into
 * `out[offset..offset+11]`: x0..x5 then y0..y5. Exact basis coefficients (notes §9.2), so
 * c0 = p0, c1 = v0·h, c2 = a0·h²/2 and c3..c5 are short sums in p1 − p0, v·h, a·h²: rounding a
 * few ulp of the segment's own size (translation does not add error beyond c0). No validation
 * of the knots; RangeError if a coefficient overflows (v·h, a·h² or p1 − p0 too large).
 */
export function writeQuinticCoefficients(k0: Knot, k1: Knot, out: Float64Array, offset: number): void {
  const h = k1.t - k0.t;
  const h2 = h * h;
  for (let d = 0; d < 2; d++) {
    const p0 = k0.p[d], v0 = k0.v[d] * h, a0 = k0.a[d] * h2;
    const p1 = k1.p[d], v1 = k1.v[d] * h, a1 = k1.a[d] * h2;
    const o = offset + d * 6;
    out[o] = p0;
    out[o + 1] = v0;
    out[o + 2] = 0.5 * a0;
    // written in dp = p1 − p0 (exact when p0 ≈ p1), so rounding scales with the segment's
    // size, not its distance from the origin
    const dp = p1 - p0;
    out[o + 3] = 10 * dp - 6 * v0 - 4 * v1 - 1.5 * a0 + 0.5 * a1;
    out[o + 4] = -15 * dp + 8 * v0 + 7 * v1 + 1.5 * a0 - a1;
    out[o + 5] = 6 * dp - 3 * v0 - 3 * v1 - 0.5 * a0 + 0.5 * a1;
  }
  requireFiniteCoefficients("writeQuinticCoefficients", out, offset, 12);
}

/** Throws RangeError unless out[offset..offset+count) are finite (the writer's coefficients). */
export function requireFiniteCoefficients(where: string, out: Float64Array, offset: number, count: number): void {
  for (let j = offset; j < offset + count; j++) {
    if (out[j] - out[j] !== 0) {
      throw new RangeError(`${where}: coefficient ${j - offset} must be within ±${Number.MAX_VALUE} (got ${out[j]}): v·h, a·h² or p1 − p0 overflows`);
    }
  }
}

/**
 * The six Bézier control points of the quintic segment k0 → k1 (same curve over τ ∈ [0, 1]):
 * p0, p0 + v0/5, p0 + 2v0/5 + a0/20, p1 − 2v1/5 + a1/20, p1 − v1/5, p1, with v·h and a·h².
 * No validation of the knots; RangeError if a control point overflows.
 */
export function quinticBezier(k0: Knot, k1: Knot): Vec2[] {
  const h = k1.t - k0.t;
  const h2 = h * h;
  const pt = (d: number): number[] => {
    const p0 = k0.p[d], v0 = k0.v[d] * h, a0 = k0.a[d] * h2;
    const p1 = k1.p[d], v1 = k1.v[d] * h, a1 = k1.a[d] * h2;
    return [p0, p0 + v0 / 5, p0 + (2 * v0) / 5 + a0 / 20, p1 - (2 * v1) / 5 + a1 / 20, p1 - v1 / 5, p1];
  };
  const xs = pt(0), ys = pt(1);
  for (const v of [...xs, ...ys]) {
    if (v - v !== 0) throw new RangeError(`quinticBezier: control points must be within ±${Number.MAX_VALUE} (got ${v}): v·h or a·h² too large`);
  }
  return xs.map((x, i): Vec2 => [x, ys[i]]);
}
