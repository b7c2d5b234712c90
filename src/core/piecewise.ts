/**
 * A piecewise polynomial plane curve c(t) over knot times t0 < t1 < … < tn, each piece stored
 * once as power-basis coefficients in its local τ = (t − ti)/hi ∈ [0, 1], hi = t(i+1) − ti.
 * The shared machinery of `QuinticSpline` and `CubicHermiteSpline`.
 */

import { checkKnots, type Knot } from "./knot";
import {
  ARC_LENGTH_TOLERANCE,
  gaussSpeed,
  polynomialRange,
  segmentArcLength,
  signedCurvature,
} from "./measure";
import { FALLING, hornerDerivative, MAX_DEGREE } from "./segment";
import { describe, requireFinite, requireOrder } from "./validate";
import type { Vec2 } from "./vec";

/** Power-basis coefficients c0..c(degree) of one segment's x(τ) and y(τ), τ ∈ [0, 1]. */
export interface SegmentCoefficients {
  readonly x: Float64Array;
  readonly y: Float64Array;
}

/** Axis-aligned bounding box, in the curve's length units. */
export interface Bounds {
  readonly xmin: number;
  readonly xmax: number;
  readonly ymin: number;
  readonly ymax: number;
}

/** Writes one segment's coefficients (x0..xd, y0..yd) for knots k0 → k1 at `out[offset..]`. */
export type CoefficientWriter = (k0: Knot, k1: Knot, out: Float64Array, offset: number) => void;

/**
 * Base class of the Hermite chains. Times outside [start, end] extrapolate the end segments.
 * At an interior knot, values and the derivatives the chain is continuous in agree from both
 * sides up to rounding; higher derivatives are taken from the segment that starts at the knot.
 */
export abstract class PiecewiseCurve {
  /** The validated knots, frozen copies. */
  readonly knots: readonly Knot[];
  /** Time of the first knot. */
  readonly start: number;
  /** Time of the last knot. */
  readonly end: number;
  /** Number of polynomial segments, knots.length − 1. */
  readonly segmentCount: number;
  /** Polynomial degree of every segment (5 quintic, 3 cubic). */
  readonly degree: number;

  private readonly name: string;
  private readonly times: Float64Array;
  private readonly widths: Float64Array;
  /** Per segment i, at i·stride: x0..xd then y0..yd. */
  private readonly coeffs: Float64Array;
  private readonly stride: number;
  private readonly views: readonly SegmentCoefficients[];

  protected constructor(name: string, degree: number, knots: readonly Knot[], write: CoefficientWriter) {
    this.name = name;
    this.degree = degree;
    this.knots = checkKnots(knots, name);
    const n = this.knots.length;
    this.segmentCount = n - 1;
    this.start = this.knots[0].t;
    this.end = this.knots[n - 1].t;
    this.times = new Float64Array(n);
    this.widths = new Float64Array(n - 1);
    this.stride = 2 * (degree + 1);
    this.coeffs = new Float64Array((n - 1) * this.stride);
    const views: SegmentCoefficients[] = [];
    for (let i = 0; i < n; i++) this.times[i] = this.knots[i].t;
    for (let i = 0; i + 1 < n; i++) {
      const h = this.times[i + 1] - this.times[i];
      if (!Number.isFinite(h)) {
        throw new RangeError(
          `${name}: knots[${i + 1}].t − knots[${i}].t must be finite (got ${describe(this.knots[i + 1].t)} − ${describe(this.knots[i].t)})`,
        );
      }
      this.widths[i] = h;
      const o = i * this.stride;
      write(this.knots[i], this.knots[i + 1], this.coeffs, o);
      for (let j = o; j < o + this.stride; j++) {
        if (!Number.isFinite(this.coeffs[j])) {
          throw new RangeError(`${name}: segment ${i} (knots[${i}]..knots[${i + 1}]) overflows: v·h or a·h² is not finite`);
        }
      }
      views.push(
        Object.freeze({
          x: this.coeffs.subarray(o, o + degree + 1),
          y: this.coeffs.subarray(o + degree + 1, o + this.stride),
        }),
      );
    }
    this.views = Object.freeze(views);
  }

  private index(t: number): number {
    const times = this.times;
    const last = times.length - 2;
    if (!(t >= times[1])) return 0;
    if (t >= times[last]) return last;
    let lo = 1, hi = last;
    while (lo < hi) {
      const mid = (lo + hi + 1) >> 1;
      if (times[mid] <= t) lo = mid;
      else hi = mid - 1;
    }
    return lo;
  }

