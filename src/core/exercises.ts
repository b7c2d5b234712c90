/**
 * The notes' computational exercises (§9.3): the quintic through six points, and the end
 * acceleration that makes a segment shortest.
 */

import { QUINTIC_BASIS } from "./basis";
import { checkKnot, type Knot } from "./knot";
import { MAX_COEFFICIENT_SUM } from "./expansions";
import { EPSILON, MIN_NORMAL } from "./float";
import { ARC_LENGTH_TOLERANCE, segmentArcLength } from "./measure";
import { gaussLegendre } from "./quadrature";
import { hornerDerivative, writeQuinticCoefficients } from "./segment";
import { describe, requireFinite, requireList, requireVec2 } from "./validate";
import type { Vec2 } from "./vec";

/**
 * Exercise 1. The quintic through six points at six strictly increasing times, returned as
 * its Hermite data at the first and last time: knots at t = times[0] and times[5], with
 * p = the first and last point exactly, v = c′ and a = c″ w.r.t. the global t. (A
 * `QuinticSpline` of the two knots is that quintic.) Algorithm: Newton divided differences
 * anchored at each end in turn — in s = (t − t0)/(t5 − t0) for the first knot and in the
 * mirrored s = (t5 − t)/(t5 − t0) for the last, so both ends are equally accurate — the
 * Newton form's first two derivatives at s = 0, then the chain rule. Error ≲ κ·ε relative to
 * the points' size/span^k, κ the Vandermonde condition number in s (`vandermondeCondition`,
 * ~1e4 for the default times: ~1e-12). Domain: times[5] − times[0] finite and ≥ 2^−1022,
 * κ ≤ 1/ε ≈ 4.5e15 (else the times are too close together for doubles to carry any digit of
 * v and a: RangeError saying so), and v, a within the double range (RangeError otherwise).
 */
export function interpolateSixPoints(
  points: readonly Vec2[],
  times: readonly number[] = [0, 0.2, 0.4, 0.6, 0.8, 1],
): [Knot, Knot] {
  const where = "interpolateSixPoints";
  const pl = requireList(points, "points", where, 6, true);
  const ps = Array.from({ length: 6 }, (_, i) => requireVec2(pl[i], `points[${i}]`, where));
  const tl = requireList(times, "times", where, 6, true);
  const ts: number[] = [];
  for (let i = 0; i < 6; i++) {
    const t = requireFinite(tl[i], `times[${i}]`, where);
    if (i > 0 && !(t > ts[i - 1])) {
      throw new RangeError(
        `${where}: times[${i}] must be greater than times[${i - 1}] (got ${describe(t)} after ${describe(ts[i - 1])})`,
      );
    }
    ts.push(t);
  }
  const span = ts[5] - ts[0];
  if (!Number.isFinite(span)) {
    throw new RangeError(`${where}: times[5] − times[0] must be finite (got ${describe(ts[5])} − ${describe(ts[0])})`);
  }
  if (!(span >= MIN_NORMAL)) {
    throw new RangeError(`${where}: times[5] − times[0] must be ≥ ${describe(MIN_NORMAL)} (got ${describe(span)})`);
  }
  const near = ts.map((t) => (t - ts[0]) / span);
  const far = ts.map((t) => (ts[5] - t) / span).reverse();
  near[5] = 1;
  far[5] = 1;
  const kappa = Math.max(vandermondeCondition(near), vandermondeCondition(far));
  if (!(kappa <= 1 / EPSILON)) {
    throw new RangeError(
      `${where}: the times are too close together: the Vandermonde condition number must be ≤ 1/ε = ${describe(1 / EPSILON)} (got ${describe(kappa)}), else v and a carry no correct digit`,
    );
  }
  const make = (e: number, nodes: readonly number[], order: readonly Vec2[]): Knot => {
    const sign = e === 0 ? 1 : -1; // d/dt = ∓ d/ds at the far end (s = (t5 − t)/span)
    const [x, dx, ddx] = newtonAtFirstNode(order.map((p) => p[0]), nodes);
    const [y, dy, ddy] = newtonAtFirstNode(order.map((p) => p[1]), nodes);
    const k: Knot = {
      t: ts[e === 0 ? 0 : 5],
      p: [x, y],
      v: [(sign * dx) / span, (sign * dy) / span],
      a: [ddx / span / span, ddy / span / span],
    };
    for (const [field, w] of [["v", k.v], ["a", k.a]] as const) {
      if (!(Number.isFinite(w[0]) && Number.isFinite(w[1]))) {
        throw new RangeError(
          `${where}: the result's knots[${e}].${field} must be within ±${describe(Number.MAX_VALUE)} (got [${describe(w[0])}, ${describe(w[1])}]; times[5] − times[0] = ${describe(span)} is too short for these points)`,
        );
      }
    }
    return k;
  };
  return [make(0, near, ps), make(1, far, ps.slice().reverse())];
}

