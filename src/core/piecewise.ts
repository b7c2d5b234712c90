/**
 * A piecewise polynomial plane curve c(t) over knot times t0 < t1 < … < tn. Each piece is stored
 * twice as power-basis coefficients: expanded about its start, in τ = (t − ti)/hi ∈ [0, 1], and
 * about its end, in u = (t − t(i+1))/hi = τ − 1 ∈ [−1, 0] (hi = t(i+1) − ti). Every evaluation
 * uses the expansion about the nearer end (|τ| or |u| ≤ ½ inside the piece), so both ends are
 * equally accurate: at a knot the value comes straight from the knot's own data. The shared
 * machinery of `QuinticSpline` and `CubicHermiteSpline`.
 */

import { polynomialCurvature, scaledCurvature } from "./curvature";
import { writeExpansions } from "./expansions";
import { exponentOf, isNonFinite, ldexp, MIN_NORMAL } from "./float";
import { checkKnots, type Knot } from "./knot";
import { chainArcLength } from "./arc-length";
import { polynomialRange } from "./measure";
import { FALLING, MAX_DEGREE, uncheckedHornerDerivative } from "./segment";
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
 *
 * Domain: the knots' fields finite, times strictly increasing, every h = t(i+1) − ti finite,
 * and each segment's coefficients summing to at most 2^−7 of the double
 * range (so that every value and derivative inside the chain is finite); otherwise the
 * constructor throws RangeError naming the knots or segment and the bound. Evaluations at a t
 * where the true answer is beyond the double range (far extrapolation, or a derivative divided
 * by a tiny h^k) throw RangeError naming t; they never return NaN or ±Infinity.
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
  /** Polynomial degree of every segment (5 quintic, 3 cubic; 2k + 1 for a `HermiteSpline`). */
  readonly degree: number;

  readonly #name: string;
  readonly #times: Float64Array;
  readonly #widths: Float64Array;
  /** Per segment i, at i·stride: x0..xd, y0..yd about the start, then x0..xd, y0..yd about the end. */
  readonly #coeffs: Float64Array;
  readonly #stride: number;
  /** coefficients(i) and endCoefficients(i), made at first use. */
  readonly #views: SegmentCoefficients[] = [];
  readonly #endViews: SegmentCoefficients[] = [];

  /**
   * `previous`: a curve of the same class and degree built before (or null; any other is
   * ignored). Its segments whose two knots hold exactly the same numbers (see checkKnots) are
   * copied, not written again: a drag that moves one knot of a long chain writes two segments.
   * The result is the same as without it (tests/unit/core/rebuild.test.ts).
   */
  protected constructor(name: string, degree: number, knots: readonly Knot[], write: CoefficientWriter, previous: PiecewiseCurve | null = null) {
    this.#name = name;
    this.degree = degree;
    const prev = typeof previous === "object" && previous !== null && #name in previous && previous.#name === name && previous.degree === degree ? previous : null;
    this.knots = checkKnots(knots, name, 2, prev?.knots);
    const n = this.knots.length;
    this.segmentCount = n - 1;
    this.start = this.knots[0].t;
    this.end = this.knots[n - 1].t;
    this.#times = new Float64Array(n);
    this.#widths = new Float64Array(n - 1);
    const m = degree + 1;
    this.#stride = 4 * m;
    this.#coeffs = new Float64Array((n - 1) * this.#stride);
    for (let i = 0; i < n; i++) this.#times[i] = this.knots[i].t;
    // the same number of knots (a drag): every segment copied at once, the changed ones written over
    const whole = prev !== null && prev.knots.length === n;
    if (whole) this.#coeffs.set(prev.#coeffs);
    const same = (i: number): boolean => prev !== null && i < prev.knots.length && this.knots[i] === prev.knots[i];
    for (let i = 0; i + 1 < n; i++) {
      const h = this.#times[i + 1] - this.#times[i];
      if (!Number.isFinite(h)) {
        throw new RangeError(
          `${name}: knots[${i + 1}].t − knots[${i}].t must be finite (got ${describe(this.knots[i + 1].t)} − ${describe(this.knots[i].t)})`,
        );
      }
      this.#widths[i] = h;
      const o = i * this.#stride;
      if (same(i) && same(i + 1)) {
        if (!whole) this.#coeffs.set(prev!.#coeffs.subarray(o, o + this.#stride), o);
      } else writeExpansions(write, this.knots[i], this.knots[i + 1], degree, this.#coeffs, o, i, name);
    }
  }

  /** Segment i's coefficients about its start (`end` false) or its end, as frozen views. */
  #view(i: number, end: boolean): SegmentCoefficients {
    const list = end ? this.#endViews : this.#views;
    const m = this.degree + 1, p = i * this.#stride + (end ? 2 * m : 0);
    return (list[i] ??= Object.freeze({ x: this.#coeffs.subarray(p, p + m), y: this.#coeffs.subarray(p + m, p + 2 * m) }));
  }

  #index(t: number): number {
    const times = this.#times;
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
   * The expansion of segment i that evaluates t: the offset of its x coefficients, and t's
   * parameter in it — τ about the start (τ < ½), else u = (t − t(i+1))/h about the end.
   */
  #nearer(i: number, t: number): [offset: number, x: number] {
    const tau = (t - this.#times[i]) / this.#widths[i];
    return tau < 0.5 ? [i * this.#stride, tau] : [i * this.#stride + 2 * (this.degree + 1), (t - this.#times[i + 1]) / this.#widths[i]];
  }

  #overflow(where: string, t: number, what: string): never {
    throw new RangeError(
      `${this.#name}.${where}: t = ${describe(t)} is outside the domain: ${what} exceeds the double range (±${describe(Number.MAX_VALUE)}); [start, end] = [${describe(this.start)}, ${describe(this.end)}]`,
    );
  }

  /**
   * The segment that evaluates time t: the i with t_i ≤ t < t(i+1) (binary search), clamped to
   * [0, segmentCount − 1]. At an interior knot it is the segment that starts there.
   */
  segmentIndex(t: number): number {
    return this.#index(requireFinite(t, "t", `${this.#name}.segmentIndex`));
  }

  /**
   * Power-basis coefficients (c0..c(degree)) of segment i in its local τ ∈ [0, 1], expanded
   * about the segment's start. Read-only views into the curve's own storage: do not write.
   */
  coefficients(i: number): SegmentCoefficients {
    return this.#view(this.#checkSegment(i, "coefficients"), false);
  }

  /**
   * The same segment expanded about its end: coefficients d0..d(degree) in u = τ − 1 ∈ [−1, 0],
   * c = Σ dj u^j, so d0 = p1, d1 = v1·h, d2 = a1·h²/2 (quintic). Read-only views, no copy.
   */
  endCoefficients(i: number): SegmentCoefficients {
    return this.#view(this.#checkSegment(i, "endCoefficients"), true);
  }

  #checkSegment(i: number, where: string): number {
    if (!Number.isInteger(i) || i < 0 || i >= this.segmentCount) {
      throw new RangeError(
        `${this.#name}.${where}: i must be a whole number in 0..${this.segmentCount - 1} (got ${describe(i)})`,
      );
    }
    return i;
  }

  /**
   * The point c(t), any finite t whose point is within the double range (extrapolating outside
   * [start, end]; RangeError beyond). Horner about the nearer end of the segment: a few ulps of
   * the segment's coefficients, c(knot.t) = knot.p exactly.
   */
  point(t: number): Vec2 {
    // Written out (no evaluate(), no nearer() pair): the hot path of every lookup, 3× faster (core bench).
    if (!Number.isFinite(t)) requireFinite(t, "t", `${this.#name}.point`);
    const i = this.#index(t);
    const h = this.#widths[i];
    const d = this.degree;
    let tau = (t - this.#times[i]) / h;
    let ox = i * this.#stride;
    if (tau >= 0.5) {
      tau = (t - this.#times[i + 1]) / h;
      ox += 2 * (d + 1);
    }
    const c = this.#coeffs;
    const oy = ox + d + 1;
    let x = c[ox + d], y = c[oy + d];
    for (let j = d - 1; j >= 0; j--) {
      x = x * tau + c[ox + j];
      y = y * tau + c[oy + j];
    }
    if (x - x !== 0 || y - y !== 0) this.#overflow("point", t, "c(t)");
    return [x, y];
  }

  /**
   * The `order`-th derivative d^k c/dt^k at t (length per unit t^k), any finite t; order 0 is
   * the point, orders above the degree give [0, 0]. Horner on the differentiated coefficients of
   * the nearer end's expansion, then divided by h^k (stepwise where h^k over/underflows): at a
   * knot, orders 0–2 give the knot's p (exactly), v and a (quintic) to a few ulps. RangeError
   * where the derivative exceeds the double range.
   */
  derivative(t: number, order: number): Vec2 {
    const where = `${this.#name}.derivative`;
    requireFinite(t, "t", where);
    requireOrder(order, "order", where);
    return order > this.degree ? [0, 0] : this.#evaluate("derivative", t, order);
  }

  /** The `order`-th derivative (≤ degree) at a finite t, for `point` and `derivative` (`where`: which, for the overflow message). */
  #evaluate(where: "point" | "derivative", t: number, order: number): Vec2 {
    const i = this.#index(t);
    const h = this.#widths[i];
    const [ox, x] = this.#nearer(i, t);
    const oy = ox + this.degree + 1;
    let dx = uncheckedHornerDerivative(this.#coeffs, ox, this.degree, x, order);
    let dy = uncheckedHornerDerivative(this.#coeffs, oy, this.degree, x, order);
    const s = Math.pow(h, order);
    if (Number.isFinite(s) && s >= MIN_NORMAL) {
      dx /= s;
      dy /= s;
    } else if (x === 0 && 2 * order < this.degree) {
      // at a knot with h^k subnormal, v·h, a·h² (j·h³, s·h⁴) lost bits: the knot's own data are the answer
      const k = this.knots[ox === i * this.#stride ? i : i + 1];
      const w = [k.v, k.a, k.j, k.s][order - 1] ?? [0, 0];
      return [w[0], w[1]];
    } else {
      for (let k = 0; k < order; k++) {
        dx /= h;
        dy /= h;
      }
    }
    if (isNonFinite(dx) || isNonFinite(dy)) this.#overflow(where, t, where === "point" ? "c(t)" : `the order-${order} derivative`);
    return [dx, dy];
  }

  /**
   * Evaluates the `order`-th derivative (default 0, the point) at every t of `ts` and writes
   * x, y interleaved into `out` (out[2k], out[2k+1]); returns `out`. Allocation-free: inline
   * Horner about the nearer end (as `point`), the current segment is cached and walked forward,
   * so sorted `ts` cost O(1) each. `out` must hold 2·ts.length numbers. Same accuracy and
   * domain as `point` / `derivative` (RangeError at the first t whose value overflows).
   */
  sample(ts: ArrayLike<number>, out: Float64Array, order = 0): Float64Array {
    const where = `${this.#name}.sample`;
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
    const times = this.#times, widths = this.#widths, c = this.#coeffs, stride = this.#stride;
    const last = times.length - 2;
    const row = order * (MAX_DEGREE + 1);
    const fall = FALLING; // one binding lookup, not one per term
    const far = 2 * (d + 1);
    let i = 0;
    let t0 = times[0], next = times[1], h = widths[0], scale = 1 / Math.pow(h, order);
    let stepwise = !(Number.isFinite(scale) && scale >= MIN_NORMAL);
    let base = 0;
    for (let k = 0; k < n; k++) {
      const t = ts[k];
      if (!Number.isFinite(t)) requireFinite(t, `ts[${k}]`, where);
      if ((t >= next && i < last) || (t < t0 && i > 0)) {
        if (t >= next) {
          do i++; while (i < last && t >= times[i + 1]);
        } else {
          i = this.#index(t);
        }
        t0 = times[i];
        next = times[i + 1];
        h = widths[i];
        scale = 1 / Math.pow(h, order);
        stepwise = !(Number.isFinite(scale) && scale >= MIN_NORMAL);
        base = i * stride;
      }
      let tau = (t - t0) / h;
      let ox = base;
      if (tau >= 0.5) {
        tau = (t - next) / h;
        ox += far;
      }
      const oy = ox + d + 1;
      let x = 0, y = 0;
      if (order === 0 && d === 5) {
        // the quintic's points, unrolled (the hot path of every curve drawn)
        x = c[ox] + tau * (c[ox + 1] + tau * (c[ox + 2] + tau * (c[ox + 3] + tau * (c[ox + 4] + tau * c[ox + 5]))));
        y = c[oy] + tau * (c[oy + 1] + tau * (c[oy + 2] + tau * (c[oy + 3] + tau * (c[oy + 4] + tau * c[oy + 5]))));
      } else if (order === 0) {
        for (let j = d; j >= 0; j--) {
          x = x * tau + c[ox + j];
          y = y * tau + c[oy + j];
        }
      } else {
        for (let j = d; j >= order; j--) {
          const f = fall[row + j];
          x = x * tau + c[ox + j] * f;
          y = y * tau + c[oy + j] * f;
        }
        if (stepwise) {
          for (let r = 0; r < order; r++) {
            x /= h;
            y /= h;
          }
        } else {
          x *= scale;
          y *= scale;
        }
      }
      if (x - x !== 0 || y - y !== 0) this.#overflow("sample", t, `the order-${order} value`);
      out[2 * k] = x;
      out[2 * k + 1] = y;
    }
    return out;
  }

  /**
   * Arc length ∫ |c′(t)| dt from `from` to `to` (defaults start, end; any finite times,
   * extrapolating outside; negative if to < from). Split at the knots, at each segment's middle
   * (each half integrated in the expansion about its nearer end, so a stop at either end is
   * resolved alike) and at the speed's local extrema, each piece integrated by adaptive 8-point
   * Gauss–Legendre (see `segmentArcLength`) to a total absolute tolerance of 1e-10 × a first
   * estimate of the length: relative error ≲ 1e-9, usually ~1e-14. RangeError if the length
   * exceeds the double range.
   */
  arcLength(from?: number, to?: number): number {
    const where = `${this.#name}.arcLength`;
    const a = from === undefined ? this.start : requireFinite(from, "from", where);
    const b = to === undefined ? this.end : requireFinite(to, "to", where);
    if (b < a) return -this.arcLength(b, a);
    if (a === b) return 0;
    const total = chainArcLength(this.#coeffs, this.#times, this.#widths, this.#stride, this.degree, this.#index(a), this.#index(b), a, b);
    if (isNonFinite(total)) this.#overflow("arcLength", b, "the arc length from `from`");
    return total;
  }

  /**
   * Signed curvature (x′y″ − y′x″)/|c′|³ at t (units 1/length; positive turning
   * counter-clockwise), any finite t: finite and accurate to a few ulps of the cross product's
   * rounding for any finite curve (computed scaled, in the nearer end's expansion, in reversed
   * form far outside; see `polynomialCurvature`); underflows to 0 only where |κ| < 2^−1074, saturates at ±MAX_VALUE above it.
   * Infinity where c′(t) = [0, 0] exactly (undefined there).
   */
  curvature(t: number): number {
    requireFinite(t, "t", `${this.#name}.curvature`);
    const i = this.#index(t);
    const [ox, x] = this.#nearer(i, t);
    if (x === 0) return this.#knotCurvature(i, ox);
    // τ-derivatives suffice: the curvature does not depend on the parametrization's speed.
    return polynomialCurvature(this.#coeffs, ox, ox + this.degree + 1, this.degree, x);
  }

  /** κ at the knot where the expansion at ox starts: from the knot's v (and a, quintic), as `derivative` reads them. */
  #knotCurvature(i: number, ox: number): number {
    const k = this.knots[ox === i * this.#stride ? i : i + 1];
    if (this.degree >= 5) return scaledCurvature(k.v[0], k.v[1], k.a[0], k.a[1], 0);
    // c″ = 2·c2/h² (the cubic's own acceleration), with h's power of two applied exactly
    const h = this.#widths[i], eh = exponentOf(h), f = ldexp(h, -eh);
    const oy = ox + this.degree + 1;
    return scaledCurvature(k.v[0], k.v[1], (2 * this.#coeffs[ox + 2]) / (f * f), (2 * this.#coeffs[oy + 2]) / (f * f), -2 * eh);
  }

  /**
   * Exact bounding box of the curve over [start, end] (no extrapolation): per segment, the
   * extremes of x(τ) and y(τ) at τ = 0, 1 and at the roots of x′, y′ in [0, 1] (see
   * `polynomialRange`), and the knots' own positions (exact). Error: rounding only.
   */
  bounds(): Bounds {
    let xmin = Infinity, xmax = -Infinity, ymin = Infinity, ymax = -Infinity;
    const d = this.degree;
    for (let i = 0; i < this.segmentCount; i++) {
      const ox = i * this.#stride;
      const [x0, x1] = polynomialRange(this.#coeffs, ox, d, 0, 1);
      const [y0, y1] = polynomialRange(this.#coeffs, ox + d + 1, d, 0, 1);
      xmin = Math.min(xmin, x0);
      xmax = Math.max(xmax, x1);
      ymin = Math.min(ymin, y0);
      ymax = Math.max(ymax, y1);
    }
    for (const k of this.knots) {
      xmin = Math.min(xmin, k.p[0]);
      xmax = Math.max(xmax, k.p[0]);
      ymin = Math.min(ymin, k.p[1]);
      ymax = Math.max(ymax, k.p[1]);
    }
    return { xmin, xmax, ymin, ymax };
  }
}