  /**
   * The segment that evaluates time t: the i with t_i ≤ t < t(i+1) (binary search), clamped to
   * [0, segmentCount − 1]. At an interior knot it is the segment that starts there.
   */
  segmentIndex(t: number): number {
    return this.index(requireFinite(t, "t", `${this.name}.segmentIndex`));
  }

  /**
   * Power-basis coefficients (c0..c(degree)) of segment i in its local τ ∈ [0, 1].
   * Read-only views into the curve's own storage, no copy: do not write to them.
   */
  coefficients(i: number): SegmentCoefficients {
    if (!Number.isInteger(i) || i < 0 || i >= this.segmentCount) {
      throw new RangeError(
        `${this.name}.coefficients: i must be a whole number in 0..${this.segmentCount - 1} (got ${describe(i)})`,
      );
    }
    return this.views[i];
  }

  /** The point c(t), for any finite t (extrapolating outside [start, end]). Horner, ~1e-15 relative to the data. */
  point(t: number): Vec2 {
    if (!Number.isFinite(t)) requireFinite(t, "t", `${this.name}.point`);
    const i = this.index(t);
    const t0 = this.times[i];
    const tau = (t - t0) / this.widths[i];
    const c = this.coeffs;
    const d = this.degree;
    const ox = i * this.stride, oy = ox + d + 1;
    let x = c[ox + d], y = c[oy + d];
    for (let j = d - 1; j >= 0; j--) {
      x = x * tau + c[ox + j];
      y = y * tau + c[oy + j];
    }
    return [x, y];
  }

  /**
   * The `order`-th derivative d^k c/dt^k at t (length per unit t^k), any finite t; order 0 is
   * the point, orders above the degree give [0, 0]. Horner on differentiated coefficients,
   * then divided by h^k.
   */
  derivative(t: number, order: number): Vec2 {
    const where = `${this.name}.derivative`;
    requireFinite(t, "t", where);
    requireOrder(order, "order", where);
    if (order > this.degree) return [0, 0];
    const i = this.index(t);
    const h = this.widths[i];
    const tau = (t - this.times[i]) / h;
    const ox = i * this.stride, oy = ox + this.degree + 1;
    const s = Math.pow(h, order);
    return [
      hornerDerivative(this.coeffs, ox, this.degree, tau, order) / s,
      hornerDerivative(this.coeffs, oy, this.degree, tau, order) / s,
    ];
  }

  /**
   * Evaluates the `order`-th derivative (default 0, the point) at every t of `ts` and writes
   * x, y interleaved into `out` (out[2k], out[2k+1]); returns `out`. Allocation-free: inline
   * Horner, the current segment is cached and walked forward, so sorted `ts` cost O(1) each.
   * `out` must hold 2·ts.length numbers.
   */
  sample(ts: ArrayLike<number>, out: Float64Array, order = 0): Float64Array {
    const where = `${this.name}.sample`;
    requireOrder(order, "order", where);
    if (ts === null || typeof ts !== "object" || typeof ts.length !== "number") {
      throw new TypeError(`${where}: ts must be an array of numbers (got ${describe(ts)})`);
    }
    if (!(out instanceof Float64Array)) {
      throw new TypeError(`${where}: out must be a Float64Array (got ${describe(out)})`);
    }
    const n = ts.length;
    if (out.length < 2 * n) {
      throw new RangeError(`${where}: out must hold 2·ts.length = ${2 * n} numbers (got length ${out.length})`);
    }
    const d = this.degree;
    if (order > d) {
      out.fill(0, 0, 2 * n);
      return out;
    }
    const times = this.times, widths = this.widths, c = this.coeffs, stride = this.stride;
    const last = times.length - 2;
    const row = order * (MAX_DEGREE + 1);
    const fall = FALLING; // one binding lookup, not one per term
    let i = 0;
    let t0 = times[0], next = times[1], h = widths[0], scale = 1 / Math.pow(h, order);
    let ox = 0, oy = d + 1;
    for (let k = 0; k < n; k++) {
      const t = ts[k];
      if (!Number.isFinite(t)) requireFinite(t, `ts[${k}]`, where);
      if ((t >= next && i < last) || (t < t0 && i > 0)) {
        if (t >= next) {
          do i++; while (i < last && t >= times[i + 1]);
        } else {
          i = this.index(t);
        }
        t0 = times[i];
        next = times[i + 1];
        h = widths[i];
        scale = 1 / Math.pow(h, order);
        ox = i * stride;
        oy = ox + d + 1;
      }
      const tau = (t - t0) / h;
      let x = 0, y = 0;
      if (order === 0) {
        for (let j = d; j >= 0; j--) {
          x = x * tau + c[ox + j];
          y = y * tau + c[oy + j];
        }
        out[2 * k] = x;
        out[2 * k + 1] = y;
        continue;
      }
      for (let j = d; j >= order; j--) {
        const f = fall[row + j];
        x = x * tau + c[ox + j] * f;
        y = y * tau + c[oy + j] * f;
      }
      out[2 * k] = x * scale;
      out[2 * k + 1] = y * scale;
    }
    return out;
  }

