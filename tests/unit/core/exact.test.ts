// Exact rationals (src/core/rational.ts) and exact Hermite interpolation (src/core/exact-hermite.ts)
// against the notes' printed fractions, hand-computed answers, the test-side rationals and doubles.
import fc from "fast-check";
import { describe, expect, test } from "vitest";
import { runs } from "../runs";
import {
  exactPowerForm,
  exactSixPoints,
  hermiteBasisMatrix,
  hermiteConditions,
  hermiteEndValues,
  invert,
} from "../../../src/core/exact-hermite";
import {
  add,
  div,
  formatRational,
  fromDouble,
  integer,
  mul,
  parseRational,
  rational,
  simplestRational,
  toNumber,
  type Rational,
} from "../../../src/core/rational";
import { QuinticSpline } from "../../../src/core/index";
import * as T from "./rational";

const r = (n: number, d = 1): Rational => rational(BigInt(n), BigInt(d));
const text = (rows: readonly (readonly Rational[])[]): string[][] => rows.map((row) => row.map(formatRational));

describe("rational", () => {
  test("arithmetic is exact and reduced: 1/6 + 1/3 = 1/2, (2/3)·(9/4) = 3/2, (1/2)/(−1/4) = −2", () => {
    expect(add(r(1, 6), r(1, 3))).toEqual(r(1, 2));
    expect(mul(r(2, 3), r(9, 4))).toEqual({ n: 3n, d: 2n });
    expect(div(r(1, 2), r(-1, 4))).toEqual({ n: -2n, d: 1n });
    expect(rational(6n, -4n)).toEqual({ n: -3n, d: 2n });
    expect(() => rational(1n, 0n)).toThrow(RangeError);
    expect(() => div(r(1), r(0))).toThrow(RangeError);
  });

  test("parses what a student copies from the notes: fractions, signs, decimals, e notation", () => {
    const cases: [string, string][] = [
      ["143/6", "143/6"], ["-1000/3", "-1000/3"], ["+2.5", "5/2"], [".5", "1/2"], ["1e-3", "1/1000"],
      ["2.5e+2/3", "250/3"], ["4/2", "2"], ["0/7", "0"], ["-0", "0"], ["12", "12"], ["1E2", "100"],
    ];
    for (const [input, want] of cases) expect(formatRational(parseRational(input)!), input).toBe(want);
    for (const bad of ["", "abc", "1/0", "2.5.1", "1//2", "1/-2", "/3", "3/", "1e", "1e12345", "0x10", "Infinity", "1 / 2", "--1"]) {
      expect(parseRational(bad), bad).toBeNull();
    }
  });

  test("fromDouble is the double exactly; toNumber of it gives the double back", () => {
    expect(fromDouble(0.1)).toEqual(T.fromDouble(0.1));
    fc.assert(
      fc.property(fc.double({ noNaN: true, noDefaultInfinity: true }), (x) => {
        const q = fromDouble(x), ref = T.reduce(T.fromDouble(x));
        expect([q.n, q.d]).toEqual([ref.n, ref.d]);
        expect(Object.is(toNumber(q), x === 0 ? 0 : x)).toBe(true);
      }),
      runs(300),
    );
  });

  test("toNumber is correctly rounded for quotients of safe integers (JS division is)", () => {
    fc.assert(
      fc.property(fc.maxSafeInteger(), fc.maxSafeInteger().filter((d) => d !== 0), (n, d) => {
        expect(toNumber(rational(BigInt(n), BigInt(d)))).toBe(n / d === 0 ? 0 : n / d);
      }),
      runs(300),
    );
  });

  test("toNumber refuses a value past the double range with a RangeError, and rounds tiny values to 0 or a subnormal", () => {
    expect(() => toNumber(rational(10n ** 309n))).toThrow(RangeError);
    expect(() => toNumber(rational(-(2n ** 1024n)))).toThrow(RangeError);
    expect(toNumber(fromDouble(Number.MAX_VALUE))).toBe(Number.MAX_VALUE);
    expect(toNumber(rational(1n, 10n ** 400n))).toBe(0);
    expect(toNumber(rational(3n, 1n << 1075n))).toBe(2 * Number.MIN_VALUE); // 1.5 ulp → ties to even
  });

  test("simplestRational: the smallest-denominator rational that rounds to the double", () => {
    expect(formatRational(simplestRational(0.2))).toBe("1/5");
    expect(formatRational(simplestRational(143 / 6))).toBe("143/6");
    expect(formatRational(simplestRational(-1000 / 3))).toBe("-1000/3");
    expect(formatRational(simplestRational(3))).toBe("3");
    expect(formatRational(simplestRational(0))).toBe("0");
    expect(formatRational(simplestRational(1 / 3))).toBe("1/3");
    fc.assert(
      fc.property(fc.integer({ min: -1e6, max: 1e6 }), fc.integer({ min: 1, max: 1e4 }), (n, d) => {
        const x = n / d, s = simplestRational(x);
        expect(toNumber(s)).toBe(x === 0 ? 0 : x); // it rounds to x
        expect(s.d <= BigInt(d)).toBe(true); // and is at least as simple as n/d
      }),
      runs(300),
    );
    fc.assert(
      fc.property(fc.double({ noNaN: true, noDefaultInfinity: true, min: -1e300, max: 1e300 }), (x) => {
        expect(toNumber(simplestRational(x))).toBe(x === 0 ? 0 : x);
      }),
      runs(200),
    );
  });
});

