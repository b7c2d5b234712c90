import { CubicHermiteSpline, QuinticSpline, type Knot } from "../core/index";

/** The quintic spline of a state's knots and its cubic comparison, built once per knots array (states share unchanged arrays). */
export class CurveCache {
  private quinticOf: { knots: readonly Knot[]; spline: QuinticSpline } | null = null;
  private cubicOf: { knots: readonly Knot[]; spline: CubicHermiteSpline } | null = null;

  /** The quintic spline through `knots`. */
  quintic(knots: readonly Knot[]): QuinticSpline {
    if (this.quinticOf?.knots !== knots) this.quinticOf = { knots, spline: new QuinticSpline(knots) };
    return this.quinticOf.spline;
  }

  /** The cubic Hermite spline with the same p and v. */
  cubic(knots: readonly Knot[]): CubicHermiteSpline {
    if (this.cubicOf?.knots !== knots) this.cubicOf = { knots, spline: new CubicHermiteSpline(knots) };
    return this.cubicOf.spline;
  }
}
