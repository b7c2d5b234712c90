import { describe, expect, it } from "vitest";
import fc from "fast-check";
import { runs } from "../runs";
import { gaussLegendre, polynomialRoots, QuinticSpline, type Knot, type Vec2 } from "../../../src/core/index";
import { dataScale, expectClose, knotsArb } from "./helpers";

/** A straight-line knot along unit direction u: scalar position/velocity/acceleration s, ds, dds. */
const along = (t: number, u: Vec2, s: number, ds: number, dds: number, origin: Vec2 = [0, 0]): Knot => ({
  t,
  p: [origin[0] + s * u[0], origin[1] + s * u[1]],
  v: [ds * u[0], ds * u[1]],
  a: [dds * u[0], dds * u[1]],
});

/**
 * Polyline length with n equal-τ chords per segment. It underestimates by about
 * (1/n)²·∫|c″⊥|²/(24|c′|) dτ per segment, bounded even near cusps (the integrand's spike there has
 * area ~|c″|), so with n = 20000 the relative error is ≲ 1e-8 for this test's data. (No
 * Richardson step: at a cusp the chord error is not a smooth function of 1/n.)
 */
function polylineLength(s: QuinticSpline, n: number): number {
  let sum = 0;
  for (let i = 0; i < s.segmentCount; i++) {
    const t0 = s.knots[i].t, t1 = s.knots[i + 1].t;
    let prev = s.point(t0);
    for (let k = 1; k <= n; k++) {
      const q = s.point(k === n ? t1 : t0 + ((t1 - t0) * k) / n);
      sum += Math.hypot(q[0] - prev[0], q[1] - prev[1]);
      prev = q;
    }
  }
  return sum;
}

