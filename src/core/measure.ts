/**
 * Measurements of one polynomial segment stored as power-basis coefficients in τ:
 * arc length, signed curvature, exact extent. A segment's coefficients live in an array `c`,
 * x coefficients at `c[ox..ox+degree]`, y coefficients at `c[oy..oy+degree]`.
 */

import { hypot, ldexp, maxExponent } from "./float";
import { gaussLegendre } from "./quadrature";
import { horner, hornerDerivative, MAX_DEGREE } from "./segment";
import { describe, requireFinite } from "./validate";

/**
 * Target relative error of arc lengths. The adaptive rule stops when two successive estimates
 * agree to this (an estimate of the error of the coarser one), so the delivered error is
 * typically far smaller; it is kept 10× below the promised 1e-9.
 */
export const ARC_LENGTH_TOLERANCE = 1e-10;

/** Deepest bisection of the adaptive rule (a piece 2^-48 of its start); then it accepts. */
const MAX_DEPTH = 48;

/**
 * Most bisections per piece: a guard against rounding noise that no tolerance can beat (e.g.
 * subnormal data), which would otherwise make the recursion exponential. Never reached by the
 * tests' random data at the default tolerance except in such degenerate cases.
 */
const MAX_SPLITS = 2000;
let splitsLeft = 0;

const RULE = gaussLegendre(8);

/** Scratch for the derivative coefficients x′ (0..MAX_DEGREE − 1) and y′ (from Y) of the segment being measured. */
const Y = MAX_DEGREE + 1;
const D = new Float64Array(2 * Y);

function loadDerivative(c: ArrayLike<number>, ox: number, oy: number, degree: number): void {
  D.fill(0);
  for (let j = 1; j <= degree; j++) {
    D[j - 1] = j * c[ox + j];
    D[Y + j - 1] = j * c[oy + j];
  }
}

/** |(x′, y′)| at τ from the loaded derivative coefficients: sqrt of squares, hypot if that over/underflows. */
function loadedSpeed(tau: number, n: number): number {
  let x = D[n], y = D[Y + n];
  for (let j = n - 1; j >= 0; j--) {
    x = x * tau + D[j];
    y = y * tau + D[Y + j];
  }
  const s = Math.sqrt(x * x + y * y);
  return s === Infinity || (s < 1e-150 && s !== 0) || (s === 0 && (x !== 0 || y !== 0)) ? hypot(x, y) : s;
}

/** 8-point Gauss–Legendre on [a, b] of the loaded speed (degree n − 1 derivative). */
function gaussLoaded(a: number, b: number, n: number): number {
  const half = 0.5 * (b - a);
  const mid = 0.5 * (a + b);
  const { nodes, weights } = RULE;
  let s = 0;
  for (let i = 0; i < nodes.length; i++) s += weights[i] * loadedSpeed(mid + half * nodes[i], n);
  return s * half;
}

/** ∫_a^b |dc/dτ| dτ by one 8-point Gauss–Legendre rule (exact if the speed were a degree ≤ 15 polynomial). */
export function gaussSpeed(c: ArrayLike<number>, ox: number, oy: number, degree: number, a: number, b: number): number {
  if (degree < 1) return 0;
  loadDerivative(c, ox, oy, degree);
  return gaussLoaded(a, b, degree - 1);
}

/**
 * Adaptive bisection of ∫_a^b speed (see `segmentArcLength`). `sa`, `sb` are the speeds at the
 * ends. A piece with an end much slower than its mean speed (a near-cusp at or next to that end,
 * a feature narrower than the rule's node spacing that both estimates can miss together) is
 * bisected regardless, to depth 40, until it is narrower than the feature.
 */
