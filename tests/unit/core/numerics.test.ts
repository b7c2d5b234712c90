// Issue 17, classes 2–4 and the obstacle slack, against exact rationals, closed forms,
// exact power-of-two scalings (covariance) and mirrored problems.
import { describe, expect, it } from "vitest";
import {
  interiorMinSpeed, interpolateSixPoints, knotsFromHandles, limitViolations, obstacleHits, playbackElapsed, playbackT, signedCurvature,
  QuinticSpline, shortestAcceleration, uniformTimes, type Knot, type Vec2,
} from "../../../src/core/index";
import { exactDerivative } from "./hermite-exact";
import { add, div, fromDouble, mul, q, sub, toDouble, type Q } from "./rational";

const EPS = Number.EPSILON, MAX = Number.MAX_VALUE;
const pow2 = (e: number): number => 2 ** Math.trunc(e / 2) * 2 ** (e - Math.trunc(e / 2));
const scaleKnots = (ks: readonly Knot[], s: number): Knot[] =>
  ks.map((k) => ({ t: k.t, p: [k.p[0] * s, k.p[1] * s], v: [k.v[0] * s, k.v[1] * s], a: [k.a[0] * s, k.a[1] * s] }));
const base: Knot[] = [
  { t: 0, p: [1, -2], v: [2, 3], a: [-1, 4] },
  { t: 0.8, p: [0.5, 0.25], v: [-1, 0.5], a: [2, -3] },
];
/** κ from exact rational c′, c″ (cross and |c′|² rounded once each: ~3 ulps). */
function exactKappa(ks: readonly Knot[], t: number): number {
  const [dx, dy, ddx, ddy] = [[1, 0], [1, 1], [2, 0], [2, 1]].map(([k, d]) => exactDerivative(ks[0], ks[1], t, k, d));
  const cross = toDouble(sub(mul(dx, ddy), mul(dy, ddx)));
  const speed2 = toDouble(add(mul(dx, dx), mul(dy, dy)));
  return cross / speed2 ** 1.5;
}

describe("class 2: curvature is finite and correct at any scale", () => {
  const ts = [0.1, 0.4, 0.79, 1.5];
  it("matches exact rationals on the unit-size curve (1e-12 relative)", () => {
    const s = new QuinticSpline(base);
    for (const t of ts) expect(Math.abs(s.curvature(t) - exactKappa(base, t))).toBeLessThanOrEqual(1e-12 * Math.abs(exactKappa(base, t)));
  });
  it("is scale-covariant, κ(2^e·c) = 2^−e·κ(c) to 2 ulps, at coordinates near 1e155 and 1e-200", () => {
    const s = new QuinticSpline(base);
    for (const e of [515, -664, 1000, -1000]) {
      const big = new QuinticSpline(scaleKnots(base, pow2(e)));
      for (const t of ts) {
        const want = s.curvature(t) * pow2(-e);
        expect(Number.isFinite(big.curvature(t))).toBe(true);
        expect(Math.abs(big.curvature(t) - want)).toBeLessThanOrEqual(2 * EPS * Math.abs(want));
      }
    }
  });
  it("outside the segment: exact to 1e-12·|τ| relative up to |τ| = 1e3; finite (not NaN) at 1e30 and 1e300", () => {
    const s = new QuinticSpline(base);
    for (const t of [3, -10, 800, -800]) {
      const want = exactKappa(base, t), tau = Math.abs(t / 0.8);
      expect(Math.abs(s.curvature(t) - want)).toBeLessThanOrEqual(1e-12 * tau * Math.abs(want));
    }
    for (const t of [1e30, -1e30, 1e300, -1e300]) expect(Number.isFinite(s.curvature(t))).toBe(true);
  });
});

/** The quintic through six points in exact rationals (Lagrange): value, c′, c″ at time t (exact doubles in). */
function exactSix(points: readonly Vec2[], times: readonly number[], t: number, d: number): [Q, Q, Q] {
  const T = times.map(fromDouble), x = fromDouble(t);
  // Σ_i y_i ℓ_i(x), ℓ_i' and ℓ_i'' via products, all exact
  let v = q(0n), v1 = q(0n), v2 = q(0n);
  for (let i = 0; i < 6; i++) {
    let denom = q(1n);
    for (let j = 0; j < 6; j++) if (j !== i) denom = mul(denom, sub(T[i], T[j]));
    const others = T.filter((_, j) => j !== i).map((tj) => sub(x, tj));
    const prod = (skip: number[]): Q => others.reduce((acc, f, j) => (skip.includes(j) ? acc : mul(acc, f)), q(1n));
    let l = prod([]), l1 = q(0n), l2 = q(0n);
    for (let a = 0; a < 5; a++) {
      l1 = add(l1, prod([a]));
      for (let b = 0; b < 5; b++) if (b !== a) l2 = add(l2, prod([a, b]));
    }
    const y = div(fromDouble(points[i][d]), denom);
    v = add(v, mul(y, l));
    v1 = add(v1, mul(y, l1));
    v2 = add(v2, mul(y, l2));
    void l;
    l = q(0n);
  }
  return [v, v1, v2];
}
/** ‖V‖₁‖V⁻¹‖₁ for nodes s ≥ 0 (Gautschi's closed form): 6·max_i Π_{j≠i} (1 + s_j)/|s_i − s_j|. */
const kappaOf = (times: readonly number[]): number => {
  const s = times.map((t) => (t - times[0]) / (times[5] - times[0]));
  return 6 * Math.max(...s.map((si, i) => s.reduce((p, sj, j) => (j === i ? p : (p * (1 + sj)) / Math.abs(si - sj)), 1)));
};

