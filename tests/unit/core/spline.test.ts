import { describe, expect, it } from "vitest";
import fc from "fast-check";
import { QuinticSpline, type Knot, type Vec2 } from "../../../src/core/index";
import { dataScale, deCasteljau, derivBound, expectClose, expectVecClose, knotsArb, polyDeriv } from "./helpers";

const EPS = 2.220446049250313e-16;

describe("QuinticSpline: Hermite conditions", () => {
  it("meets p, v, a at both ends of every segment (from each segment's own coefficients)", () => {
    fc.assert(
      fc.property(knotsArb(), (ks) => {
        const s = new QuinticSpline(ks);
        expect(s.segmentCount).toBe(ks.length - 1);
        for (let i = 0; i < s.segmentCount; i++) {
          const { x, y } = s.coefficients(i);
          const h = ks[i + 1].t - ks[i].t;
          // tolerance: a few ulp of the largest coefficient term, scaled back by h^k
          const tolK = (k: number): number => 1e3 * EPS * Math.max(derivBound(x, 0), derivBound(y, 0), 1) * 20 / Math.pow(h, k);
          for (const [tau, kn] of [[0, ks[i]], [1, ks[i + 1]]] as const) {
            const want = [kn.p, kn.v, kn.a];
            for (let k = 0; k <= 2; k++) {
              const got: Vec2 = [polyDeriv(x, tau, k) / Math.pow(h, k), polyDeriv(y, tau, k) / Math.pow(h, k)];
              expectVecClose(got, want[k], tolK(k), `segment ${i} τ=${tau} order ${k}`);
            }
          }
        }
      }),
    );
  });

  it("point/derivative at every knot return the knot's p, v, a", () => {
    fc.assert(
      fc.property(knotsArb(), (ks) => {
        const s = new QuinticSpline(ks);
        const tol = 1e-11 * dataScale(ks) * 10;
        for (const k of ks) {
          const h = Math.min(...ks.slice(1).map((kk, i) => kk.t - ks[i].t));
          expectVecClose(s.point(k.t), k.p, tol, "p");
          expectVecClose(s.derivative(k.t, 1), k.v, tol / h, "v");
          expectVecClose(s.derivative(k.t, 2), k.a, tol / (h * h), "a");
          expectVecClose(s.derivative(k.t, 0), k.p, tol, "order 0");
        }
      }),
    );
  });

  it("is C² across knots for random non-uniform spacing (one-sided limits at t ± η agree)", () => {
    fc.assert(
      fc.property(knotsArb(), (ks) => {
        const s = new QuinticSpline(ks);
        for (let i = 1; i + 1 < ks.length; i++) {
          const hl = ks[i].t - ks[i - 1].t, hr = ks[i + 1].t - ks[i].t;
          const eta = 1e-7 * Math.min(hl, hr);
          for (let k = 0; k <= 2; k++) {
            const l = s.derivative(ks[i].t - eta, k), r = s.derivative(ks[i].t + eta, k);
            // |D_k(t±η) − D_k(t)| ≤ η·max|D_(k+1)|; bound that from both segments' coefficients
            const b = (j: number, h: number): number => {
              const { x, y } = s.coefficients(j);
              return Math.max(derivBound(x, k + 1), derivBound(y, k + 1)) / Math.pow(h, k + 1);
            };
            const rounding = 1e3 * EPS * dataScale(ks) * 100 / Math.pow(Math.min(hl, hr), k);
            const tol = 2 * eta * Math.max(b(i - 1, hl), b(i, hr)) + rounding;
            expectVecClose(l, r, tol, `knot ${i} order ${k}`);
          }
        }
      }),
    );
  });

  it("derivatives agree with central finite differences of the next lower order", () => {
    fc.assert(
      fc.property(knotsArb(4), fc.double({ min: 0.05, max: 0.95, noNaN: true }), (ks, frac) => {
        const s = new QuinticSpline(ks);
        for (let i = 0; i < s.segmentCount; i++) {
          const h = ks[i + 1].t - ks[i].t;
          const t = ks[i].t + frac * h;
          const dlt = 1e-4 * h; // stays inside the segment since frac ∈ [0.05, 0.95]
          const { x, y } = s.coefficients(i);
          const B = (m: number): number => Math.max(derivBound(x, m), derivBound(y, m)) / Math.pow(h, m);
          for (let k = 1; k <= 5; k++) {
            const lo = s.derivative(t - dlt, k - 1), hi = s.derivative(t + dlt, k - 1);
            const fd: Vec2 = [(hi[0] - lo[0]) / (2 * dlt), (hi[1] - lo[1]) / (2 * dlt)];
            // central difference error: δ²/6·max|D_(k+2)| (truncation) + ~100ε·max|D_(k−1)|/δ (rounding)
            const tol = 2 * ((dlt * dlt / 6) * B(k + 2) + (100 * EPS * B(k - 1)) / dlt);
            expectVecClose(s.derivative(t, k), fd, tol, `segment ${i} order ${k}`);
          }
          expect(s.derivative(t, 6)).toEqual([0, 0]);
          expect(s.derivative(t, 9)).toEqual([0, 0]);
        }
      }),
    );
  });
});

