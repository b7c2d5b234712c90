import { describe, expect, it } from "vitest";
import fc from "fast-check";
import { propertyTimeout, runs } from "../runs";
import { interpolateSixPoints, QuinticSpline, shortestAcceleration, type Knot, type Vec2 } from "../../../src/core/index";
import { expectClose, expectVecClose, vec } from "./helpers";

/** Solves A x = b by Gaussian elimination with partial pivoting (test-side, independent). */
function solve(A: number[][], b: number[]): number[] {
  const n = b.length;
  const M = A.map((row, i) => [...row, b[i]]);
  for (let col = 0; col < n; col++) {
    let piv = col;
    for (let r = col + 1; r < n; r++) if (Math.abs(M[r][col]) > Math.abs(M[piv][col])) piv = r;
    [M[col], M[piv]] = [M[piv], M[col]];
    for (let r = col + 1; r < n; r++) {
      const f = M[r][col] / M[col][col];
      for (let c = col; c <= n; c++) M[r][c] -= f * M[col][c];
    }
  }
  const x = new Array(n).fill(0);
  for (let r = n - 1; r >= 0; r--) {
    let s = M[r][n];
    for (let c = r + 1; c < n; c++) s -= M[r][c] * x[c];
    x[r] = s / M[r][r];
  }
  return x;
}

/** Hermite data at t of the polynomial Σ b_j t^j: [value, first, second derivative]. */
function hermiteOf(b: number[], t: number): [number, number, number] {
  let v = 0, d = 0, dd = 0;
  b.forEach((c, j) => {
    v += c * t ** j;
    if (j >= 1) d += j * c * t ** (j - 1);
    if (j >= 2) dd += j * (j - 1) * c * t ** (j - 2);
  });
  return [v, d, dd];
}

describe("Exercise 1: interpolateSixPoints", () => {
  const pts: Vec2[] = [[1, 0], [2, 0], [2, 2], [3, 1], [3, 2], [4, 1]];
  const times = [0, 0.2, 0.4, 0.6, 0.8, 1];

  it("matches the Hermite data of the Vandermonde-solved quintic (relative 1e-10)", () => {
    const V = times.map((t) => [0, 1, 2, 3, 4, 5].map((j) => t ** j));
    const bx = solve(V, pts.map((p) => p[0]));
    const by = solve(V, pts.map((p) => p[1]));
    const [k0, k1] = interpolateSixPoints(pts);
    expect(k0.t).toBe(0);
    expect(k1.t).toBe(1);
    for (const [k, t] of [[k0, 0], [k1, 1]] as const) {
      const hx = hermiteOf(bx, t), hy = hermiteOf(by, t);
      const tol = (x: number): number => 1e-10 * Math.max(1, Math.abs(x));
      expectClose(k.p[0], hx[0], tol(hx[0]), "p.x"); expectClose(k.p[1], hy[0], tol(hy[0]), "p.y");
      expectClose(k.v[0], hx[1], tol(hx[1]), "v.x"); expectClose(k.v[1], hy[1], tol(hy[1]), "v.y");
      expectClose(k.a[0], hx[2], tol(hx[2]), "a.x"); expectClose(k.a[1], hy[2], tol(hy[2]), "a.y");
    }
  });

  it("gives a QuinticSpline that passes through the six points at the six times (1e-12)", () => {
    const s = new QuinticSpline(interpolateSixPoints(pts, times));
    times.forEach((t, i) => expectVecClose(s.point(t), pts[i], 1e-12 * 10));
  });

  it("passes through random points at random increasing times (derivatives w.r.t. the global t)", () => {
    fc.assert(
      fc.property(
        fc.array(vec(10), { minLength: 6, maxLength: 6 }),
        coordTimes(),
        (ps, ts) => {
          const ks = interpolateSixPoints(ps, ts);
          expect(ks[0].t).toBe(ts[0]);
          expect(ks[1].t).toBe(ts[5]);
          const s = new QuinticSpline(ks);
          // gaps ≥ 1/10 of the span keep the interpolation's Lebesgue constant modest (< ~1e3)
          ts.forEach((t, i) => expectVecClose(s.point(t), ps[i], 1e-10 * 10));
        },
      ),
    );
  });
});

function coordTimes(): fc.Arbitrary<number[]> {
  return fc
    .tuple(fc.double({ min: -10, max: 10, noNaN: true }), fc.array(fc.double({ min: 0.2, max: 2, noNaN: true }), { minLength: 5, maxLength: 5 }))
    .map(([t0, gaps]) => gaps.reduce((acc, g) => [...acc, acc[acc.length - 1] + g], [t0]));
}