describe("the Hermite basis from its end conditions, exactly", () => {
  test("k = 2 is the notes' quintic basis (§9.2), coefficients of 1, τ, …, τ⁵", () => {
    expect(text(hermiteBasisMatrix(2))).toEqual([
      ["1", "0", "0", "-10", "15", "-6"], // H0 = 1 − 10τ³ + 15τ⁴ − 6τ⁵
      ["0", "1", "0", "-6", "8", "-3"], // H1 = τ − 6τ³ + 8τ⁴ − 3τ⁵
      ["0", "0", "1/2", "-3/2", "3/2", "-1/2"], // H2
      ["0", "0", "0", "1/2", "-1", "1/2"], // H3
      ["0", "0", "0", "-4", "7", "-3"], // H4
      ["0", "0", "0", "10", "-15", "6"], // H5
    ]);
  });

  test("k = 1 is the notes' cubic basis (§9.1, with the header's corrected coefficients)", () => {
    expect(text(hermiteBasisMatrix(1))).toEqual([
      ["1", "0", "-3", "2"],
      ["0", "1", "-2", "1"],
      ["0", "0", "-1", "1"],
      ["0", "0", "3", "-2"],
    ]);
  });

  test("k = 1..4: every H_i meets its defining conditions exactly (test-side polynomial arithmetic)", () => {
    for (let k = 1; k <= 4; k++) {
      const basis = hermiteBasisMatrix(k), conditions = hermiteConditions(k);
      expect(basis).toHaveLength(2 * k + 2);
      basis.forEach((row, i) => {
        const c = row.map((x) => T.q(x.n, x.d));
        conditions.forEach(({ end, order }, j) => {
          const value = T.reduce(T.polyAt(T.polyDiff(c, order), T.q(BigInt(end))));
          expect([value.n, value.d], `k=${k} H${i}^(${order})(${end})`).toEqual([i === j ? 1n : 0n, 1n]);
        });
      });
    }
    expect(() => hermiteConditions(5)).toThrow(RangeError);
  });

  test("the mirror symmetries of §9.2: H0(τ) = H5(1 − τ), H1(τ) = −H4(1 − τ), H2(τ) = H3(1 − τ)", () => {
    const b = hermiteBasisMatrix(2).map((row) => row.map((x) => T.q(x.n, x.d)));
    for (const tau of [T.q(0n), T.q(1n, 3n), T.q(7n, 10n), T.q(1n)]) {
      const mirror = T.sub(T.q(1n), tau);
      const at = (i: number, x: T.Q): T.Q => T.reduce(T.polyAt(b[i], x));
      expect(at(0, tau)).toEqual(at(5, mirror));
      expect(at(1, tau)).toEqual(T.reduce(T.neg(at(4, mirror))));
      expect(at(2, tau)).toEqual(at(3, mirror));
    }
  });

  test("the end-condition table (the applet's 6×6): every entry from the notes' basis by hand, the identity in the data's order", () => {
    // H0..H5 as printed in §9.2, test-side rationals; rows of the table: H(0), H′(0), H″(0), H″(1), H′(1), H(1)
    const Q = (n: number, d = 1): T.Q => T.q(BigInt(n), BigInt(d));
    const notes = [
      [Q(1), Q(0), Q(0), Q(-10), Q(15), Q(-6)],
      [Q(0), Q(1), Q(0), Q(-6), Q(8), Q(-3)],
      [Q(0), Q(0), Q(1, 2), Q(-3, 2), Q(3, 2), Q(-1, 2)],
      [Q(0), Q(0), Q(0), Q(1, 2), Q(-1), Q(1, 2)],
      [Q(0), Q(0), Q(0), Q(-4), Q(7), Q(-3)],
      [Q(0), Q(0), Q(0), Q(10), Q(-15), Q(6)],
    ];
    const rows: [number, number][] = [[0, 0], [1, 0], [2, 0], [2, 1], [1, 1], [0, 1]]; // (order, end)
    const table = hermiteEndValues(2);
    expect(table).toHaveLength(6);
    rows.forEach(([order, end], r) => {
      expect(hermiteConditions(2)[r]).toEqual({ order, end });
      for (let i = 0; i < 6; i++) {
        const byHand = T.reduce(T.polyAt(T.polyDiff(notes[i], order), Q(end)));
        const entry = table[r][i];
        expect([entry.n, entry.d], `H${i}^(${order})(${end})`).toEqual([byHand.n, byHand.d]);
        expect(formatRational(entry)).toBe(r === i ? "1" : "0");
      }
    });
    // the one the issue names: H2″(0) = 1 (row H″(0), column H2)
    expect(formatRational(table[2][2])).toBe("1");
    // the cubic's 4×4 and the septic's 8×8 are identities too
    for (const k of [1, 3]) hermiteEndValues(k).forEach((row, r) => row.forEach((x, i) => expect(formatRational(x)).toBe(r === i ? "1" : "0")));
  });

  test("invert refuses a singular matrix", () => {
    expect(() => invert([[r(1), r(2)], [r(2), r(4)]])).toThrow(RangeError);
  });
});

