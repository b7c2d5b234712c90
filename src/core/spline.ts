/**
 * The C² piecewise quintic Hermite curve through a list of knots.
 */

import type { Knot } from "./knot";
import { PiecewiseCurve } from "./piecewise";
import { quinticBezier, writeQuinticCoefficients } from "./segment";
import type { Vec2 } from "./vec";

/**
 * A chain of quintic Hermite segments, one between each pair of consecutive knots, meeting
 * each knot's position, velocity and acceleration (derivatives in the global t), hence C² in t
 * for any knot spacing. Segment i is the notes' unit curve in τ = (t − ti)/h with the data
 * p, v·h, a·h²; it is converted once to power-basis coefficients about each end and
 * evaluated by Horner about the nearer end.
 * Immutable: the knots are validated and frozen copies.
 *
 * Times: any finite t; outside [start, end] the end segments extrapolate. Derivative orders
 * 3–5 at an interior knot come from the segment that starts there (the last one at `end`).
 */
export class QuinticSpline extends PiecewiseCurve {
  /**
   * Two or more knots, t strictly increasing, all fields finite, each segment's coefficients
   * within the domain of `PiecewiseCurve`; throws RangeError/TypeError otherwise. Where h² is
   * subnormal (h < 2^−511 ≈ 1.5e-154) a·h² loses precision inside the segment, but
   * `derivative(knot.t, k ≤ 2)` still returns the knot's own data. `previous`: an earlier spline
   * whose segments with unchanged knots are copied (same result, see `PiecewiseCurve`).
   */
  constructor(knots: readonly Knot[], previous: QuinticSpline | null = null) {
    super("QuinticSpline", 5, knots, writeQuinticCoefficients, previous);
    if (new.target === QuinticSpline) Object.freeze(this);
  }

  /** Each segment as its six Bézier control points (same curve on τ ∈ [0, 1]); new arrays each call. */
  bezier(): Vec2[][] {
    const out: Vec2[][] = [];
    for (let i = 0; i < this.segmentCount; i++) out.push(quinticBezier(this.knots[i], this.knots[i + 1]));
    return out;
  }
}