describe("class 3: the six-point interpolant", () => {
  const six: Vec2[] = [[1, 0], [2, 0], [2, 2], [3, 1], [3, 2], [4, 1]];
  const cases: [Vec2[], number[]][] = [
    [six, [0, 0.2, 0.4, 0.6, 0.8, 1]],
    [six, [10, 10.1, 10.5, 11, 11.2, 13]],
    [six.map(([x, y]): Vec2 => [x * 1e6 + 3e8, y * 1e-3]), [-5, -4, -2.5, 0, 1, 7]],
  ];
  it("p0, p1 are the first and last points exactly; v, a match exact rationals to 8·κ·ε (κ the Vandermonde condition number)", () => {
    for (const [pts, times] of cases) {
      const [k0, k1] = interpolateSixPoints(pts, times);
      expect(k0.p).toEqual(pts[0]);
      expect(k1.p).toEqual(pts[5]);
      const kappa = kappaOf(times), span = times[5] - times[0];
      for (let d = 0; d < 2; d++) {
        const size = Math.max(...pts.map((p) => Math.abs(p[d] - pts[0][d])), ...pts.map((p) => Math.abs(p[d] - pts[5][d])));
        for (const [k, t] of [[k0, times[0]], [k1, times[5]]] as const) {
          const [, v, a] = exactSix(pts, times, t, d).map(toDouble);
          expect(Math.abs(k.v[d] - v)).toBeLessThanOrEqual((8 * kappa * EPS * size) / span);
          expect(Math.abs(k.a[d] - a)).toBeLessThanOrEqual((8 * kappa * EPS * size) / span ** 2);
        }
      }
    }
  });
  it("the mirrored problem (points reversed, t → −t) gives exactly the mirrored knots", () => {
    for (const [pts, times] of cases) {
      const [k0, k1] = interpolateSixPoints(pts, times);
      const [m0, m1] = interpolateSixPoints(pts.slice().reverse(), times.map((t) => -t).reverse());
      expect(m0.p).toEqual(k1.p);
      expect(m1.p).toEqual(k0.p);
      expect(m0.v).toEqual([-k1.v[0] + 0, -k1.v[1] + 0]);
      expect(m0.a).toEqual(k1.a);
      expect(m1.v).toEqual([-k0.v[0] + 0, -k0.v[1] + 0]);
    }
  });
  it("nearly coincident times: RangeError saying so once κ exceeds 1/ε; times 1e-320 apart too", () => {
    const close = [0, 0.2, 0.4, 0.6, 0.6 + 1e-15, 1];
    expect(kappaOf(close)).toBeGreaterThan(1 / EPS);
    expect(() => interpolateSixPoints(six, close)).toThrow(RangeError);
    expect(() => interpolateSixPoints(six, close)).toThrow(/too close together.*condition number/);
    const fine = [0, 0.2, 0.4, 0.6, 0.6 + 1e-9, 1];
    expect(kappaOf(fine)).toBeLessThan(1 / EPS);
    expect(() => interpolateSixPoints(six, fine)).not.toThrow();
    expect(() => interpolateSixPoints(six, [0, 1e-320, 2e-320, 3e-320, 4e-320, 5e-320])).toThrow(RangeError);
  });
});

