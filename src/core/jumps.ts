import { divPow } from "./poly";
import { hornerDerivative } from "./segment";
import type { PiecewiseCurve } from "./piecewise";

/** The jump of c^(order) at an interior knot: right limit − left limit, per axis, in units of t^−order. */
export interface KnotJump {
  /** Knot index (1 … knots.length − 2). */
  knot: number;
  /** |right − left| for orders 0..3: position, velocity, acceleration, jerk. */
  magnitude: [number, number, number, number];
}

/**
 * The jumps in c, c′, c″ and c‴ at each interior knot, from each side's own polynomial
 * (left segment's expansion about its end at u = 0, right segment's about its start at τ = 0,
 * derivatives divided by h^k), so each side reads its knot's own data. For a quintic
 * Hermite chain the first three are zero up to rounding and c‴ generally jumps (the chain is
 * C² and no more). Exact up to a few ulps of the knot data.
 */
export function knotJumps(curve: PiecewiseCurve): KnotJump[] {
  const out: KnotJump[] = [];
  const knots = curve.knots;
  for (let k = 1; k < knots.length - 1; k++) {
    const left = curve.endCoefficients(k - 1);
    const right = curve.coefficients(k);
    const hl = knots[k].t - knots[k - 1].t;
    const hr = knots[k + 1].t - knots[k].t;
    const magnitude = [0, 0, 0, 0] as [number, number, number, number];
    for (let order = 0; order < 4; order++) {
      const lx = divPow(hornerDerivative(left.x, 0, curve.degree, 0, order), hl, order);
      const ly = divPow(hornerDerivative(left.y, 0, curve.degree, 0, order), hl, order);
      const rx = divPow(hornerDerivative(right.x, 0, curve.degree, 0, order), hr, order);
      const ry = divPow(hornerDerivative(right.y, 0, curve.degree, 0, order), hr, order);
      magnitude[order] = Math.hypot(rx - lx, ry - ly);
    }
    out.push({ knot: k, magnitude });
  }
  return out;
}

/**
 * The left and right limits of c^(order) at interior knot k (1 … knots.length − 2), in units of
 * t^−order: the left from segment k − 1's expansion about its end (u = 0), the right from segment
 * k's about its start (τ = 0), each divided by its own h^order, so each reads the knot's own data
 * to a few ulps (quintic: equal for orders 0–2; c‴ generally differs). RangeError for another k.
 */
export function knotLimits(curve: PiecewiseCurve, k: number, order: number): { left: [number, number]; right: [number, number] } {
  const knots = curve.knots;
  if (!Number.isInteger(k) || k < 1 || k > knots.length - 2) throw new RangeError(`knotLimits: k must be an interior knot, 1..${knots.length - 2} (got ${k})`);
  const left = curve.endCoefficients(k - 1), right = curve.coefficients(k);
  const hl = knots[k].t - knots[k - 1].t, hr = knots[k + 1].t - knots[k].t;
  const side = (c: { x: ArrayLike<number>; y: ArrayLike<number> }, h: number): [number, number] => [
    divPow(hornerDerivative(c.x, 0, curve.degree, 0, order), h, order),
    divPow(hornerDerivative(c.y, 0, curve.degree, 0, order), h, order),
  ];
  return { left: side(left, hl), right: side(right, hr) };
}