  /**
   * Arc length ∫ |c′(t)| dt from `from` to `to` (defaults start, end; any finite times,
   * extrapolating outside; negative if to < from). Split at the knots and at the speed's local
   * extrema, each piece integrated by adaptive 8-point Gauss–Legendre in τ (see
   * `segmentArcLength`) to a total absolute tolerance of 1e-10 × a first estimate of the
   * length: relative error ≲ 1e-9, usually ~1e-14.
   */
  arcLength(from?: number, to?: number): number {
    const where = `${this.name}.arcLength`;
    const a = from === undefined ? this.start : requireFinite(from, "from", where);
    const b = to === undefined ? this.end : requireFinite(to, "to", where);
    if (b < a) return -this.arcLength(b, a);
    if (a === b) return 0;
    const i0 = this.index(a), i1 = this.index(b);
    const d = this.degree, c = this.coeffs;
    const pieces: number[] = [];
    let estimate = 0;
    for (let i = i0; i <= i1; i++) {
      const ta = i === i0 ? a : this.times[i];
      const tb = i === i1 ? b : this.times[i + 1];
      const tauA = (ta - this.times[i]) / this.widths[i];
      const tauB = (tb - this.times[i]) / this.widths[i];
      if (!(tauB > tauA)) continue;
      const e = gaussSpeed(c, i * this.stride, i * this.stride + d + 1, d, tauA, tauB);
      pieces.push(i, tauA, tauB);
      estimate += e;
    }
    const tol = ARC_LENGTH_TOLERANCE * estimate;
    let total = 0;
    for (let k = 0; k < pieces.length; k += 3) {
      const i = pieces[k], tauA = pieces[k + 1], tauB = pieces[k + 2];
      const share = tol * ((tauB - tauA) * this.widths[i]) / (b - a);
      total += segmentArcLength(c, i * this.stride, i * this.stride + d + 1, d, tauA, tauB, share);
    }
    return total;
  }

  /**
   * Signed curvature (x′y″ − y′x″)/|c′|³ at t (units 1/length; positive turning
   * counter-clockwise), any finite t. Infinity where c′(t) = [0, 0] exactly (undefined there).
   */
  curvature(t: number): number {
    requireFinite(t, "t", `${this.name}.curvature`);
    const i = this.index(t);
    const tau = (t - this.times[i]) / this.widths[i];
    const d = this.degree, ox = i * this.stride, oy = ox + d + 1, c = this.coeffs;
    // τ-derivatives suffice: the curvature does not depend on the parametrization's speed.
    return signedCurvature(
      hornerDerivative(c, ox, d, tau, 1),
      hornerDerivative(c, oy, d, tau, 1),
      hornerDerivative(c, ox, d, tau, 2),
      hornerDerivative(c, oy, d, tau, 2),
    );
  }

  /**
   * Exact bounding box of the curve over [start, end] (no extrapolation): per segment, the
   * extremes of x(τ) and y(τ) at τ = 0, 1 and at the roots of x′, y′ in [0, 1] (see
   * `polynomialRange`). Error: rounding only.
   */
  bounds(): Bounds {
    let xmin = Infinity, xmax = -Infinity, ymin = Infinity, ymax = -Infinity;
    const d = this.degree;
    for (let i = 0; i < this.segmentCount; i++) {
      const ox = i * this.stride;
      const [x0, x1] = polynomialRange(this.coeffs, ox, d, 0, 1);
      const [y0, y1] = polynomialRange(this.coeffs, ox + d + 1, d, 0, 1);
      xmin = Math.min(xmin, x0);
      xmax = Math.max(xmax, x1);
      ymin = Math.min(ymin, y0);
      ymax = Math.max(ymax, y1);
    }
    return { xmin, xmax, ymin, ymax };
  }
}
