/**
 * Measurements of one polynomial segment stored as power-basis coefficients in τ:
 * arc length, signed curvature, exact extent. A segment's coefficients live in an array `c`,
 * x coefficients at `c[ox..ox+degree]`, y coefficients at `c[oy..oy+degree]`.
 */

import { gaussLegendre } from "./quadrature";
import { horner, hornerDerivative } from "./segment";

/**
 * Target relative error of arc lengths. The adaptive rule stops when two successive estimates
 * agree to this (an estimate of the error of the coarser one), so the delivered error is
 * typically far smaller; it is kept 10× below the promised 1e-9.
 */
export const ARC_LENGTH_TOLERANCE = 1e-10;

/** Deepest bisection of the adaptive rule (a piece 2^-48 of its start); then it accepts. */
const MAX_DEPTH = 48;

const RULE = gaussLegendre(8);

/** Speed |dc/dτ| at τ (τ-units: length per unit τ); hypot, so no overflow. */
export function speedAt(c: ArrayLike<number>, ox: number, oy: number, degree: number, tau: number): number {
  return Math.hypot(hornerDerivative(c, ox, degree, tau, 1), hornerDerivative(c, oy, degree, tau, 1));
}

/** ∫_a^b |dc/dτ| dτ by one 8-point Gauss–Legendre rule (exact if the speed were a degree ≤ 15 polynomial). */
export function gaussSpeed(c: ArrayLike<number>, ox: number, oy: number, degree: number, a: number, b: number): number {
  const half = 0.5 * (b - a);
  const mid = 0.5 * (a + b);
  const { nodes, weights } = RULE;
  let s = 0;
  for (let i = 0; i < nodes.length; i++) s += weights[i] * speedAt(c, ox, oy, degree, mid + half * nodes[i]);
  return s * half;
}

function adapt(
  c: ArrayLike<number>, ox: number, oy: number, degree: number,
  a: number, b: number, whole: number, tol: number, depth: number,
): number {
  const m = 0.5 * (a + b);
  const left = gaussSpeed(c, ox, oy, degree, a, m);
  const right = gaussSpeed(c, ox, oy, degree, m, b);
  const both = left + right;
  if (depth >= MAX_DEPTH || Math.abs(both - whole) <= tol) return both;
  return adapt(c, ox, oy, degree, a, m, left, 0.5 * tol, depth + 1) +
    adapt(c, ox, oy, degree, m, b, right, 0.5 * tol, depth + 1);
}

/**
 * The τ in (a, b) where the speed |dc/dτ| has a local extremum: roots of x′x″ + y′y″ (degree
 * 2·degree − 3). A near-cusp (speed dipping towards 0, where |dc/dτ| has a kink or nearly so)
 * is such a minimum; cutting there puts the kink at an end of a piece.
 */
export function speedExtrema(c: ArrayLike<number>, ox: number, oy: number, degree: number, a: number, b: number): number[] {
  if (degree < 2) return [];
  const n = 2 * degree - 3;
  const q = new Float64Array(n + 1);
  for (const o of [ox, oy]) {
    for (let i = 1; i <= degree; i++) {
      for (let j = 2; j <= degree; j++) q[i - 1 + j - 2] += i * c[o + i] * j * (j - 1) * c[o + j];
    }
  }
  return polynomialRoots(q, 0, n, a, b).filter((r) => r > a && r < b);
}

/**
 * Arc length ∫_a^b |dc/dτ| dτ of one segment (a ≤ b, any finite τ, extrapolating outside
 * [0, 1]), to absolute tolerance `tol`. The speed is smooth except at cusps (c′ = 0), where it
 * has a kink, and nearly so at near-cusps; so [a, b] is first cut at the speed's local extrema
 * (see `speedExtrema`), and each piece is integrated by adaptive Gauss–Legendre: the 8-point rule
 * on a piece is compared with the rule on its two halves, and halves whose difference exceeds
 * their share of `tol` (split in proportion to width) are bisected again, to depth 48.
 * A feature narrower than the pieces that the comparison does not see can still be missed: the
 * cut at extrema is what makes that unlikely.
 */