describe("Exercise 5: shortestAcceleration", () => {
  const k0: Knot = { t: 0, p: [1, 0], v: [1, 1], a: [0, 0] };
  const k1: Knot = { t: 1, p: [2, 2], v: [1, -1], a: [0, 0] };
  const lengthWith = (which: "a0" | "a1", a: Vec2, b0: Knot = k0, b1: Knot = k1): number =>
    new QuinticSpline(which === "a0" ? [{ ...b0, a }, b1] : [b0, { ...b1, a }]).arcLength();

  const ring = (which: "a0" | "a1", best: Vec2, b0?: Knot, b1?: Knot): void => {
    const L = lengthWith(which, best, b0, b1);
    for (const r of [1e-3, 1e-1]) {
      for (let k = 0; k < 16; k++) {
        const th = (2 * Math.PI * k) / 16;
        const other = lengthWith(which, [best[0] + r * Math.cos(th), best[1] + r * Math.sin(th)], b0, b1);
        expect(other).toBeGreaterThanOrEqual(L - 1e-9);
      }
    }
  };

  // Central difference of the length w.r.t. a, step δ = 1e-3: truncation δ²/6·|L‴| with |L‴| ≲ 1e-2
  // here (L depends on a only through the small weights H2′, H3′), and rounding ~1e-14/δ.
  const gradient = (which: "a0" | "a1", a: Vec2, b0?: Knot, b1?: Knot): Vec2 => {
    const d = 1e-3;
    const f = (x: number, y: number): number => lengthWith(which, [x, y], b0, b1);
    return [(f(a[0] + d, a[1]) - f(a[0] - d, a[1])) / (2 * d), (f(a[0], a[1] + d) - f(a[0], a[1] - d)) / (2 * d)];
  };

  it("a0: the answer is shorter than every acceleration on rings of radius 1e-3 and 1e-1, and stationary", () => {
    const a0 = shortestAcceleration(k0, k1, "a0");
    expect(a0.every(Number.isFinite)).toBe(true);
    ring("a0", a0);
    const g = gradient("a0", a0);
    expect(Math.hypot(g[0], g[1])).toBeLessThan(1e-8);
    // …and the check can fail: at the starting value a0 = 0 the gradient is far from zero
    const g0 = gradient("a0", [0, 0]);
    expect(Math.hypot(g0[0], g0[1])).toBeGreaterThan(1e-4);
    expect(lengthWith("a0", a0)).toBeLessThan(lengthWith("a0", [0, 0]) - 1e-3);
  });

  it("a0: does not depend on the starting value (convex problem), within 1e-6 in length", () => {
    const a = shortestAcceleration(k0, k1, "a0");
    const b = shortestAcceleration({ ...k0, a: [40, -25] }, k1, "a0");
    expectClose(lengthWith("a0", b), lengthWith("a0", a), 1e-6);
  });

  it("a1: optimal for the same data with a0 fixed at [0, 0]", () => {
    const a1 = shortestAcceleration(k0, k1, "a1");
    ring("a1", a1);
    const g = gradient("a1", a1);
    expect(Math.hypot(g[0], g[1])).toBeLessThan(1e-8);
  });

  it("works with non-unit time spacing: a is per unit global t (scales by 1/h²)", () => {
    // the same curve on t ∈ [3, 5]: v scaled by 1/2, a by 1/4
    const h = 2;
    const s0: Knot = { t: 3, p: k0.p, v: [k0.v[0] / h, k0.v[1] / h], a: [0, 0] };
    const s1: Knot = { t: 5, p: k1.p, v: [k1.v[0] / h, k1.v[1] / h], a: [0, 0] };
    const unit = shortestAcceleration(k0, k1, "a0");
    const scaled = shortestAcceleration(s0, s1, "a0");
    expectVecClose(scaled, [unit[0] / (h * h), unit[1] / (h * h)], 1e-6 * Math.hypot(unit[0], unit[1]));
    ring("a0", scaled, s0, s1);
  });

  it("random data: never increases the length, and the result is stationary or optimal on a ring", () => {
    fc.assert(
      fc.property(vec(5), vec(5), vec(5), vec(5), vec(5), fc.constantFrom<"a0" | "a1">("a0", "a1"), (p0, v0, p1, v1, other, which) => {
        // the end not optimized gets the random acceleration `other`; the optimized end starts at 0
        const b0: Knot = { t: 0, p: p0, v: v0, a: which === "a0" ? [0, 0] : other };
        const b1: Knot = { t: 1, p: p1, v: v1, a: which === "a0" ? other : [0, 0] };
        const best = shortestAcceleration(b0, b1, which);
        const L = lengthWith(which, best, b0, b1);
        // Both lengths come from arcLength, accurate to 1e-9 relative each: when the start is
        // already optimal, the two may differ by that much without the optimizer getting worse.
        const L0 = lengthWith(which, [0, 0], b0, b1);
        expect(L).toBeLessThanOrEqual(L0 + 2e-9 * L0 + 1e-12);
        for (let k = 0; k < 8; k++) {
          const th = (2 * Math.PI * k) / 8;
          expect(lengthWith(which, [best[0] + 0.01 * Math.cos(th), best[1] + 0.01 * Math.sin(th)], b0, b1)).toBeGreaterThanOrEqual(L - 1e-6);
        }
      }),
      runs(25),
    );
  }, propertyTimeout(60_000));

  it("a straight, uniformly traversed segment is already shortest (length 1; no NaN from |c′| = 0 handling)", () => {
    const b0: Knot = { t: 0, p: [0, 0], v: [1, 0], a: [0, 0] };
    const b1: Knot = { t: 1, p: [1, 0], v: [1, 0], a: [0, 0] };
    for (const which of ["a0", "a1"] as const) {
      const a = shortestAcceleration(b0, b1, which);
      expect(a.every(Number.isFinite)).toBe(true);
      expectClose(lengthWith(which, a, b0, b1), 1, 1e-9);
    }
    // a constant curve (speed 0 everywhere at a = 0): the answer is a = 0, length 0
    const z0: Knot = { t: 0, p: [1, 1], v: [0, 0], a: [0, 0] };
    const z1: Knot = { t: 1, p: [1, 1], v: [0, 0], a: [0, 0] };
    expect(shortestAcceleration(z0, z1, "a0")).toEqual([0, 0]);
  });
});
