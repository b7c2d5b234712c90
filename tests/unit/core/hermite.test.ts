// Hermite segments of odd degree 2k + 1 (src/core/hermite.ts): the septic basis against its eight
// defining conditions in exact test-side rationals, the chain's end data and continuity, and its
// values against the exact power form of rational data.
import fc from "fast-check";
import { describe, expect, test } from "vitest";
import { runs } from "../runs";
import {
  CubicHermiteSpline,
  HermiteSpline,
  QuinticSpline,
  exactPowerForm,
  hermiteBasis,
  hermiteBasisMatrix,
  hermiteBasisTable,
  rational,
  rationalFromDouble,
  type Knot,
  type Rational,
} from "../../../src/core/index";
import { knotJumps, knotLimits } from "../../../src/core/jumps";
import * as T from "./rational";

const q = (n: number, d = 1): T.Q => T.q(BigInt(n), BigInt(d));
/** The septic basis H0⁷…H7⁷ (data p0, v0, a0, j0, j1, a1, v1, p1), coefficients of τ⁰…τ⁷, written out. */
const SEPTIC: T.Q[][] = [
  [q(1), q(0), q(0), q(0), q(-35), q(84), q(-70), q(20)],
  [q(0), q(1), q(0), q(0), q(-20), q(45), q(-36), q(10)],
  [q(0), q(0), q(1, 2), q(0), q(-5), q(10), q(-15, 2), q(2)],
  [q(0), q(0), q(0), q(1, 6), q(-2, 3), q(1), q(-2, 3), q(1, 6)],
  [q(0), q(0), q(0), q(0), q(-1, 6), q(1, 2), q(-1, 2), q(1, 6)],
  [q(0), q(0), q(0), q(0), q(5, 2), q(-7), q(13, 2), q(-2)],
  [q(0), q(0), q(0), q(0), q(-15), q(39), q(-34), q(10)],
  [q(0), q(0), q(0), q(0), q(35), q(-84), q(70), q(-20)],
];
/** Which condition H_i⁷ answers with its 1: (derivative order, end). */
const SEPTIC_CONDITIONS: [number, 0 | 1][] = [[0, 0], [1, 0], [2, 0], [3, 0], [3, 1], [2, 1], [1, 1], [0, 1]];

describe("the septic basis (degree 7, k = 3)", () => {
  test("each H_i⁷ is 1 at its own condition and 0 at the seven others (value, c′, c″, c‴ at τ = 0 and 1), exactly", () => {
    SEPTIC.forEach((row, i) => {
      SEPTIC_CONDITIONS.forEach(([order, end], j) => {
        const value = T.reduce(T.polyAt(T.polyDiff(row, order), q(end)));
        expect([value.n, value.d], `H${i}⁷ derivative ${order} at ${end}`).toEqual([i === j ? 1n : 0n, 1n]);
      });
    });
  });

  test("the core's exact basis is that table, and its doubles are the nearest doubles to it", () => {
    const exact = hermiteBasisMatrix(3);
    const table = hermiteBasisTable(3);
    SEPTIC.forEach((row, i) =>
      row.forEach((c, j) => {
        expect([exact[i][j].n, exact[i][j].d], `H${i}⁷ τ^${j}`).toEqual([c.n, c.d]);
        expect(table[i][j]).toBe(T.toDouble(c));
      }),
    );
  });

  test("hermiteBasis(3, τ, r) equals the exact derivative at rational τ to a few ulps", () => {
    for (const [n, d] of [[0, 1], [1, 7], [1, 2], [5, 8], [1, 1]]) {
      const tau = n / d;
      for (let r = 0; r <= 4; r++) {
        const got = hermiteBasis(3, tau, r);
        SEPTIC.forEach((row, i) => {
          const want = T.toDouble(T.polyAt(T.polyDiff(row, r), T.fromDouble(tau)));
          expect(Math.abs(got[i] - want), `H${i}⁷^(${r})(${tau})`).toBeLessThanOrEqual(1e-13 * (1 + Math.abs(want)) * 10 ** r);
        });
      }
    }
  });
});

/** A knot with jerk j and snap s. */
const knot = (t: number, p: [number, number], v: [number, number], a: [number, number], j: [number, number], s: [number, number]): Knot => ({ t, p, v, a, j, s });