describe("exact power form and exercise 1", () => {
  test("exactPowerForm matches the double-precision curve at many τ (random small fractions)", () => {
    const small = fc.tuple(fc.integer({ min: -50, max: 50 }), fc.integer({ min: 1, max: 12 }));
    fc.assert(
      fc.property(fc.array(fc.tuple(small, small), { minLength: 6, maxLength: 6 }), (data) => {
        const xy = data.map(([a, b]) => [r(a[0], a[1]), r(b[0], b[1])] as const);
        const num = (q: Rational): number => Number(q.n) / Number(q.d);
        const [p0, v0, a0, a1, v1, p1] = xy.map(([x, y]) => [num(x), num(y)] as [number, number]);
        const curve = new QuinticSpline([{ t: 0, p: p0, v: v0, a: a0 }, { t: 1, p: p1, v: v1, a: a1 }]);
        const cx = exactPowerForm(xy.map((d) => d[0])), cy = exactPowerForm(xy.map((d) => d[1]));
        for (const tau of [0, 0.125, 0.3, 0.5, 0.77, 1]) {
          const at = (c: Rational[]): number => c.reduceRight((s, x) => s * tau + toNumber(x), 0);
          const p = curve.point(tau), size = 1 + Math.max(...xy.flat().map((q) => Math.abs(num(q))));
          expect(Math.abs(at(cx) - p[0])).toBeLessThan(1e-12 * 64 * size);
          expect(Math.abs(at(cy) - p[1])).toBeLessThan(1e-12 * 64 * size);
        }
      }),
      runs(100),
    );
  });

  test("exercise 1 (six points at t = 0, 0.2, …, 1): v0 = (143/6, −269/6), a0 = (−1000/3, 800), v1 = (143/6, −563/12), a1 = (1000/3, −9025/12)", () => {
    // by hand: the five-step forward difference at t = 0 with h = 1/5,
    // v0x = 5 · (−137/60·1 + 5·2 − 5·2 + 10/3·3 − 5/4·3 + 1/5·4) = 143/6
    const points = [[1, 0], [2, 0], [2, 2], [3, 1], [3, 2], [4, 1]];
    const times = [0, 1, 2, 3, 4, 5].map((i) => r(i, 5));
    const [x0, x5] = exactSixPoints(points.map((p) => integer(p[0])), times);
    const [y0, y5] = exactSixPoints(points.map((p) => integer(p[1])), times);
    const show = (e: { p: Rational; v: Rational; a: Rational }[]): string[] => e.flatMap((d) => [d.p, d.v, d.a].map(formatRational));
    expect(show([x0, y0])).toEqual(["1", "143/6", "-1000/3", "0", "-269/6", "800"]);
    expect(show([x5, y5])).toEqual(["4", "143/6", "1000/3", "1", "-563/12", "-9025/12"]);
  });
});