export function segmentArcLength(
  c: ArrayLike<number>, ox: number, oy: number, degree: number,
  a: number, b: number, tol: number,
): number {
  if (!(b > a)) return 0;
  const cuts = [a, ...speedExtrema(c, ox, oy, degree, a, b), b];
  let total = 0;
  for (let i = 0; i + 1 < cuts.length; i++) {
    const lo = cuts[i], hi = cuts[i + 1];
    const share = (tol * (hi - lo)) / (b - a);
    total += adapt(c, ox, oy, degree, lo, hi, gaussSpeed(c, ox, oy, degree, lo, hi), share, 0);
  }
  return total;
}

/**
 * Signed curvature (x′y″ − y′x″)/|c′|³ from first and second derivatives (any consistent
 * parametrization; units 1/length). Positive when the curve turns counter-clockwise. Where the
 * velocity vanishes exactly the curvature is undefined (generally unbounded): returns Infinity.
 */
export function signedCurvature(dx: number, dy: number, ddx: number, ddy: number): number {
  const speed = Math.hypot(dx, dy);
  if (speed === 0) return Infinity;
  return (dx * ddy - dy * ddx) / speed / speed / speed;
}

/**
 * Real roots of `Σ_{j≤degree} c[o+j] τ^j` in [lo, hi] (any degree), ascending, possibly repeated
 * at multiple roots. The critical points (roots of the derivative, recursively) cut [lo, hi] into
 * monotone pieces; each piece with a sign change is bisected to ~full precision. Never divides by
 * the leading coefficient, so vanishing high coefficients are harmless. An identically zero
 * polynomial has no isolated roots and gives [].
 */
export function polynomialRoots(c: ArrayLike<number>, o: number, degree: number, lo: number, hi: number): number[] {
  let n = degree;
  while (n > 0 && c[o + n] === 0) n--;
  if (n === 0) return [];
  if (n === 1) {
    const r = -c[o] / c[o + 1];
    return r >= lo && r <= hi ? [r] : [];
  }
  const d = new Float64Array(n);
  for (let j = 1; j <= n; j++) d[j - 1] = j * c[o + j];
  const cuts = [lo, ...polynomialRoots(d, 0, n - 1, lo, hi), hi];
  const f = (x: number): number => horner(c, o, n, x);
  const roots: number[] = [];
  for (let i = 0; i + 1 < cuts.length; i++) {
    let a = cuts[i], b = cuts[i + 1];
    let fa = f(a);
    const fb = f(b);
    if (fa === 0) {
      if (roots.length === 0 || roots[roots.length - 1] !== a) roots.push(a);
      continue;
    }
    if (fb === 0 || (fa < 0) === (fb < 0)) continue;
    for (let iter = 0; iter < 200; iter++) {
      const m = 0.5 * (a + b);
      if (m <= a || m >= b) break;
      const fm = f(m);
      if (fm === 0) { a = b = m; break; }
      if ((fm < 0) === (fa < 0)) { a = m; fa = fm; } else b = m;
    }
    roots.push(Math.abs(f(a)) <= Math.abs(f(b)) ? a : b);
  }
  if (f(hi) === 0 && roots[roots.length - 1] !== hi) roots.push(hi);
  return roots;
}

/**
 * Exact range [min, max] of `Σ c[o+j] τ^j` over τ ∈ [lo, hi]: the extremes of the values at the
 * ends and at the roots of the derivative (see `polynomialRoots`). Error: rounding of the values.
 */
export function polynomialRange(c: ArrayLike<number>, o: number, degree: number, lo: number, hi: number): [number, number] {
  const d = new Float64Array(Math.max(degree, 1));
  for (let j = 1; j <= degree; j++) d[j - 1] = j * c[o + j];
  let min = Infinity, max = -Infinity;
  for (const x of [lo, hi, ...polynomialRoots(d, 0, Math.max(degree - 1, 0), lo, hi)]) {
    const v = hornerDerivative(c, o, degree, x, 0);
    if (v < min) min = v;
    if (v > max) max = v;
  }
  return [min, max];
}