describe("HermiteSpline", () => {
  const chain = [
    knot(0, [0, 0], [1, 2], [0.5, -1], [3, 1], [2, 2]),
    knot(1.5, [2, 1], [1, -1], [-2, 0.5], [-1, 4], [0, 1]),
    knot(2, [3, 3], [0, 1], [1, 1], [0, -2], [1, -1]),
    knot(4, [4, 0], [1, 0], [0, 0], [0, 0], [0, 0]),
  ];

  test("every segment meets its knots' p, v, a, j (k = 3) and s (k = 4) from both sides: a C^k chain", () => {
    for (const k of [1, 2, 3, 4]) {
      const c = new HermiteSpline(chain, k);
      expect(c.degree).toBe(2 * k + 1);
      chain.forEach((kn, i) => {
        const data = [kn.p, kn.v, kn.a, kn.j!, kn.s!];
        for (let r = 0; r <= k; r++) {
          // right limit (the segment starting here) and left limit (the segment ending here, by its end expansion)
          const right = i < chain.length - 1 ? c.derivative(kn.t, r) : null;
          const left = i > 0 ? leftLimit(c, i, r) : null;
          for (const side of [right, left]) {
            if (!side) continue;
            for (const d of [0, 1]) expect(Math.abs(side[d] - data[r][d]), `k=${k} knot ${i} order ${r}`).toBeLessThan(1e-12 * 16 ** r);
          }
        }
      });
    }
  });

  test("the septic's jerk is continuous at interior knots, the snap (order 4) jumps; the quintic's jerk jumps", () => {
    const septic = new HermiteSpline(chain, 3), quintic = new QuinticSpline(chain);
    const jump = (c: HermiteSpline | QuinticSpline, i: number, r: number): number => {
      const a = leftLimit(c, i, r), b = c.derivative(chain[i].t, r);
      return Math.hypot(a[0] - b[0], a[1] - b[1]);
    };
    for (const i of [1, 2]) {
      expect(jump(septic, i, 3)).toBeLessThan(1e-10);
      expect(jump(septic, i, 4)).toBeGreaterThan(1e-3);
      expect(jump(quintic, i, 3)).toBeGreaterThan(1e-3);
    }
  });

  test("values equal the exact power form of rational data (exactPowerForm, k = 1..4) to a few ulps of the data", () => {
    const small = fc.tuple(fc.integer({ min: -60, max: 60 }), fc.integer({ min: 1, max: 12 }));
    fc.assert(
      fc.property(fc.integer({ min: 1, max: 4 }), fc.array(fc.tuple(small, small), { minLength: 10, maxLength: 10 }), (k, data) => {
        const n = 2 * k + 2;
        const xy = data.slice(0, n).map(([a, b]) => [rational(BigInt(a[0]), BigInt(a[1])), rational(BigInt(b[0]), BigInt(b[1]))] as const);
        const num = (r: Rational): number => Number(r.n) / Number(r.d);
        // data order: derivatives 0..k at τ = 0, then k..0 at τ = 1
        const at = (i: number): [number, number] => [num(xy[i][0]), num(xy[i][1])];
        const end = (r: number): [number, number] => at(n - 1 - r);
        const names = ["p", "v", "a", "j", "s"] as const;
        const k0: Knot = { t: 0, p: at(0), v: at(1), a: [0, 0] }, k1: Knot = { t: 1, p: end(0), v: end(1), a: [0, 0] };
        for (let r = 2; r <= k; r++) {
          (k0 as unknown as Record<string, [number, number]>)[names[r]] = at(r);
          (k1 as unknown as Record<string, [number, number]>)[names[r]] = end(r);
        }
        // the doubles of the data (exact only for dyadic fractions) are the curve's data: their exact power form
        const exact = (axis: 0 | 1): T.Q[] => exactPowerForm(xy.map((d) => rationalFromDouble(num(d[axis]))), k).map((r) => T.q(r.n, r.d));
        const cx = exact(0), cy = exact(1);
        const c = new HermiteSpline([k0, k1], k);
        const size = 1 + Math.max(...xy.flat().map((r) => Math.abs(num(r))));
        for (const [tn, td] of [[0, 1], [1, 8], [1, 3], [1, 2], [4, 5], [1, 1]]) {
          const tau = tn / td;
          const p = c.point(tau);
          const want = [T.toDouble(T.polyAt(cx, T.fromDouble(tau))), T.toDouble(T.polyAt(cy, T.fromDouble(tau)))];
          expect(Math.abs(p[0] - want[0])).toBeLessThan(64 * Number.EPSILON * 64 * size);
          expect(Math.abs(p[1] - want[1])).toBeLessThan(64 * Number.EPSILON * 64 * size);
        }
      }),
      runs(100),
    );
  });

  test("k = 2 is the quintic and k = 1 the cubic, up to rounding", () => {
    const quintic = new QuinticSpline(chain), cubic = new CubicHermiteSpline(chain);
    const h2 = new HermiteSpline(chain, 2), h1 = new HermiteSpline(chain, 1);
    for (let t = -0.25; t <= 4.25; t += 0.125) {
      for (const r of [0, 1, 2, 3]) {
        const [a, b] = [quintic.derivative(t, r), h2.derivative(t, r)];
        const [c, d] = [cubic.derivative(t, r), h1.derivative(t, r)];
        const scale = 1 + Math.hypot(...a) + Math.hypot(...c);
        expect(Math.hypot(a[0] - b[0], a[1] - b[1])).toBeLessThan(1e-12 * scale);
        expect(Math.hypot(c[0] - d[0], c[1] - d[1])).toBeLessThan(1e-12 * scale);
      }
    }
  });

  test("arc length of a degree-7 and a degree-9 chain equals a fine composite Simpson sum of |c′| (1e-9 relative)", () => {
    for (const k of [3, 4]) {
      const c = new HermiteSpline(chain, k);
      let sum = 0;
      const m = 4000;
      for (let i = 0; i < chain.length - 1; i++) {
        const a = chain[i].t, b = chain[i + 1].t, h = (b - a) / m;
        const speed = (t: number): number => Math.hypot(...c.derivative(Math.min(t, b - 1e-15 * b), 1));
        for (let j = 0; j < m; j += 2) sum += (h / 3) * (speed(a + j * h) + 4 * speed(a + (j + 1) * h) + speed(a + (j + 2) * h));
      }
      expect(Math.abs(c.arcLength() - sum) / sum, `k = ${k}`).toBeLessThan(1e-9);
    }
  });

  test("a straight line is a straight line at every degree (p0 = 0, p1 = L, v = L, the rest zero)", () => {
    for (const k of [1, 2, 3, 4]) {
      const c = new HermiteSpline([knot(0, [0, 0], [3, 4], [0, 0], [0, 0], [0, 0]), knot(1, [3, 4], [3, 4], [0, 0], [0, 0], [0, 0])], k);
      expect(Math.abs(c.arcLength() - 5)).toBeLessThan(1e-12);
      const p = c.point(0.3);
      expect(Math.abs(p[0] - 0.9) + Math.abs(p[1] - 1.2)).toBeLessThan(1e-14);
    }
  });

  test("bad k or a bad jerk is refused with a message naming it", () => {
    expect(() => new HermiteSpline(chain, 5)).toThrow(/k must be 1, 2, 3 or 4/);
    expect(() => new HermiteSpline(chain, 2.5)).toThrow(RangeError);
    const bad = chain.map((k, i) => (i === 2 ? { ...k, j: [1, Number.NaN] as [number, number] } : k));
    expect(() => new HermiteSpline(bad, 3)).toThrow(/knots\[2\]\.j\[1\]/);
  });
});