/**
 * The 1-norm condition number of the 6 × 6 Vandermonde matrix V[i][j] = s_i^j for nodes
 * s ∈ [0, 1]: ‖V‖₁ = 6 (the column of ones) times ‖V⁻¹‖₁ = max_i Π_{j≠i} (1 + s_j)/|s_i − s_j|
 * (exact for non-negative nodes: Gautschi 1962, the Lagrange polynomials' coefficients then
 * alternate in sign). Infinity for coincident nodes.
 */
export function vandermondeCondition(s: readonly number[]): number {
  let worst = 0;
  for (let i = 0; i < s.length; i++) {
    let p = 1;
    for (let j = 0; j < s.length; j++) if (j !== i) p *= (1 + s[j]) / Math.abs(s[i] - s[j]);
    worst = Math.max(worst, p);
  }
  return s.length * worst;
}

/**
 * Value and first two derivatives at x = nodes[0] = 0 of the polynomial through (nodes[i],
 * values[i]): Newton divided differences, then a Horner-like recurrence on the Newton form.
 * The value is values[0] exactly.
 */
function newtonAtFirstNode(values: readonly number[], nodes: readonly number[]): [number, number, number] {
  const c = values.slice();
  const n = c.length - 1;
  for (let k = 1; k <= n; k++) {
    for (let i = n; i >= k; i--) c[i] = (c[i] - c[i - 1]) / (nodes[i] - nodes[i - k]);
  }
  let p = c[n], dp = 0, ddp = 0;
  for (let k = n - 1; k >= 0; k--) {
    const w = nodes[0] - nodes[k];
    ddp = ddp * w + 2 * dp;
    dp = dp * w + p;
    p = p * w + c[k];
  }
  return [values[0], dp, ddp];
}

/** Composite rule for the length functional: 32 equal panels × 8-point Gauss–Legendre on [0, 1]. */
const PANELS = 32;
const RULE = gaussLegendre(8);

/**
 * Exercise 5. The acceleration at one end (`which` = "a0" at k0, "a1" at k1) that makes the
 * segment k0 → k1 shortest, all other data fixed; derivatives per unit global t.
 *
 * The length L(A) = ∫₀¹ |w(τ) + g(τ)A| dτ is convex in the scaled acceleration A = a·h²
 * (w: the speed vector without that term, g = H2′ or H3′). Algorithm: damped Newton from the
 * current value, with backtracking (Armijo) line search and a gradient-step fallback, on L
 * discretized by a fixed 32 × 8-point Gauss–Legendre rule; gradient ∫ g (c′/|c′|) dτ and
 * Hessian ∫ g² (I − uuᵀ)/|c′| dτ by the same rule (terms where |c′| = 0 are dropped; the
 * Hessian's 1/|c′| is capped); then a compass-search polish on the adaptive arc length (see
 * `segmentArcLength`), which also handles minima on a cusp (collinear data), where the length
 * is not smooth. Length at the result within ~1e-10 relative of the minimum (required: 1e-6).
 * The minimizer need not be unique (e.g. a straight segment); then some minimizer is returned.
 * Domain: h² = (k1.t − k0.t)² finite and ≥ 2^−1022, the segment's coefficients summing to ≤ 2^−7
 * of the double range, and the result within it; RangeError otherwise.
 */
