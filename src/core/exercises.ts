/**
 * The notes' computational exercises (§9.3): the quintic through six points, and the end
 * acceleration that makes a segment shortest.
 */

import { QUINTIC_BASIS } from "./basis";
import { checkKnot, type Knot } from "./knot";
import { ARC_LENGTH_TOLERANCE, segmentArcLength } from "./measure";
import { gaussLegendre } from "./quadrature";
import { hornerDerivative, writeQuinticCoefficients } from "./segment";
import { describe, requireFinite, requireList, requireVec2 } from "./validate";
import type { Vec2 } from "./vec";

/**
 * Exercise 1. The quintic through six points at six strictly increasing times, returned as
 * its Hermite data at the first and last time: knots at t = times[0] and times[5], with
 * v = c′ and a = c″ w.r.t. the global t. (A `QuinticSpline` of the two knots is that quintic.)
 * Algorithm: Newton divided differences in s = (t − t0)/(t5 − t0) ∈ [0, 1] (well conditioned
 * for moderate spacing), the Newton form and its first two derivatives evaluated at s = 0 and
 * 1 by a Horner-like recurrence, then chain rule. Error ~1e-14 relative for the default times.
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
  const s = ts.map((t) => (t - ts[0]) / span);
  s[5] = 1;
  const ends: [number, number, number][][] = [[], []]; // [end][coordinate] = [value, d/ds, d²/ds²]
  for (let d = 0; d < 2; d++) {
    const c = ps.map((p) => p[d]);
    for (let k = 1; k < 6; k++) {
      for (let i = 5; i >= k; i--) c[i] = (c[i] - c[i - 1]) / (s[i] - s[i - k]);
    }
    for (let e = 0; e < 2; e++) {
      const x = e; // s = 0 or 1
      let p = c[5], dp = 0, ddp = 0;
      for (let k = 4; k >= 0; k--) {
        const w = x - s[k];
        ddp = ddp * w + 2 * dp;
        dp = dp * w + p;
        p = p * w + c[k];
      }
      ends[e][d] = [p, dp, ddp];
    }
  }
  const make = (e: number, t: number): Knot => ({
    t,
    p: [ends[e][0][0], ends[e][1][0]],
    v: [ends[e][0][1] / span, ends[e][1][1] / span],
    a: [ends[e][0][2] / (span * span), ends[e][1][2] / (span * span)],
  });
  return [make(0, ts[0]), make(1, ts[5])];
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
  if (!Number.isFinite(h2) || h2 === 0) {
    throw new RangeError(`${where}: (k1.t − k0.t)² must be finite and non-zero (got h = ${describe(h)})`);
  }
  const zero: Vec2 = [0, 0];
  const coeffs = new Float64Array(12);
  if (which === "a0") writeQuinticCoefficients({ ...a, a: zero }, b, coeffs, 0);
  else writeQuinticCoefficients(a, { ...b, a: zero }, coeffs, 0);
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
  return [ax / h2, ay / h2];
}