describe("class 4: finite input, finite output (or RangeError)", () => {
  it("seed 1929583280 (finite.test): uniformTimes with count 2 over a span that overflows gives just the two ends (was NaN first)", () => {
    expect(Array.from(uniformTimes(-MAX, MAX, 2))).toEqual([-MAX, MAX]);
    expect(Array.from(uniformTimes(MAX, -0.75 * MAX, 2))).toEqual([MAX, -0.75 * MAX]);
  });

  it("uniformTimes over the whole double range: −MAX, −MAX/2, 0, MAX/2, MAX", () => {
    expect(Array.from(uniformTimes(-MAX, MAX, 5))).toEqual([-MAX, -MAX / 2, 0, MAX / 2, MAX]);
  });
  it("knotsFromHandles near the double limit names the overflowing difference", () => {
    const q6: Vec2[] = [[MAX, 0], [-MAX, 0], [0, 0], [1, 1], [1, 2], [1, 3]];
    expect(() => knotsFromHandles(q6)).toThrow(/q\[1\] − q\[0\]/);
    expect(() => knotsFromHandles(q6)).toThrow(RangeError);
  });
  it("shortestAcceleration with a subnormal h² is a RangeError naming (k1.t − k0.t)²", () => {
    const k0: Knot = { t: 0, p: [0, 0], v: [1, 0], a: [0, 0] }, k1: Knot = { t: 1e-160, p: [1e-160, 1e-160], v: [1, 0], a: [0, 0] };
    expect(() => shortestAcceleration(k0, k1, "a0")).toThrow(/\(k1\.t − k0\.t\)²/);
  });
  it("interiorMinSpeed and limitViolations on a chain at 2^900 ≈ 1e271: exactly 2^900 × the unit chain's answers", () => {
    const ks: Knot[] = [...base, { t: 2, p: [3, 1], v: [0.5, -2], a: [0, 1] }];
    const s = new QuinticSpline(ks), big = new QuinticSpline(scaleKnots(ks, pow2(900)));
    const r = limitViolations(s, { speed: 2, acceleration: 5 }), R = limitViolations(big, { speed: 2 * pow2(900), acceleration: 5 * pow2(900) });
    expect(R.worstAcceleration.t).toBe(r.worstAcceleration.t);
    expect(Math.abs(R.worstAcceleration.value / pow2(900) - r.worstAcceleration.value)).toBeLessThanOrEqual(4 * EPS * r.worstAcceleration.value);
    expect(Math.abs(R.worstSpeed.value / pow2(900) - r.worstSpeed.value)).toBeLessThanOrEqual(4 * EPS * r.worstSpeed.value);
    expect(R.speed).toEqual(r.speed);
    expect(R.acceleration).toEqual(r.acceleration);
    const m = interiorMinSpeed(s)!, M = interiorMinSpeed(big)!;
    expect(M.t).toBe(m.t);
    expect(Math.abs(M.value / pow2(900) - m.value)).toBeLessThanOrEqual(4 * EPS * m.value);
    // and the unit chain's worst acceleration is the exact |c″| there (rational reference)
    const seg = r.worstAcceleration.t <= ks[1].t ? [ks[0], ks[1]] : [ks[1], ks[2]];
    const ax = toDouble(exactDerivative(seg[0], seg[1], r.worstAcceleration.t, 2, 0)), ay = toDouble(exactDerivative(seg[0], seg[1], r.worstAcceleration.t, 2, 1));
    expect(Math.abs(r.worstAcceleration.value - Math.hypot(ax, ay))).toBeLessThanOrEqual(1e-12 * Math.hypot(ax, ay));
  });
  it("playback over the whole double range: halfway is 0 and takes half the duration", () => {
    expect(playbackElapsed(0, -MAX, MAX, 10)).toBe(5);
    expect(playbackElapsed(MAX, -MAX, MAX, 10)).toBe(10);
    expect(playbackT(5, -MAX, MAX, 10, false).t).toBe(0);
  });
});

describe("obstacle slack is relative to the obstacle, not to the coordinates", () => {
  // a straight horizontal run at y = 1e9 + 1 (exact), x from 1e9 to 1e9 + 4
  const Y = 1e9 + 1;
  const line = new QuinticSpline([
    { t: 0, p: [1e9, Y], v: [2, 0], a: [0, 0] },
    { t: 2, p: [1e9 + 4, Y], v: [2, 0], a: [0, 0] },
  ]);
  it("a curve 1e-3 outside a unit rectangle at 1e9 is not a hit; touching the edge is", () => {
    expect(obstacleHits(line, [{ xmin: 1e9 + 1, xmax: 1e9 + 2, ymin: Y - 1 - 1e-3, ymax: Y - 1e-3 }])).toEqual([]);
    const touch = obstacleHits(line, [{ xmin: 1e9 + 1, xmax: 1e9 + 2, ymin: Y - 1, ymax: Y }]);
    expect(touch.length).toBe(1);
    // x(t) = 1e9 + 2t exactly, so the run is inside for t ∈ [0.5, 1]
    expect(Math.abs(touch[0].t0 - 0.5)).toBeLessThan(1e-9);
    expect(Math.abs(touch[0].t1 - 1)).toBeLessThan(1e-9);
  });
});

describe("signedCurvature with components of very different sizes", () => {
  it("a product below the double range on the unscaled path is not lost: dx = 1e-250, dy = 1e-89, ddy = 1e-80 gives ≈ 1e-63", () => {
    // cross = dx·ddy = 1e-330 (subnormal range if formed directly), |d|³ ≈ 1e-267: κ ≈ 1e-63,
    // checked by scaling dx·ddy by 2^600 first (exact) and dividing it back out after.
    const want = ((1e-250 * 2 ** 600 * 1e-80) / (Math.hypot(1e-250, 1e-89) ** 3)) / 2 ** 600;
    const got = signedCurvature(1e-250, 1e-89, 0, 1e-80);
    expect(Math.abs(got - want)).toBeLessThanOrEqual(1e-14 * want);
  });
});