function adapt(n: number, a: number, b: number, whole: number, tol: number, depth: number, sa: number, sb: number): number {
  const m = 0.5 * (a + b);
  const left = gaussLoaded(a, m, n);
  const right = gaussLoaded(m, b, n);
  const both = left + right;
  const diff = Math.abs(both - whole);
  const slowEnd = Math.min(sa, sb) < 1e-3 * (both / (b - a)) && depth < 40;
  // accept: within tolerance, at rounding level (1e-14 of the piece), too deep, or out of budget
  if ((!slowEnd && (diff <= tol || diff <= 1e-14 * both)) || depth >= MAX_DEPTH || --splitsLeft <= 0) return both;
  const sm = loadedSpeed(m, n);
  return adapt(n, a, m, left, 0.5 * tol, depth + 1, sa, sm) + adapt(n, m, b, right, 0.5 * tol, depth + 1, sm, sb);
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
  return rootsOf(q, 0, n, a, b).filter((r) => r > a && r < b);
}

/**
 * Arc length ∫_a^b |dc/dτ| dτ of one segment (a ≤ b, any finite τ, extrapolating outside
 * [0, 1]), to absolute tolerance `tol`. The speed is smooth except at cusps (c′ = 0), where it
 * has a kink, and nearly so at near-cusps; so [a, b] is first cut at the speed's local extrema
 * (see `speedExtrema`), and each piece is integrated by adaptive Gauss–Legendre: the 8-point rule
 * on a piece is compared with the rule on its two halves, and halves whose difference exceeds
 * their share of `tol` (split in proportion to width) are bisected again, to depth 48. Pieces
 * with an end much slower than their mean are bisected regardless (see `adapt`): with the cuts,
 * that puts every near-cusp at a piece end and resolves it, which the two-estimate comparison
 * alone can miss (seen: 1e-9 relative, from a near-cusp of width 3e-4 at a knot).
 */
export function segmentArcLength(
  c: ArrayLike<number>, ox: number, oy: number, degree: number,
  a: number, b: number, tol: number,
): number {
  if (!(b > a) || degree < 1) return 0;
  const cuts = [a, ...speedExtrema(c, ox, oy, degree, a, b), b];
  loadDerivative(c, ox, oy, degree);
  let total = 0;
  for (let i = 0; i + 1 < cuts.length; i++) {
    const lo = cuts[i], hi = cuts[i + 1];
    const share = (tol * (hi - lo)) / (b - a);
    splitsLeft = MAX_SPLITS;
    const n = degree - 1;
    total += adapt(n, lo, hi, gaussLoaded(lo, hi, n), share, 0, loadedSpeed(lo, n), loadedSpeed(hi, n));
  }
  return total;
}

/**
 * Real roots of `Σ_{j≤degree} c[o+j] τ^j` in [lo, hi] (any degree), ascending, possibly repeated
 * at multiple roots. The critical points (roots of the derivative, recursively) cut [lo, hi] into
 * monotone pieces; each piece with a sign change is bisected to ~full precision. Never divides by
 * the leading coefficient, so vanishing high coefficients are harmless. An identically zero
 * polynomial has no isolated roots and gives []. Domain: finite coefficients (scaled by a power
 * of two first, so any magnitude), finite lo ≤ hi (else []) with the polynomial's values on
 * [lo, hi] surely finite: max(1, |lo|, |hi|)^degree·Σ|c|/2^e ≤ the double range (RangeError
 * naming lo, hi and that bound otherwise).
 */
export function polynomialRoots(c: ArrayLike<number>, o: number, degree: number, lo: number, hi: number): number[] {
  const where = "polynomialRoots";
  requireFinite(lo, "lo", where);
  requireFinite(hi, "hi", where);
  if (!(lo <= hi)) return [];
  const scaled = new Float64Array(degree + 1);
  for (let j = 0; j <= degree; j++) scaled[j] = requireFinite(c[o + j], `c[${o + j}]`, where);
  const e = maxExponent(scaled, 0, degree + 1);
  let sum = 0;
  for (let j = 0; j <= degree; j++) {
    scaled[j] = ldexp(scaled[j], -e);
    sum += Math.abs(scaled[j]);
  }
  const reach = Math.max(1, Math.abs(lo), Math.abs(hi));
  if (degree > 0 && !Number.isFinite(sum * 4 * Math.pow(reach, degree))) {
    const bound = Math.pow(Number.MAX_VALUE / (4 * sum), 1 / degree);
    throw new RangeError(`${where}: lo and hi must satisfy max(|lo|, |hi|) ≤ ${describe(bound)} for this polynomial (got ${describe(lo)}, ${describe(hi)}): its values would overflow`);
  }
  return rootsOf(scaled, 0, degree, lo, hi);
}