describe("arcLength: closed forms (relative error ≤ 1e-9 claimed, tested at 1e-12 where smooth)", () => {
  it("a uniformly traversed straight segment has length |p1 − p0|", () => {
    const u: Vec2 = [0.6, 0.8];
    const s = new QuinticSpline([along(0, u, 0, 5, 0, [1, -2]), along(1, u, 5, 5, 0, [1, -2])]);
    expectClose(s.arcLength(), 5, 5e-15 * 5);
    expectClose(s.arcLength(0.2, 0.7), 2.5, 5e-15 * 5);
  });

  it("a straight segment traversed by smoothstep H5 (speed 0 at both ends), times 2..7: length 3", () => {
    const u: Vec2 = [Math.SQRT1_2, -Math.SQRT1_2];
    const s = new QuinticSpline([along(2, u, 0, 0, 0), along(7, u, 3, 0, 0)]);
    expectClose(s.arcLength(), 3, 3e-12);
  });

  it("a straight back-and-forth motion s(τ) = 4(τ − ½)²: a cusp mid-segment, length 2", () => {
    // s(0) = 1, s′(0) = −4, s″ = 8, s(1) = 1, s′(1) = 4
    const u: Vec2 = [0.6, 0.8];
    const s = new QuinticSpline([along(0, u, 1, -4, 8), along(1, u, 1, 4, 8)]);
    expectClose(s.arcLength(), 2, 2e-9);
    expectClose(s.arcLength(0, 0.5), 1, 1e-9);
    expectClose(s.arcLength(0.25, 1), 0.25 + 1, 1.25e-9);
  });

  it("the parabola (τ, τ²): √5/2 + asinh(2)/4, also with time scaling t = 2 + 3τ", () => {
    const exact = Math.sqrt(5) / 2 + Math.asinh(2) / 4;
    const unit = new QuinticSpline([
      { t: 0, p: [0, 0], v: [1, 0], a: [0, 2] },
      { t: 1, p: [1, 1], v: [1, 2], a: [0, 2] },
    ]);
    expectClose(unit.arcLength(), exact, 1e-12 * exact);
    // c(t) = (s, s²), s = (t − 2)/3: c′ = (1/3, 2s/3), c″ = (0, 2/9)
    const scaled = new QuinticSpline([
      { t: 2, p: [0, 0], v: [1 / 3, 0], a: [0, 2 / 9] },
      { t: 5, p: [1, 1], v: [1 / 3, 2 / 3], a: [0, 2 / 9] },
    ]);
    expectClose(scaled.arcLength(), exact, 1e-12 * exact);
    // partial: ∫₀^σ √(1+4τ²) dτ = σ/2·√(1+4σ²) + asinh(2σ)/4
    const F = (x: number): number => (x / 2) * Math.sqrt(1 + 4 * x * x) + Math.asinh(2 * x) / 4;
    expectClose(scaled.arcLength(2.6, 4.1), F(0.7) - F(0.2), 1e-12);
  });

  it("the semicubical parabola (τ², τ³), cusp at the start: (13^{3/2} − 8)/27", () => {
    const s = new QuinticSpline([
      { t: 0, p: [0, 0], v: [0, 0], a: [2, 0] },
      { t: 1, p: [1, 1], v: [2, 3], a: [2, 6] },
    ]);
    const exact = (Math.pow(13, 1.5) - 8) / 27;
    expectClose(s.arcLength(), exact, 1e-10 * exact);
  });

  it("regression: a straight motion that overshoots by 1e-5 near a knot (once missed by 2e-5)", () => {
    // Segment 2 (t ∈ [0.1, 0.2042]) rises from −9.87 to 0 but arrives moving down (v1 < 0), so it
    // overshoots 0 slightly and comes back; the length is the total variation of y.
    const h = 0.20421810547214564 - 0.1;
    const y0 = -9.874725341840605, v1 = -0.038513183582805484 * h;
    const y = (s: number): number => y0 * (1 - 10 * s ** 3 + 15 * s ** 4 - 6 * s ** 5) + v1 * (-4 * s ** 3 + 7 * s ** 4 - 3 * s ** 5);
    const dy = (s: number): number => y0 * (-30 * s ** 2 + 60 * s ** 3 - 30 * s ** 4) + v1 * (-12 * s ** 2 + 28 * s ** 3 - 15 * s ** 4);
    let lo = 0.5, hi = 1 - 1e-9; // dy > 0 at 0.5, < 0 just before 1
    for (let k = 0; k < 200; k++) { const m = (lo + hi) / 2; if (dy(m) > 0) lo = m; else hi = m; }
    const peak = y(lo);
    const exact = -y0 + (peak - y0) + (peak - y(1));
    const s = new QuinticSpline([
      { t: 0, p: [0, 0], v: [0, 0], a: [0, 0] },
      { t: 0.1, p: [0, y0], v: [0, 0], a: [0, 0] },
      { t: 0.20421810547214564, p: [0, 0], v: [0, -0.038513183582805484], a: [0, 0] },
    ]);
    expect(peak).toBeGreaterThan(1e-6);
    expectClose(s.arcLength(), exact, 1e-9 * exact);
  });

  it("is additive over from/to, antisymmetric, zero on an empty interval, and splits at knots", () => {
    fc.assert(
      fc.property(knotsArb(5), fc.array(fc.double({ min: 0, max: 1, noNaN: true }), { minLength: 3, maxLength: 3 }), (ks, fr) => {
        const s = new QuinticSpline(ks);
        const [a, b, c] = fr.map((f) => s.start + f * (s.end - s.start)).sort((x, y) => x - y);
        const whole = s.arcLength(a, c);
        const tol = 1e-9 * Math.max(s.arcLength(), 1e-300);
        expectClose(s.arcLength(a, b) + s.arcLength(b, c), whole, tol);
        expectClose(s.arcLength(c, a), -whole, tol);
        expect(s.arcLength(b, b)).toBe(0);
        const byKnots = ks.slice(1).reduce((acc, k, i) => acc + s.arcLength(ks[i].t, k.t), 0);
        expectClose(byKnots, s.arcLength(), tol);
        expect(s.arcLength()).toBe(s.arcLength(s.start, s.end));
      }),
    );
  });

  it("agrees with an independent polyline sum (20000 chords per segment) to 1e-6 relative", () => {
    fc.assert(
      fc.property(knotsArb(3), (ks) => {
        const s = new QuinticSpline(ks);
        const L = s.arcLength();
        const P = polylineLength(s, 20000);
        // floor for near-degenerate random data (lengths ~1e-14): rounding of the chord sum
        expectClose(L, P, 1e-6 * L + 1e-12 * dataScale(ks));
      }),
      runs(40),
    );
  });

  it("is invariant under rotation and translation (1e-9 relative), and scales with uniform scaling", () => {
    fc.assert(
      fc.property(knotsArb(4), fc.double({ min: -Math.PI, max: Math.PI, noNaN: true }), fc.tuple(fc.double({ min: -50, max: 50, noNaN: true }), fc.double({ min: -50, max: 50, noNaN: true })), (ks, th, [dx, dy]) => {
        const c = Math.cos(th), sn = Math.sin(th);
        const rot = (w: Vec2): Vec2 => [c * w[0] - sn * w[1], sn * w[0] + c * w[1]];
        const moved = ks.map((k) => ({ t: k.t, p: ((q) => [q[0] + dx, q[1] + dy] as Vec2)(rot(k.p)), v: rot(k.v), a: rot(k.a) }));
        const L = new QuinticSpline(ks).arcLength();
        const M = new QuinticSpline(moved).arcLength();
        // the floor: moving p by up to ~70 rounds it by ~1e-14, which is all a tiny curve has
        expectClose(M, L, 1e-9 * L + 1e-12 * dataScale(ks));
        const scaled = ks.map((k) => ({ t: k.t, p: [3 * k.p[0], 3 * k.p[1]] as Vec2, v: [3 * k.v[0], 3 * k.v[1]] as Vec2, a: [3 * k.a[0], 3 * k.a[1]] as Vec2 }));
        expectClose(new QuinticSpline(scaled).arcLength(), 3 * L, 3e-9 * L + 3e-12 * dataScale(ks));
      }),
    );
  });

  it("a constant (degenerate) curve has length 0", () => {
    const s = new QuinticSpline([
      { t: 0, p: [1, 1], v: [0, 0], a: [0, 0] },
      { t: 1, p: [1, 1], v: [0, 0], a: [0, 0] },
    ]);
    expect(s.arcLength()).toBe(0);
  });
});

