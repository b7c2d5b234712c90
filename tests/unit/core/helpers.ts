// Test-side helpers, written independently of the code under test.
import fc from "fast-check";
import type { Knot, Vec2 } from "../../../src/core/index";

export const coord = (max = 10): fc.Arbitrary<number> =>
  fc.double({ min: -max, max, noNaN: true, noDefaultInfinity: true });
export const vec = (max = 10): fc.Arbitrary<Vec2> => fc.tuple(coord(max), coord(max));

/** 2..maxKnots knots with random data and random (non-uniform) spacing in [0.1, 3]. */
export const knotsArb = (maxKnots = 6): fc.Arbitrary<Knot[]> =>
  fc
    .record({
      t0: coord(5),
      gaps: fc.array(fc.double({ min: 0.1, max: 3, noNaN: true }), { minLength: 1, maxLength: maxKnots - 1 }),
      data: fc.array(fc.tuple(vec(), vec(), vec()), { minLength: maxKnots, maxLength: maxKnots }),
    })
    .map(({ t0, gaps, data }) => {
      const ks: Knot[] = [];
      let t = t0;
      for (let i = 0; i <= gaps.length; i++) {
        const [p, v, a] = data[i];
        ks.push({ t, p, v, a });
        if (i < gaps.length) t += gaps[i];
      }
      return ks;
    });

/** Value of the m-th derivative at x of Σ c[j] x^j, written out the long way. */
export function polyDeriv(c: ArrayLike<number>, x: number, m: number): number {
  let s = 0;
  for (let j = m; j < c.length; j++) {
    let f = 1;
    for (let r = 0; r < m; r++) f *= j - r;
    s += c[j] * f * Math.pow(x, j - m);
  }
  return s;
}

/** Σ_j |c_j| j!/(j−m)!: a bound on |m-th derivative| over x ∈ [−1, 1]. */
export function derivBound(c: ArrayLike<number>, m: number): number {
  let s = 0;
  for (let j = m; j < c.length; j++) {
    let f = 1;
    for (let r = 0; r < m; r++) f *= j - r;
    s += Math.abs(c[j]) * f;
  }
  return s;
}

/** de Casteljau evaluation of a Bézier curve. */
export function deCasteljau(ctrl: readonly Vec2[], s: number): Vec2 {
  let pts = ctrl.map((p) => [p[0], p[1]] as [number, number]);
  while (pts.length > 1) {
    const next: [number, number][] = [];
    for (let i = 0; i + 1 < pts.length; i++) {
      next.push([(1 - s) * pts[i][0] + s * pts[i + 1][0], (1 - s) * pts[i][1] + s * pts[i + 1][1]]);
    }
    pts = next;
  }
  return pts[0];
}

/** Largest absolute value in the knots' data (p, v·h-free): a scale for tolerances. */
export function dataScale(ks: readonly Knot[]): number {
  let m = 1;
  for (const k of ks) for (const w of [k.p, k.v, k.a]) m = Math.max(m, Math.abs(w[0]), Math.abs(w[1]));
  return m;
}

export function expectClose(actual: number, expected: number, tol: number, label = ""): void {
  if (!(Math.abs(actual - expected) <= tol)) {
    throw new Error(`${label} expected ${expected}, got ${actual} (|diff| ${Math.abs(actual - expected)} > tol ${tol})`);
  }
}

export function expectVecClose(actual: Vec2, expected: Vec2, tol: number, label = ""): void {
  expectClose(actual[0], expected[0], tol, `${label}[x]`);
  expectClose(actual[1], expected[1], tol, `${label}[y]`);
}
