import { CubicHermiteSpline, QuinticSpline, type Knot } from "../core/index";
import { segmentTime, timeKnots } from "../model/interval-time";
import type { AppState } from "../model/state";

/**
 * The quintic spline of a state's knots, the same curve in the applet's time, and its cubic
 * comparison, built once per knots array (states share unchanged arrays), each from the last one
 * (a drag of one knot writes two segments of a long chain again, not all).
 */
export class CurveCache {
  #quinticOf: { knots: readonly Knot[]; spline: QuinticSpline } | null = null;
  #cubicOf: { knots: readonly Knot[]; spline: CubicHermiteSpline } | null = null;
  #timedOf: { knots: readonly Knot[]; interval: readonly number[]; spline: QuinticSpline } | null = null;

  /** The quintic spline through `knots`. */
  quintic(knots: readonly Knot[]): QuinticSpline {
    if (this.#quinticOf?.knots !== knots) this.#quinticOf = { knots, spline: new QuinticSpline(knots, this.#quinticOf?.spline) };
    return this.#quinticOf.spline;
  }

  /** The curve as a function of the applet's time t (exercise 3's interval applied, see timeKnots); else `quintic`. */
  timed(state: AppState): QuinticSpline {
    if (segmentTime(state) === null) return this.quintic(state.knots);
    const c = this.#timedOf;
    if (c?.knots !== state.knots || c.interval !== state.interval) {
      this.#timedOf = { knots: state.knots, interval: state.interval, spline: new QuinticSpline(timeKnots(state), c?.spline) };
    }
    return this.#timedOf!.spline;
  }

  /** The cubic Hermite spline with the same p and v. */
  cubic(knots: readonly Knot[]): CubicHermiteSpline {
    if (this.#cubicOf?.knots !== knots) this.#cubicOf = { knots, spline: new CubicHermiteSpline(knots, this.#cubicOf?.spline) };
    return this.#cubicOf.spline;
  }
}
