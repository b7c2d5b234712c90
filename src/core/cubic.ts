/**
 * The C¹ piecewise cubic Hermite curve through the same knots' positions and velocities, for
 * comparing with the quintic (accelerations are ignored).
 */

import type { Knot } from "./knot";
import { PiecewiseCurve } from "./piecewise";
import { requireFiniteCoefficients } from "./segment";
import type { Vec2 } from "./vec";

/**
 * Writes the cubic segment k0 → k1 (p, v·h only) in τ ∈ [0, 1] as x0..x3, y0..y3 at
 * `out[offset..offset+7]`, from the notes' §9.1 coefficients (as corrected):
 * c2 = 3p1 − 3p0 − 2v0 − v1, c3 = −2p1 + 2p0 + v0 + v1. No validation of the knots;
 * RangeError if a coefficient overflows.
 */
export function writeCubicCoefficients(k0: Knot, k1: Knot, out: Float64Array, offset: number): void {
  const h = k1.t - k0.t;
  for (let d = 0; d < 2; d++) {
    const p0 = k0.p[d], v0 = k0.v[d] * h, p1 = k1.p[d], v1 = k1.v[d] * h;
    const o = offset + d * 4;
    out[o] = p0;
    out[o + 1] = v0;
    const dp = p1 - p0; // as in the quintic: rounding relative to the segment's size
    out[o + 2] = 3 * dp - 2 * v0 - v1;
    out[o + 3] = -2 * dp + v0 + v1;
  }
  requireFiniteCoefficients("writeCubicCoefficients", out, offset, 8);
}

/**
 * A chain of cubic Hermite segments meeting each knot's p and v (in the global t, same time
 * scaling as `QuinticSpline`: segment data p, v·h), hence C¹. Same evaluation API as the
 * quintic; derivative orders above 3 are zero; order 2 and 3 jump at interior knots and are
 * taken from the segment that starts there. Knots are validated in full (a must be finite too)
 * and frozen.
 */
export class CubicHermiteSpline extends PiecewiseCurve {
  /**
   * Two or more knots, t strictly increasing, all fields finite, within the domain of
   * `PiecewiseCurve`; `a` is not used. Throws RangeError/TypeError otherwise. `previous`: an
   * earlier cubic spline whose segments with unchanged knots are copied (same result).
   */
  constructor(knots: readonly Knot[], previous: CubicHermiteSpline | null = null) {
    super("CubicHermiteSpline", 3, knots, writeCubicCoefficients, previous);
    if (new.target === CubicHermiteSpline) Object.freeze(this);
  }

  /**
   * Each segment as its four cubic Bézier control points p0, p0 + v0·h/3, p1 − v1·h/3, p1
   * (ready for a canvas `bezierCurveTo`); new arrays each call.
   */
  bezier(): Vec2[][] {
    const out: Vec2[][] = [];
    for (let i = 0; i < this.segmentCount; i++) {
      const k0 = this.knots[i], k1 = this.knots[i + 1];
      const s = (k1.t - k0.t) / 3;
      out.push([
        k0.p,
        [k0.p[0] + k0.v[0] * s, k0.p[1] + k0.v[1] * s],
        [k1.p[0] - k1.v[0] * s, k1.p[1] - k1.v[1] * s],
        k1.p,
      ]);
    }
    return out;
  }
}