describe("QuinticSpline: representation", () => {
  it("one unit segment equals the notes' basis form c = H0 p0 + H1 v0 + H2 a0 + H3 a1 + H4 v1 + H5 p1", () => {
    fc.assert(
      fc.property(knotsArb(2), fc.double({ min: 0, max: 1, noNaN: true }), ([k0, k1], tau) => {
        const ks: Knot[] = [{ ...k0, t: 0 }, { ...k1, t: 1 }];
        const s = new QuinticSpline(ks);
        const t = tau;
        const H = [
          1 - 10 * t ** 3 + 15 * t ** 4 - 6 * t ** 5,
          t - 6 * t ** 3 + 8 * t ** 4 - 3 * t ** 5,
          0.5 * t ** 2 - 1.5 * t ** 3 + 1.5 * t ** 4 - 0.5 * t ** 5,
          0.5 * t ** 3 - t ** 4 + 0.5 * t ** 5,
          -4 * t ** 3 + 7 * t ** 4 - 3 * t ** 5,
          10 * t ** 3 - 15 * t ** 4 + 6 * t ** 5,
        ];
        const data = [k0.p, k0.v, k0.a, k1.a, k1.v, k1.p];
        const want: Vec2 = [0, 1].map((d) => data.reduce((acc, w, i) => acc + H[i] * w[d], 0)) as unknown as Vec2;
        expectVecClose(s.point(t), want, 1e-12 * dataScale(ks) * 30);
      }),
    );
  });

  it("Bézier form (de Casteljau of bezier()) equals the Hermite form, for any spacing", () => {
    fc.assert(
      fc.property(knotsArb(), fc.double({ min: 0, max: 1, noNaN: true }), (ks, tau) => {
        const s = new QuinticSpline(ks);
        const bz = s.bezier();
        expect(bz).toHaveLength(s.segmentCount);
        bz.forEach((ctrl, i) => {
          expect(ctrl).toHaveLength(6);
          const t = ks[i].t + tau * (ks[i + 1].t - ks[i].t);
          const h = ks[i + 1].t - ks[i].t;
          expectVecClose(s.point(t), deCasteljau(ctrl, tau), 1e-12 * dataScale(ks) * 30 * Math.max(1, h * h));
        });
      }),
    );
  });

  it("extrapolates outside [start, end] with the end segments' polynomials", () => {
    const ks: Knot[] = [
      { t: 0, p: [0, 0], v: [1, 0], a: [0, 2] },
      { t: 1, p: [1, 1], v: [1, 2], a: [0, 2] },
      { t: 3, p: [2, 0], v: [0, -1], a: [1, 0] },
    ];
    const s = new QuinticSpline(ks);
    // segment 0 is (τ, τ²) exactly (data of that parabola), so c(−0.5) = (−0.5, 0.25)
    expectVecClose(s.point(-0.5), [-0.5, 0.25], 1e-14);
    const { x, y } = s.coefficients(1);
    const tau = (4 - 1) / 2;
    expectVecClose(s.point(4), [polyDeriv(x, tau, 0), polyDeriv(y, tau, 0)], 1e-12);
    expect(s.start).toBe(0);
    expect(s.end).toBe(3);
  });

  it("order ≥ 3 at an interior knot comes from the segment that starts there; at the end, from the last", () => {
    const ks: Knot[] = [
      { t: 0, p: [0, 0], v: [1, 0], a: [0, 0] },
      { t: 1, p: [1, 1], v: [0, 1], a: [1, -1] },
      { t: 2.5, p: [3, 0], v: [1, 1], a: [0, 0] },
    ];
    const s = new QuinticSpline(ks);
    for (let k = 3; k <= 5; k++) {
      const c1 = s.coefficients(1), c0 = s.coefficients(0);
      const h1 = 1.5;
      expectVecClose(s.derivative(1, k), [polyDeriv(c1.x, 0, k) / h1 ** k, polyDeriv(c1.y, 0, k) / h1 ** k], 1e-9);
      expectVecClose(s.derivative(2.5, k), [polyDeriv(c1.x, 1, k) / h1 ** k, polyDeriv(c1.y, 1, k) / h1 ** k], 1e-9);
      // the left segment's value differs here (not C³), so the choice is observable
      expect(Math.abs(polyDeriv(c0.x, 1, k) - polyDeriv(c1.x, 0, k) / h1 ** k)).toBeGreaterThan(1e-6);
    }
  });
});