describe("curvature", () => {
  it("the parabola (τ, τ²) has κ = 2/(1+4τ²)^{3/2}, under any time scaling; negative when mirrored", () => {
    const scaled = new QuinticSpline([
      { t: 2, p: [0, 0], v: [1 / 3, 0], a: [0, 2 / 9] },
      { t: 5, p: [1, 1], v: [1 / 3, 2 / 3], a: [0, 2 / 9] },
    ]);
    const mirrored = new QuinticSpline([
      { t: 0, p: [0, 0], v: [1, 0], a: [0, -2] },
      { t: 1, p: [1, -1], v: [1, -2], a: [0, -2] },
    ]);
    for (const tau of [0, 0.3, 0.5, 1]) {
      const want = 2 / Math.pow(1 + 4 * tau * tau, 1.5);
      expectClose(scaled.curvature(2 + 3 * tau), want, 1e-12);
      expectClose(mirrored.curvature(tau), -want, 1e-12);
    }
  });

  it("a straight segment has curvature 0; a stationary point gives Infinity, not NaN", () => {
    const u: Vec2 = [0.6, 0.8];
    const line = new QuinticSpline([along(0, u, 0, 0, 0), along(1, u, 3, 0, 0)]);
    expectClose(line.curvature(0.4), 0, 1e-12);
    expect(line.curvature(0)).toBe(Infinity);
  });
});

