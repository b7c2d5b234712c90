/**
 * Hermite basis functions in power form (MA 323 course notes, Day 09, §9.1–9.2).
 *
 * Rows are basis functions, columns the coefficients of 1, τ, τ², …: `H(τ) = Σ_j row[j] τ^j`.
 */

import { hermiteBasisTable } from "./hermite";
import { FALLING, hornerDerivative, MAX_DEGREE } from "./segment";
import { describe, requireFinite, requireOrder } from "./validate";

/**
 * Quintic Hermite basis, order H0..H5 = weights of p0, v0, a0, a1, v1, p1 (notes §9.2):
 * H0 = 1 − 10τ³ + 15τ⁴ − 6τ⁵, H1 = τ − 6τ³ + 8τ⁴ − 3τ⁵, H2 = ½τ² − 3⁄2τ³ + 3⁄2τ⁴ − ½τ⁵,
 * H3 = ½τ³ − τ⁴ + ½τ⁵, H4 = −4τ³ + 7τ⁴ − 3τ⁵, H5 = 10τ³ − 15τ⁴ + 6τ⁵.
 */
export const QUINTIC_BASIS: readonly (readonly number[])[] = Object.freeze([
  Object.freeze([1, 0, 0, -10, 15, -6]),
  Object.freeze([0, 1, 0, -6, 8, -3]),
  Object.freeze([0, 0, 0.5, -1.5, 1.5, -0.5]),
  Object.freeze([0, 0, 0, 0.5, -1, 0.5]),
  Object.freeze([0, 0, 0, -4, 7, -3]),
  Object.freeze([0, 0, 0, 10, -15, 6]),
]);

/**
 * Cubic Hermite basis, order H0..H3 = weights of p0, v0, v1, p1 (notes §9.1):
 * H0 = 1 − 3τ² + 2τ³, H1 = τ − 2τ² + τ³, H2 = −τ² + τ³, H3 = 3τ² − 2τ³.
 */
export const CUBIC_BASIS: readonly (readonly number[])[] = Object.freeze([
  Object.freeze([1, 0, -3, 2]),
  Object.freeze([0, 1, -2, 1]),
  Object.freeze([0, 0, -1, 1]),
  Object.freeze([0, 0, 3, -2]),
]);

/**
 * The largest |t| at which every basis function's `order`-th derivative is surely finite:
 * (MAX / Σ_j |c_j|·j!/(j−order)!)^(1/(degree − order)), the sum over the table's worst row.
 */
function domainBound(table: readonly (readonly number[])[], order: number): number {
  const degree = table.length - 1;
  if (order >= degree) return Number.MAX_VALUE;
  let worst = 0;
  for (const row of table) {
    let sum = 0;
    for (let j = order; j <= degree; j++) sum += Math.abs(row[j] * FALLING[order * (MAX_DEGREE + 1) + j]);
    worst = Math.max(worst, sum);
  }
  return Math.pow(Number.MAX_VALUE / worst, 1 / (degree - order));
}

/** domainBound for each table and order 0..MAX_DEGREE, computed once per table on first use. */
const BOUNDS = new Map<readonly (readonly number[])[], number[]>();

function evaluate(table: readonly (readonly number[])[], t: unknown, derivative: unknown, where: string): number[] {
  const tau = requireFinite(t, "t", where);
  const order = requireOrder(derivative, "derivative", where);
  const degree = table.length - 1;
  if (order <= MAX_DEGREE) {
    let bounds = BOUNDS.get(table);
    if (!bounds) BOUNDS.set(table, (bounds = Array.from({ length: MAX_DEGREE + 1 }, (_, k) => domainBound(table, k))));
    const bound = bounds[order];
    if (Math.abs(tau) > bound) {
      throw new RangeError(`${where}: t must satisfy |t| ≤ ${describe(bound)} for derivative ${order} (got ${describe(tau)}): the values would overflow`);
    }
  }
  return table.map((row) => hornerDerivative(row, 0, degree, tau, order));
}

/**
 * The six quintic Hermite basis functions (or their `derivative`-th derivatives) at `t`:
 * `[H0, H1, H2, H3, H4, H5]`, the weights of p0, v0, a0, a1, v1, p1. Defined on t ∈ [0, 1];
 * any finite t extrapolates up to |t| ≈ 1e61 (the bound for order 0; RangeError beyond, where
 * the values overflow). Exact coefficients, Horner evaluation: error a few ulp of the largest
 * term. Derivative orders above 5 give zeros.
 */
export function quinticBasis(t: number, derivative = 0): number[] {
  return evaluate(QUINTIC_BASIS, t, derivative, "quinticBasis");
}

/**
 * The four cubic Hermite basis functions (or a derivative) at `t`: `[H0, H1, H2, H3]`, the
 * weights of p0, v0, v1, p1. Defined on t ∈ [0, 1]; any finite t extrapolates up to
 * |t| ≈ 3e102 (order 0; RangeError beyond). Horner evaluation, error a few ulp. Derivative
 * orders above 3 give zeros.
 */
export function cubicBasis(t: number, derivative = 0): number[] {
  return evaluate(CUBIC_BASIS, t, derivative, "cubicBasis");
}

/**
 * The 2k + 2 Hermite basis functions of degree 2k + 1 (k = 1..4), or a derivative, at `t`: the
 * weights of the data in `hermiteConditions(k)`'s order (k = 3, the septic: p0, v0, a0, j0, j1,
 * a1, v1, p1). Defined on t ∈ [0, 1]; extrapolates while the values stay finite (RangeError
 * beyond). Horner on `hermiteBasisTable(k)`: error a few ulp of the largest term.
 */
export function hermiteBasis(k: number, t: number, derivative = 0): number[] {
  return evaluate(hermiteBasisTable(k), t, derivative, "hermiteBasis");
}
