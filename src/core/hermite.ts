/**
 * Hermite segments of any odd degree 2k + 1, k = 1..4 (cubic, quintic, septic, nonic): each
 * segment meets its two knots' derivatives 0..k (p, v, a, the jerk j, the snap s), so a chain is
 * C^k. Evaluated as the quintic is: the basis in power form (from the exact one, rounded once),
 * the segment's coefficients written in p1 − p0 and the scaled derivatives, Horner about the
 * nearer end (`PiecewiseCurve`).
 */

import { hermiteBasisMatrix } from "./exact-hermite";
import type { Knot } from "./knot";
import { PiecewiseCurve, type CoefficientWriter } from "./piecewise";
import { toNumber } from "./rational";
import { requireFiniteCoefficients } from "./segment";
import type { Vec2 } from "./vec";

const TABLES: (readonly (readonly number[])[] | undefined)[] = [];

function requireK(k: unknown, where: string): number {
  if (k !== 1 && k !== 2 && k !== 3 && k !== 4) throw new RangeError(`${where}: k must be 1, 2, 3 or 4 (got ${String(k)})`);
  return k;
}

/**
 * The degree-(2k + 1) Hermite basis in doubles, k = 1..4: row i holds the coefficients of 1, τ, …,
 * τ^(2k+1) of H_i (data order p0, v0, …, k-th derivative at 0, then k-th … v1, p1 at 1, as in
 * `hermiteConditions`), each the double nearest the exact rational of `hermiteBasisMatrix(k)`.
 * Computed once per k, on first use; frozen.
 */
export function hermiteBasisTable(k: number): readonly (readonly number[])[] {
  requireK(k, "hermiteBasisTable");
  return (TABLES[k] ??= Object.freeze(hermiteBasisMatrix(k).map((row) => Object.freeze(row.map(toNumber)))));
}

const ZERO: Vec2 = [0, 0];

/** Knot k's derivative of order r (0..4): p, v, a, j, s; an absent j or s is [0, 0]. */
function knotDerivative(knot: Knot, r: number): Vec2 {
  return (r === 0 ? knot.p : r === 1 ? knot.v : r === 2 ? knot.a : r === 3 ? knot.j : knot.s) ?? ZERO;
}

/**
 * The coefficient writer of degree-(2k + 1) Hermite segments for `PiecewiseCurve`: segment k0 → k1
 * (h = k1.t − k0.t) as x0..x(2k+1), y0..y(2k+1) at out[offset..], from the data d_r·h^r at each end,
 * r = 0..k. Written as c0 = p0 and c_j = (p1 − p0)·H_last[j] + Σ d_r h^r·H_r[j] (j ≥ 1; the H0
 * term folded into p1 − p0, as the quintic's writer does), so rounding scales with the segment's
 * size, not its distance from the origin. RangeError if a coefficient overflows.
 */
export function hermiteWriter(k: number): CoefficientWriter {
  const table = hermiteBasisTable(k);
  const n = 2 * k + 2;
  const last = table[n - 1];
  return (k0, k1, out, offset) => {
    const h = k1.t - k0.t;
    for (let d = 0; d < 2; d++) {
      const o = offset + d * n;
      const p0 = k0.p[d];
      const dp = k1.p[d] - p0;
      for (let j = 0; j < n; j++) out[o + j] = j === 0 ? p0 : dp * last[j];
      let hr = 1;
      for (let r = 1; r <= k; r++) {
        hr *= h;
        const start = knotDerivative(k0, r)[d] * hr, end = knotDerivative(k1, r)[d] * hr;
        const rowStart = table[r], rowEnd = table[n - 1 - r];
        for (let j = 1; j < n; j++) out[o + j] += start * rowStart[j] + end * rowEnd[j];
      }
    }
    requireFiniteCoefficients("hermiteWriter", out, offset, 2 * n);
  };
}

/**
 * A chain of Hermite segments of degree 2k + 1 (k = 1..4), one between each pair of knots,
 * meeting each knot's derivatives 0..k in the global t: p, v (k ≥ 1), a (k ≥ 2), the jerk `j`
 * (k ≥ 3) and the snap `s` (k = 4), an absent `j` or `s` counting as [0, 0]; hence C^k in t for
 * any knot spacing (k = 3, the septic: the jerk is continuous where the quintic's jumps). k = 2 is
 * the quintic of `QuinticSpline` (the same coefficients up to rounding) and k = 1 the cubic of
 * `CubicHermiteSpline`. Same evaluation API and domain as `PiecewiseCurve`; orders above k at an
 * interior knot come from the segment that starts there. Immutable.
 */
export class HermiteSpline extends PiecewiseCurve {
  /** Derivatives matched at each knot, 1..4; the degree is 2k + 1. */
  readonly k: number;

  /**
   * `knots`: two or more, t strictly increasing, every field finite (see `checkKnot`; a and j may
   * be given for k < 3 and are then unused), each segment within the domain of `PiecewiseCurve`;
   * `k`: 1, 2, 3 or 4. Throws RangeError/TypeError otherwise. `previous`: an earlier spline (of
   * the same k to count) whose segments with unchanged knots are copied (same result).
   */
  constructor(knots: readonly Knot[], k: number, previous: HermiteSpline | null = null) {
    const kk = requireK(k, "HermiteSpline");
    super("HermiteSpline", 2 * kk + 1, knots, hermiteWriter(kk), previous);
    this.k = kk;
    if (new.target === HermiteSpline) Object.freeze(this);
  }
}
