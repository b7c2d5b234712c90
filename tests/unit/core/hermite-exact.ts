// The quintic Hermite segment in exact rationals, straight from the notes' basis (§9.2):
// c(τ) = H0 p0 + H1 v0·h + H2 a0·h² + H3 a1·h² + H4 v1·h + H5 p1, τ = (t − t0)/h.
import type { Knot } from "../../../src/core/index";
import { add, div, fromDouble, mul, polyAt, polyDiff, q, sub, toDouble, type Q } from "./rational";

const half = q(1n, 2n);
const int = (n: number): Q => q(BigInt(n));
/** Rows H0..H5, coefficients of τ^0..τ^5, as exact rationals (written out from the notes, not from the code). */
const BASIS: Q[][] = [
  [int(1), int(0), int(0), int(-10), int(15), int(-6)],
  [int(0), int(1), int(0), int(-6), int(8), int(-3)],
  [int(0), int(0), half, q(-3n, 2n), q(3n, 2n), q(-1n, 2n)],
  [int(0), int(0), int(0), half, int(-1), half],
  [int(0), int(0), int(0), int(-4), int(7), int(-3)],
  [int(0), int(0), int(0), int(10), int(-15), int(6)],
];

/** Exact τ-coefficients of axis d of the segment k0 → k1, and h. */
export function exactCoefficients(k0: Knot, k1: Knot, d: number): { c: Q[]; h: Q } {
  const h = sub(fromDouble(k1.t), fromDouble(k0.t));
  const h2 = mul(h, h);
  const data = [
    fromDouble(k0.p[d]), mul(fromDouble(k0.v[d]), h), mul(fromDouble(k0.a[d]), h2),
    mul(fromDouble(k1.a[d]), h2), mul(fromDouble(k1.v[d]), h), fromDouble(k1.p[d]),
  ];
  const c: Q[] = [];
  for (let j = 0; j < 6; j++) {
    let s = q(0n);
    for (let i = 0; i < 6; i++) s = add(s, mul(BASIS[i][j], data[i]));
    c.push(s);
  }
  return { c, h };
}

/** Exact d^k c_d / dt^k at the double time t (any t: extrapolates). */
export function exactDerivative(k0: Knot, k1: Knot, t: number, k: number, d: number): Q {
  const { c, h } = exactCoefficients(k0, k1, d);
  const tau = div(sub(fromDouble(t), fromDouble(k0.t)), h);
  let r = polyAt(polyDiff(c, k), tau);
  for (let j = 0; j < k; j++) r = div(r, h);
  return r;
}

/** The same, rounded to the nearest double. */
export function exactDerivativeDouble(k0: Knot, k1: Knot, t: number, k: number, d: number): number {
  return toDouble(exactDerivative(k0, k1, t, k, d));
}

/** Exact Taylor coefficients about τ = τ0 (rounded to doubles): D_j = c^(j)(τ0)/j!, in τ units. */
export function taylorAbout(k0: Knot, k1: Knot, tau0: number, d: number): number[] {
  const { c } = exactCoefficients(k0, k1, d);
  const out: number[] = [];
  let fact = 1n;
  for (let j = 0; j < 6; j++) {
    if (j > 0) fact *= BigInt(j);
    out.push(toDouble(div(polyAt(polyDiff(c, j), fromDouble(tau0)), q(fact))));
  }
  return out;
}