describe("bounds", () => {
  it("is the exact box: contains every sampled point and is touched by dense samples", () => {
    fc.assert(
      fc.property(knotsArb(4), (ks) => {
        const s = new QuinticSpline(ks);
        const b = s.bounds();
        let xmin = Infinity, xmax = -Infinity, ymin = Infinity, ymax = -Infinity;
        const n = 4000 * s.segmentCount;
        for (let k = 0; k <= n; k++) {
          const p = s.point(s.start + ((s.end - s.start) * k) / n);
          xmin = Math.min(xmin, p[0]); xmax = Math.max(xmax, p[0]);
          ymin = Math.min(ymin, p[1]); ymax = Math.max(ymax, p[1]);
        }
        const eps = 1e-12 * dataScale(ks) * 100;
        expect(b.xmin).toBeLessThanOrEqual(xmin + eps);
        expect(b.xmax).toBeGreaterThanOrEqual(xmax - eps);
        expect(b.ymin).toBeLessThanOrEqual(ymin + eps);
        expect(b.ymax).toBeGreaterThanOrEqual(ymax - eps);
        // samples miss an extremum by ≤ (Δτ)²/8·max|x″(τ)|; with Δτ = 1/4000 that is < 1e-5 here
        const slack = 1e-5 * dataScale(ks) * Math.max(1, ...ks.slice(1).map((k, i) => (k.t - ks[i].t) ** 2));
        expect(xmin - b.xmin).toBeLessThanOrEqual(slack);
        expect(b.xmax - xmax).toBeLessThanOrEqual(slack);
        expect(ymin - b.ymin).toBeLessThanOrEqual(slack);
        expect(b.ymax - ymax).toBeLessThanOrEqual(slack);
      }),
      runs(50),
    );
  });

  it("finds an interior extremum: the parabola-like arch y = 4τ(1 − τ) peaks at 1", () => {
    // y(τ) = 4τ − 4τ²: y(0) = 0, y′(0) = 4, y″ = −8, y(1) = 0, y′(1) = −4; x = τ
    const s = new QuinticSpline([
      { t: 0, p: [0, 0], v: [1, 4], a: [0, -8] },
      { t: 1, p: [1, 0], v: [1, -4], a: [0, -8] },
    ]);
    const b = s.bounds();
    expectClose(b.ymax, 1, 1e-14);
    expectClose(b.ymin, 0, 1e-14);
    expectClose(b.xmin, 0, 1e-14);
    expectClose(b.xmax, 1, 1e-14);
  });
});

describe("numerical building blocks", () => {
  it("Gauss–Legendre n-point rules integrate x^k exactly for k ≤ 2n − 1 (to 1e-14)", () => {
    for (const n of [1, 2, 5, 8, 16]) {
      const { nodes, weights } = gaussLegendre(n);
      for (let k = 0; k <= 2 * n - 1; k++) {
        let s = 0;
        for (let i = 0; i < n; i++) s += weights[i] * Math.pow(nodes[i], k);
        expectClose(s, k % 2 === 1 ? 0 : 2 / (k + 1), 1e-14, `n=${n} k=${k}`);
      }
    }
  });

  it("polynomialRoots finds the real roots of (x − r1)…(x − r5) in [0, 1]", () => {
    fc.assert(
      // roots (k + ½)/10 for distinct k ∈ −5..14: separated by ≥ 0.1, never at 0 or 1
      fc.property(fc.uniqueArray(fc.integer({ min: -5, max: 14 }), { minLength: 1, maxLength: 5 }), (ks) => {
        const rs = ks.map((k) => (k + 0.5) / 10);
        // expand Π (x − r)
        let c = [1];
        for (const r of rs) {
          const next = new Array(c.length + 1).fill(0);
          c.forEach((ci, j) => { next[j + 1] += ci; next[j] -= r * ci; });
          c = next;
        }
        const inside = rs.filter((r) => r > 0 && r < 1).sort((a, b) => a - b);
        const got = polynomialRoots(c, 0, c.length - 1, 0, 1);
        expect(got.length).toBe(inside.length);
        got.forEach((g, i) => expectClose(g, inside[i], 1e-9));
      }),
    );
  });
});
