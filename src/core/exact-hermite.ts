/**
 * Hermite interpolation done exactly, in rationals: the basis of any odd degree from its end
 * conditions, a segment's power form, and exercise 1's quintic through six points. For the
 * answers a student checks by hand; the double-precision curve is `QuinticSpline`.
 */

import { add, div, integer, mul, sub, ZERO, type Rational } from "./rational";

/** A matrix of rationals, row by row. */
export type RationalMatrix = readonly (readonly Rational[])[];

/** The r-th derivative of τ^j at τ = e (e = 0 or 1): j!/(j−r)! · e^(j−r). */
function monomialDerivative(j: number, r: number, e: 0 | 1): Rational {
  if (j < r || (e === 0 && j !== r)) return ZERO;
  let f = 1;
  for (let s = 0; s < r; s++) f *= j - s;
  return integer(f);
}

/**
 * The end conditions of the degree-(2k+1) Hermite basis, k = 1..4, in the notes' order of the
 * data: derivatives 0..k at τ = 0, then k..0 at τ = 1 (k = 2: p0, v0, a0, a1, v1, p1). Entry
 * [i][j] is which derivative, at which end, data item i is: { end, order }.
 */
export function hermiteConditions(k: number): readonly { end: 0 | 1; order: number }[] {
  if (!Number.isInteger(k) || k < 1 || k > 4) throw new RangeError(`hermiteConditions: k must be 1, 2, 3 or 4 (got ${k})`);
  const start = Array.from({ length: k + 1 }, (_, r) => ({ end: 0 as const, order: r }));
  const finish = Array.from({ length: k + 1 }, (_, r) => ({ end: 1 as const, order: k - r }));
  return [...start, ...finish];
}

/**
 * The degree-(2k+1) Hermite basis exactly: row i holds the coefficients of 1, τ, …, τ^(2k+1) of
 * H_i, the function whose `hermiteConditions(k)[i]` value is 1 and every other end value and
 * derivative up to order k is 0 (k = 1: the cubic H0..H3 of §9.1; k = 2: the quintic of §9.2).
 * Algorithm: Gauss–Jordan on the condition matrix in rationals (the basis is its inverse, transposed).
 */
export function hermiteBasisMatrix(k: number): RationalMatrix {
  const conditions = hermiteConditions(k);
  const n = conditions.length;
  // C[row][j]: condition `row` applied to τ^j; the basis B satisfies C · Bᵀ = I
  const c = conditions.map(({ end, order }) => Array.from({ length: n }, (_, j) => monomialDerivative(j, order, end)));
  const inverse = invert(c);
  return Array.from({ length: n }, (_, i) => Array.from({ length: n }, (_, j) => inverse[j][i]));
}

/**
 * The end-condition table of the degree-(2k+1) basis, exactly: entry [r][i] is condition r of
 * `hermiteConditions(k)` (a derivative at τ = 0 or 1) applied to H_i — the notes' table of 1s and
 * 0s (§9.1–9.2), the identity matrix in this order. Computed from `hermiteBasisMatrix(k)`'s
 * coefficients, not assumed.
 */
export function hermiteEndValues(k: number): RationalMatrix {
  const basis = hermiteBasisMatrix(k);
  return hermiteConditions(k).map(({ end, order }) =>
    basis.map((row) => row.reduce((s, c, j) => add(s, mul(c, monomialDerivative(j, order, end))), ZERO)),
  );
}

/** The inverse of a square matrix of rationals (Gauss–Jordan, exact); RangeError if singular. */
export function invert(m: RationalMatrix): Rational[][] {
  const n = m.length;
  const a = m.map((row, i) => [...row, ...Array.from({ length: n }, (_, j) => integer(i === j ? 1 : 0))]);
  for (let col = 0; col < n; col++) {
    const pivot = a.findIndex((row, r) => r >= col && row[col].n !== 0n);
    if (pivot < 0) throw new RangeError("invert: the matrix is singular");
    [a[col], a[pivot]] = [a[pivot], a[col]];
    const p = a[col][col];
    a[col] = a[col].map((x) => div(x, p));
    for (let r = 0; r < n; r++) {
      if (r === col || a[r][col].n === 0n) continue;
      const f = a[r][col];
      a[r] = a[r].map((x, j) => sub(x, mul(f, a[col][j])));
    }
  }
  return a.map((row) => row.slice(n));
}

/**
 * A segment's power form, exactly: the coefficients of 1, τ, …, τ^(2k+1) on τ ∈ [0, 1] of
 * Σ data[i] · H_i(τ), for one coordinate, data in the order of `hermiteConditions(k)`
 * (quintic: p0, v0, a0, a1, v1, p1 — v and a per unit τ).
 */
export function exactPowerForm(data: readonly Rational[], k = 2): Rational[] {
  const basis = hermiteBasisMatrix(k);
  if (data.length !== basis.length) throw new RangeError(`exactPowerForm: expected ${basis.length} data values for k = ${k} (got ${data.length})`);
  return basis[0].map((_, j) => data.reduce((s, d, i) => add(s, mul(d, basis[i][j])), ZERO));
}

/** Exact Hermite data of one coordinate at one end: value, velocity and acceleration in t. */
export interface ExactEnd {
  p: Rational;
  v: Rational;
  a: Rational;
}

/**
 * Exercise 1 exactly, one coordinate: the quintic through (times[i], values[i]), i = 0..5, as
 * its value, first and second derivative (in t) at times[0] and times[5]. Times must be distinct.
 * Algorithm: the Vandermonde system in t solved by Gauss–Jordan in rationals.
 */
export function exactSixPoints(values: readonly Rational[], times: readonly Rational[]): [ExactEnd, ExactEnd] {
  if (values.length !== 6 || times.length !== 6) throw new RangeError("exactSixPoints: expected six values and six times");
  const powers = (t: Rational): Rational[] => {
    const row = [integer(1)];
    for (let j = 1; j < 6; j++) row.push(mul(row[j - 1], t));
    return row;
  };
  const inverse = invert(times.map(powers));
  const coef = inverse.map((row) => row.reduce((s, x, i) => add(s, mul(x, values[i])), ZERO));
  const at = (t: Rational): ExactEnd => {
    const deriv = (order: number): Rational => {
      let s = ZERO;
      for (let j = 5; j >= order; j--) {
        let f = 1;
        for (let r = 0; r < order; r++) f *= j - r;
        s = add(mul(s, t), mul(coef[j], integer(f))); // Horner on the derived coefficients
      }
      return s;
    };
    return { p: deriv(0), v: deriv(1), a: deriv(2) };
  };
  return [at(times[0]), at(times[5])];
}