describe("QuinticSpline: segmentIndex and sample", () => {
  const ks: Knot[] = [0, 0.5, 2, 2.25, 4].map((t, i) => ({ t, p: [i, i * i], v: [1, -i], a: [i, 0] }));
  const s = new QuinticSpline(ks);

  it("segmentIndex returns the segment starting at a knot, clamps, and matches a linear scan", () => {
    expect([0, 0.5, 2, 2.25, 4].map((t) => s.segmentIndex(t))).toEqual([0, 1, 2, 3, 3]);
    expect(s.segmentIndex(-100)).toBe(0);
    expect(s.segmentIndex(100)).toBe(3);
    expect(s.segmentIndex(0.4999)).toBe(0);
    expect(s.segmentIndex(2.2)).toBe(2);
    fc.assert(
      fc.property(knotsArb(8), fc.double({ min: -30, max: 30, noNaN: true }), (kk, t) => {
        const sp = new QuinticSpline(kk);
        let want = 0;
        for (let i = 0; i < kk.length - 1; i++) if (kk[i].t <= t) want = i;
        expect(sp.segmentIndex(t)).toBe(want);
      }),
    );
  });

  it("sample() equals point()/derivative() for sorted, unsorted and out-of-range ts, orders 0..6", () => {
    fc.assert(
      fc.property(
        knotsArb(6),
        fc.array(fc.double({ min: -2, max: 20, noNaN: true }), { minLength: 0, maxLength: 40 }),
        fc.boolean(),
        fc.integer({ min: 0, max: 6 }),
        (kk, raw, sorted, order) => {
          const sp = new QuinticSpline(kk);
          const ts = sorted ? [...raw, kk[kk.length - 1].t, ...kk.map((k) => k.t)].sort((a, b) => a - b) : raw;
          const out = sp.sample(ts, new Float64Array(2 * ts.length + 3), order);
          ts.forEach((t, k) => {
            const want = order === 0 ? sp.point(t) : sp.derivative(t, order);
            const tol = 1e-13 * Math.max(1, Math.abs(want[0]), Math.abs(want[1]));
            expectVecClose([out[2 * k], out[2 * k + 1]], want, tol, `t=${t}`);
          });
        },
      ),
    );
  });

  it("sample() accepts a Float64Array of times and returns the same out array", () => {
    const ts = new Float64Array([0, 1, 3]);
    const out = new Float64Array(6);
    expect(s.sample(ts, out)).toBe(out);
    expectVecClose([out[4], out[5]], s.point(3), 1e-15);
  });
});

describe("QuinticSpline: immutability", () => {
  it("is frozen, keeps frozen copies of its knots, and ignores later mutation of the input", () => {
    const input = [
      { t: 0, p: [0, 0] as [number, number], v: [1, 0] as [number, number], a: [0, 0] as [number, number] },
      { t: 1, p: [1, 0] as [number, number], v: [1, 0] as [number, number], a: [0, 0] as [number, number] },
    ];
    const s = new QuinticSpline(input);
    input[1].p[0] = 99;
    input[0].t = -5;
    expectVecClose(s.point(1), [1, 0], 1e-15);
    expect(s.start).toBe(0);
    expect(Object.isFrozen(s)).toBe(true);
    expect(Object.isFrozen(s.knots)).toBe(true);
    expect(Object.isFrozen(s.knots[0])).toBe(true);
    expect(Object.isFrozen(s.knots[0].p)).toBe(true);
    expect(() => {
      (s.knots as Knot[]).push(s.knots[0]);
    }).toThrow(TypeError);
  });
});