export function shortestAcceleration(k0: Knot, k1: Knot, which: "a0" | "a1"): Vec2 {
  const where = "shortestAcceleration";
  const a = checkKnot(k0, "k0", where);
  const b = checkKnot(k1, "k1", where);
  if (!(b.t > a.t)) {
    throw new RangeError(`${where}: k1.t must be greater than k0.t (got ${describe(b.t)} after ${describe(a.t)})`);
  }
  if (which !== "a0" && which !== "a1") {
    const Err = typeof which === "string" ? RangeError : TypeError;
    throw new Err(`${where}: which must be "a0" or "a1" (got ${describe(which)})`);
  }
  const h = b.t - a.t;
  const h2 = h * h;
  if (!Number.isFinite(h2) || !(h2 >= MIN_NORMAL)) {
    throw new RangeError(`${where}: (k1.t − k0.t)² must be finite and ≥ ${describe(MIN_NORMAL)} (got h = ${describe(h)})`);
  }
  const zero: Vec2 = [0, 0];
  const coeffs = new Float64Array(12);
  if (which === "a0") writeQuinticCoefficients({ ...a, a: zero }, b, coeffs, 0);
  else writeQuinticCoefficients(a, { ...b, a: zero }, coeffs, 0);
  for (let d = 0; d < 2; d++) {
    let sum = 0;
    for (let j = 0; j < 6; j++) sum += Math.abs(coeffs[6 * d + j]);
    if (!(sum <= MAX_COEFFICIENT_SUM)) {
      throw new RangeError(`${where}: the segment's coefficients must sum to ≤ ${describe(MAX_COEFFICIENT_SUM)} (got ${describe(sum)}): p, v·h or a·h² too large`);
    }
  }
  const gRow = QUINTIC_BASIS[which === "a0" ? 2 : 3];

  const m = PANELS * RULE.nodes.length;
  const W = new Float64Array(m), G = new Float64Array(m), X = new Float64Array(m), Y = new Float64Array(m);
  for (let p = 0, q = 0; p < PANELS; p++) {
    for (let r = 0; r < RULE.nodes.length; r++, q++) {
      const tau = (p + 0.5 + 0.5 * RULE.nodes[r]) / PANELS;
      W[q] = (0.5 * RULE.weights[r]) / PANELS;
      G[q] = hornerDerivative(gRow, 0, 5, tau, 1);
      X[q] = hornerDerivative(coeffs, 0, 5, tau, 1);
      Y[q] = hornerDerivative(coeffs, 6, 5, tau, 1);
    }
  }
  const length = (ax: number, ay: number): number => {
    let s = 0;
    for (let q = 0; q < m; q++) s += W[q] * Math.hypot(X[q] + G[q] * ax, Y[q] + G[q] * ay);
    return s;
  };

  const start = which === "a0" ? a.a : b.a;
  let ax = start[0] * h2, ay = start[1] * h2;
  let f = length(ax, ay);
  let gsum = 0;
  for (let q = 0; q < m; q++) gsum += W[q] * Math.abs(G[q]);
  const reach = Math.hypot(ax, ay) + f / gsum; // an A that changes the length by about itself
  for (let iter = 0; iter < 50; iter++) {
    // gradient and Hessian of the discretized length at (ax, ay)
    let gx = 0, gy = 0, hxx = 0, hxy = 0, hyy = 0;
    const floor = 1e-9 * f;
    for (let q = 0; q < m; q++) {
      const vx = X[q] + G[q] * ax, vy = Y[q] + G[q] * ay;
      const s = Math.hypot(vx, vy);
      if (s === 0) continue;
      const ux = vx / s, uy = vy / s, wg = W[q] * G[q];
      gx += wg * ux;
      gy += wg * uy;
      const k = (wg * G[q]) / Math.max(s, floor);
      hxx += k * (1 - ux * ux);
      hxy -= k * ux * uy;
      hyy += k * (1 - uy * uy);
    }
    const gg = gx * gx + gy * gy;
    if (gg === 0) break;
    const mu = 1e-12 * (hxx + hyy) + Number.MIN_VALUE;
    const det = (hxx + mu) * (hyy + mu) - hxy * hxy;
    let sx = -((hyy + mu) * gx - hxy * gy) / det;
    let sy = -(-hxy * gx + (hxx + mu) * gy) / det;
    const sn = Math.hypot(sx, sy);
    if (sn > reach) {
      // a near-singular Hessian (collinear data) asks for a huge step: cap it at the problem's scale
      sx *= reach / sn;
      sy *= reach / sn;
    }
    // Backtracking line search along (dx, dy); true if it found a strictly shorter curve.
    const descend = (dx: number, dy: number): boolean => {
      const slope = dx * gx + dy * gy;
      if (!(slope < 0)) return false;
      for (let step = 1, k = 0; k < 40; k++, step *= 0.5) {
        const nx = ax + step * dx, ny = ay + step * dy;
        const fn = length(nx, ny);
        if (fn <= f + 1e-4 * step * slope) {
          if (!(fn < f)) return false;
          ax = nx;
          ay = ny;
          f = fn;
          return true;
        }
      }
      return false;
    };
    // Newton first; else steepest descent, a full step being the problem's scale.
    const before = f;
    if (!descend(sx, sy) && !descend((-gx * reach) / Math.sqrt(gg), (-gy * reach) / Math.sqrt(gg))) break;
    if (before - f <= 1e-15 * before) break;
  }

  // Polish on the accurate (adaptive) length. The fixed rule misjudges the length near a cusp,
  // and where the data are collinear the minimum sits on such a kink (seen: 1e-6 too long).
  // Compass search with 8 directions, rotated by the golden angle after every shrink; the step
  // doubles after a success and halves after a failure, down to 1e-10 of the problem's scale.
  const trial = new Float64Array(12);
  const accurate = (x: number, y: number): number => {
    for (let j = 0; j < 6; j++) {
      trial[j] = coeffs[j] + gRow[j] * x;
      trial[6 + j] = coeffs[6 + j] + gRow[j] * y;
    }
    return segmentArcLength(trial, 0, 6, 5, 0, 1, ARC_LENGTH_TOLERANCE * 1e-3 * f + Number.MIN_VALUE);
  };
  let step = 1e-3 * reach;
  let best = accurate(ax, ay);
  const noise = 1e-13 * best; // the accurate length's own tolerance: smaller "gains" are noise
  let turn = 0;
  for (let evals = 0; step > 1e-10 * reach && evals < 800; ) {
    let bx = ax, by = ay, bf = best;
    for (let k = 0; k < 8; k++, evals++) {
      const th = turn + (k * Math.PI) / 4;
      const x = ax + step * Math.cos(th), y = ay + step * Math.sin(th);
      const fx = accurate(x, y);
      if (fx < bf) { bx = x; by = y; bf = fx; }
    }
    if (bf < best - noise) {
      ax = bx; ay = by; best = bf;
      step = Math.min(2 * step, reach);
    } else {
      step *= 0.5;
      turn += 2.399963229728653;
    }
  }
  const result: Vec2 = [ax / h2, ay / h2];
  if (!(Number.isFinite(result[0]) && Number.isFinite(result[1]))) {
    throw new RangeError(`${where}: the shortest ${which} = A/h² must be within ±${describe(Number.MAX_VALUE)} (got [${describe(result[0])}, ${describe(result[1])}] for h = ${describe(h)})`);
  }
  return result;
}
