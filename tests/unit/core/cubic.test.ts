import { describe, expect, it } from "vitest";
import fc from "fast-check";
import { CubicHermiteSpline, QuinticSpline, type Vec2 } from "../../../src/core/index";
import { dataScale, deCasteljau, derivBound, expectVecClose, knotsArb, polyDeriv } from "./helpers";

const EPS = 2.220446049250313e-16;

describe("CubicHermiteSpline", () => {
  it("meets p and v at both ends of every segment (from its coefficients), and ignores a", () => {
    fc.assert(
      fc.property(knotsArb(), (ks) => {
        const s = new CubicHermiteSpline(ks);
        for (let i = 0; i < s.segmentCount; i++) {
          const { x, y } = s.coefficients(i);
          expect(x).toHaveLength(4);
          const h = ks[i + 1].t - ks[i].t;
          const tol = (k: number): number => 200 * EPS * Math.max(derivBound(x, 0), derivBound(y, 0), 1) / h ** k;
          for (const [tau, kn] of [[0, ks[i]], [1, ks[i + 1]]] as const) {
            expectVecClose([polyDeriv(x, tau, 0), polyDeriv(y, tau, 0)], kn.p, tol(0));
            expectVecClose([polyDeriv(x, tau, 1) / h, polyDeriv(y, tau, 1) / h], kn.v, tol(1));
          }
        }
        const other = new CubicHermiteSpline(ks.map((k) => ({ ...k, a: [k.a[1] + 1, -k.a[0]] as Vec2 })));
        const t = (ks[0].t + ks[ks.length - 1].t) / 2;
        expect(other.point(t)).toEqual(s.point(t));
      }),
    );
  });

  it("is C¹ across knots and its derivatives above order 3 are zero", () => {
    fc.assert(
      fc.property(knotsArb(), (ks) => {
        const s = new CubicHermiteSpline(ks);
        for (let i = 1; i + 1 < ks.length; i++) {
          const hl = ks[i].t - ks[i - 1].t, hr = ks[i + 1].t - ks[i].t;
          const eta = 1e-7 * Math.min(hl, hr);
          for (let k = 0; k <= 1; k++) {
            // |D_k(t±η) − D_k(t)| ≤ η·max|D_(k+1)|, bounded from both segments' coefficients
            const b = (j: number, h: number): number => {
              const { x, y } = s.coefficients(j);
              return Math.max(derivBound(x, k + 1), derivBound(y, k + 1)) / h ** (k + 1);
            };
            const tol = 2 * eta * Math.max(b(i - 1, hl), b(i, hr)) + 1e5 * EPS * dataScale(ks) / Math.min(hl, hr) ** k;
            expectVecClose(s.derivative(ks[i].t - eta, k), s.derivative(ks[i].t + eta, k), tol);
          }
        }
        expect(s.derivative(ks[0].t, 4)).toEqual([0, 0]);
      }),
    );
  });

  it("reduces to the quintic when the quintic's data is that of a cubic polynomial", () => {
    // c(τ) = (τ³ − τ, 2τ² + 1): p0 = (0, 1), v0 = (−1, 0), a0 = (0, 4), p1 = (0, 3), v1 = (2, 4), a1 = (6, 4)
    const ks = [
      { t: 0, p: [0, 1] as Vec2, v: [-1, 0] as Vec2, a: [0, 4] as Vec2 },
      { t: 1, p: [0, 3] as Vec2, v: [2, 4] as Vec2, a: [6, 4] as Vec2 },
    ];
    const c = new CubicHermiteSpline(ks), q = new QuinticSpline(ks);
    for (const t of [0, 0.2, 0.5, 0.9, 1]) {
      expectVecClose(c.point(t), [t ** 3 - t, 2 * t * t + 1], 1e-14);
      expectVecClose(c.point(t), q.point(t), 1e-14);
      expectVecClose(c.derivative(t, 2), [6 * t, 4], 1e-13);
    }
  });

  it("bezier() gives cubic control points that reproduce the curve; sample() matches point()", () => {
    fc.assert(
      fc.property(knotsArb(), fc.double({ min: 0, max: 1, noNaN: true }), (ks, tau) => {
        const s = new CubicHermiteSpline(ks);
        s.bezier().forEach((ctrl, i) => {
          expect(ctrl).toHaveLength(4);
          const h = ks[i + 1].t - ks[i].t;
          expectVecClose(s.point(ks[i].t + tau * h), deCasteljau(ctrl, tau), 1e-12 * dataScale(ks) * 10 * Math.max(1, h));
        });
        const ts = ks.map((k) => k.t);
        const out = s.sample(ts, new Float64Array(2 * ts.length), 1);
        ts.forEach((t, k) => expectVecClose([out[2 * k], out[2 * k + 1]], s.derivative(t, 1), 1e-12 * dataScale(ks)));
      }),
    );
  });

  it("is frozen", () => {
    const s = new CubicHermiteSpline([
      { t: 0, p: [0, 0], v: [1, 0], a: [0, 0] },
      { t: 1, p: [1, 0], v: [1, 0], a: [0, 0] },
    ]);
    expect(Object.isFrozen(s)).toBe(true);
    expect(s.arcLength()).toBeCloseTo(1, 14);
  });
});
