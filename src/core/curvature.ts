/**
 * Signed curvature computed with binary scaling, so that it is finite and accurate for any
 * finite curve: the derivative vectors are brought to [1, 2) in magnitude before the cross
 * product and the cube of the speed are formed, and the scale is applied once at the end.
 */

import { exponentOf, ldexp } from "./float";

/** Whether `x` is 0 or of a magnitude within (1e-90, 1e90): safe in the unscaled formula. */
const mid = (x: number): boolean => x === 0 || (Math.abs(x) > 1e-90 && Math.abs(x) < 1e90);

/**
 * (dx·ddy − dy·ddx)/|d|³ · 2^e for finite inputs, with one final rounding (exact scaling by
 * powers of two in between, so no intermediate overflow or underflow). Infinity when
 * dx = dy = 0 exactly; a finite curvature beyond the double range saturates at ±Number.MAX_VALUE.
 */
export function scaledCurvature(dx: number, dy: number, ddx: number, ddy: number, e: number): number {
  if (dx === 0 && dy === 0) return Infinity;
  if (e === 0 && mid(dx) && mid(dy) && mid(ddx) && mid(ddy)) {
    // fast path: every component is 0 or within (1e-90, 1e90), so no square, cube or product
    // can overflow or underflow
    const s = Math.sqrt(dx * dx + dy * dy);
    return (dx * ddy - dy * ddx) / (s * s * s);
  }
  const e1 = exponentOf(Math.max(Math.abs(dx), Math.abs(dy)));
  const e2 = exponentOf(Math.max(Math.abs(ddx), Math.abs(ddy)));
  const qx = ldexp(dx, -e1), qy = ldexp(dy, -e1);
  const rx = ldexp(ddx, -e2), ry = ldexp(ddy, -e2);
  const s = Math.sqrt(qx * qx + qy * qy); // in [1, 2√2)
  const k = ldexp((qx * ry - qy * rx) / (s * s * s), e2 - 2 * e1 + e);
  // beyond the double range (a radius below 1/MAX, next to a stop): saturate, keep Infinity for c′ = 0
  return k === Infinity ? Number.MAX_VALUE : k === -Infinity ? -Number.MAX_VALUE : k;
}

/**
 * Signed curvature (x′y″ − y′x″)/|c′|³ from first and second derivatives (any consistent
 * parametrization; units 1/length). Positive when the curve turns counter-clockwise. Domain:
 * any finite numbers; the result is finite (0 below the double range, ±Number.MAX_VALUE above
 * it, never NaN), to a few ulps of the cross product's own
 * rounding — computed scaled by powers of two, so magnitudes from 1e−300 to 1e300 are
 * harmless. Where the velocity vanishes exactly the curvature is undefined (generally
 * unbounded): returns Infinity. Throws RangeError for a non-finite argument.
 */
export function signedCurvature(dx: number, dy: number, ddx: number, ddy: number): number {
  if (!(Number.isFinite(dx) && Number.isFinite(dy) && Number.isFinite(ddx) && Number.isFinite(ddy))) {
    throw new RangeError(`signedCurvature: dx, dy, ddx, ddy must be finite numbers (got ${dx}, ${dy}, ${ddx}, ${ddy})`);
  }
  return scaledCurvature(dx, dy, ddx, ddy, 0);
}

const Q = new Float64Array(4);

/**
 * The signed curvature at parameter x of the polynomial curve (Σ c[ox+j] x^j, Σ c[oy+j] x^j),
 * j ≤ degree, from its x-derivatives (curvature does not depend on the parametrization). For
 * |x| ≤ 1 the derivatives are Horner sums exactly as `derivative` forms them (so κ = Infinity
 * exactly where that velocity is [0, 0]); for |x| > 1 they are evaluated in reversed form,
 * c′(x) = x^n·Q1(1/x), c″(x) = x^(n−1)·Q2(1/x), and κ = sign(x)|x|^(−n−1)·κ(Q1, Q2), so no power
 * of x is ever formed. Needs Σ|cj|·20 finite (guaranteed by `PiecewiseCurve`'s domain); then
 * finite for any finite x.
 */
export function polynomialCurvature(c: ArrayLike<number>, ox: number, oy: number, degree: number, x: number): number {
  let n = -1; // the effective degree of c′ (−1: c′ ≡ 0)
  for (let j = 1; j <= degree; j++) if (c[ox + j] !== 0 || c[oy + j] !== 0) n = j - 1;
  if (n < 0) return Infinity; // a constant curve
  if (Math.abs(x) <= 1) {
    derivativesAt(c, ox, n, x, 0, false);
    derivativesAt(c, oy, n, x, 1, false);
    return scaledCurvature(Q[0], Q[1], Q[2], Q[3], 0);
  }
  const k = exponentOf(x);
  const f = Math.abs(x) * 2 ** -k; // |x| = f·2^k, f ∈ [1, 2)
  const g = Math.sign(x) * Math.pow(f, -(n + 1));
  derivativesAt(c, ox, n, 1 / x, 0, true);
  derivativesAt(c, oy, n, 1 / x, 1, true);
  return scaledCurvature(Q[0], Q[1], Q[2] * g, Q[3] * g, -k * (n + 1));
}

/**
 * Q[axis] = c′(x), Q[2 + axis] = c″(x) by Horner (as `uncheckedHornerDerivative`; n the degree
 * of c′); `reversed`: Q[axis] = x^−n·c′(x), Q[2 + axis] = x^−(n−1)·c″(x), by Horner in w = 1/x.
 */
function derivativesAt(c: ArrayLike<number>, o: number, n: number, w: number, axis: number, reversed: boolean): void {
  let d1 = 0, d2 = 0;
  for (let k = 1; k <= n + 1; k++) {
    const j = reversed ? k : n + 2 - k;
    d1 = d1 * w + c[o + j] * j;
    if (j >= 2) d2 = d2 * w + c[o + j] * (j * (j - 1));
  }
  Q[axis] = d1;
  Q[2 + axis] = d2;
}