/** The left limit of derivative r at knot i: the segment i − 1's expansion about its end, at u = 0. */
function leftLimit(c: HermiteSpline | QuinticSpline, i: number, r: number): [number, number] {
  const e = c.endCoefficients(i - 1);
  const h = c.knots[i].t - c.knots[i - 1].t;
  let f = 1;
  for (let s = 2; s <= r; s++) f *= s;
  return [(e.x[r] * f) / h ** r, (e.y[r] * f) / h ** r];
}

describe("knotLimits (the cursor's left and right derivatives at a knot)", () => {
  const chain: Knot[] = [
    { t: 0, p: [0, 0], v: [1, 2], a: [0, 0] },
    { t: 1, p: [2, 1], v: [1, -1], a: [-2, 1] },
    { t: 2.5, p: [4, 0], v: [1, 1], a: [0, 0] },
  ];
  test("the quintic's c″ from both sides is the knot's a; its c‴ sides differ by the jump table's Δc‴", () => {
    const c = new QuinticSpline(chain);
    const two = knotLimits(c, 1, 2);
    for (const side of [two.left, two.right]) for (const d of [0, 1]) expect(Math.abs(side[d] - chain[1].a[d])).toBeLessThan(1e-12);
    const three = knotLimits(c, 1, 3);
    const jump = Math.hypot(three.right[0] - three.left[0], three.right[1] - three.left[1]);
    expect(jump).toBeGreaterThan(1);
    expect(Math.abs(jump - knotJumps(c)[0].magnitude[3])).toBeLessThan(1e-12 * jump);
    // against central differences of c″ just inside each segment
    const e = 1e-6;
    const fd = (t: number): [number, number] => {
      const a = c.derivative(t + e, 2), b = c.derivative(t - e, 2);
      return [(a[0] - b[0]) / (2 * e), (a[1] - b[1]) / (2 * e)];
    };
    const [l, r] = [fd(1 - 2 * e), fd(1 + 2 * e)];
    for (const d of [0, 1]) {
      expect(Math.abs(three.left[d] - l[d])).toBeLessThan(1e-3 * (1 + Math.abs(l[d])));
      expect(Math.abs(three.right[d] - r[d])).toBeLessThan(1e-3 * (1 + Math.abs(r[d])));
    }
    expect(() => knotLimits(c, 0, 2)).toThrow(RangeError);
    expect(() => knotLimits(c, 2, 2)).toThrow(RangeError);
  });

  test("the septic's c‴ from both sides is the knot's jerk (absent: 0)", () => {
    const s = new HermiteSpline(chain.map((k, i) => (i === 1 ? { ...k, j: [3, -4] as [number, number] } : k)), 3);
    const { left, right } = knotLimits(s, 1, 3);
    for (const side of [left, right]) expect(Math.abs(side[0] - 3) + Math.abs(side[1] + 4)).toBeLessThan(1e-10);
  });
});