/** `polynomialRoots` without the checks and scaling (the recursion; for in-domain internal callers). */
export function rootsOf(c: ArrayLike<number>, o: number, degree: number, lo: number, hi: number): number[] {
  let n = degree;
  while (n > 0 && c[o + n] === 0) n--;
  if (n === 0) return [];
  if (n === 1) {
    const r = -c[o] / c[o + 1];
    return r >= lo && r <= hi ? [r] : [];
  }
  const d = new Float64Array(n);
  for (let j = 1; j <= n; j++) d[j - 1] = j * c[o + j];
  const cuts = [lo, ...rootsOf(d, 0, n - 1, lo, hi), hi];
  const f = (x: number): number => horner(c, o, n, x);
  const roots: number[] = [];
  for (let i = 0; i + 1 < cuts.length; i++) {
    const a = cuts[i], b = cuts[i + 1];
    const fa = f(a);
    const fb = f(b);
    if (fa === 0) {
      if (roots.length === 0 || roots[roots.length - 1] !== a) roots.push(a);
      continue;
    }
    if (fb === 0 || (fa < 0) === (fb < 0)) continue;
    roots.push(refineRoot(c, o, n, d, a, b, fa < 0));
  }
  if (f(hi) === 0 && roots[roots.length - 1] !== hi) roots.push(hi);
  return roots;
}

/**
 * The root of a polynomial of degree n (coefficients at c[o..]; derivative coefficients d[0..n−1])
 * in [a, b], where it changes sign (f(a) < 0 iff `negAtA`): Newton's method kept inside the
 * shrinking bracket, bisecting whenever Newton would leave it or converge slowly (Numerical
 * Recipes `rtsafe`). Quadratic convergence at simple roots, to ~1 ulp.
 */
function refineRoot(c: ArrayLike<number>, o: number, n: number, d: ArrayLike<number>, a: number, b: number, negAtA: boolean): number {
  let x = 0.5 * (a + b);
  let dxOld = b - a, dx = dxOld;
  for (let iter = 0; iter < 100; iter++) {
    const fx = horner(c, o, n, x);
    if (fx === 0) return x;
    if (fx < 0 === negAtA) a = x;
    else b = x;
    const dfx = horner(d, 0, n - 1, x);
    const newton = x - fx / dfx;
    let next: number;
    if (!(newton > a && newton < b) || Math.abs(2 * fx) > Math.abs(dxOld * dfx)) {
      dxOld = dx;
      dx = 0.5 * (b - a);
      next = a + dx;
    } else {
      dxOld = dx;
      dx = x - newton;
      next = newton;
    }
    if (next === x || !(b > a) || Math.abs(dx) <= 2.2e-16 * Math.abs(x)) return next;
    x = next;
  }
  return x;
}

/**
 * Exact range [min, max] of `Σ c[o+j] τ^j` over τ ∈ [lo, hi]: the extremes of the values at the
 * ends and at the roots of the derivative (see `polynomialRoots`). Error: rounding of the values.
 */
export function polynomialRange(c: ArrayLike<number>, o: number, degree: number, lo: number, hi: number): [number, number] {
  const d = new Float64Array(Math.max(degree, 1));
  for (let j = 1; j <= degree; j++) d[j - 1] = j * c[o + j];
  let min = Infinity, max = -Infinity;
  for (const x of [lo, hi, ...rootsOf(d, 0, Math.max(degree - 1, 0), lo, hi)]) {
    const v = hornerDerivative(c, o, degree, x, 0);
    if (v < min) min = v;
    if (v > max) max = v;
  }
  return [min, max];
}
