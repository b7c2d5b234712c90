import { describe, expect, test } from "vitest";
import { formatRational, parseRational, rational, type Rational } from "../../../src/core/rational";
import { exactSixPointData, standsFor } from "../../../src/model/exact-six-points";
import { EXERCISE1_POINTS } from "../../../src/model/presets";

const show = (d: [Rational, Rational][] | null): string[] => (d ?? []).map(([x, y]) => `(${formatRational(x)}, ${formatRational(y)})`);

describe("exercise 1's Hermite data as exact fractions", () => {
  test("the notes' points at the stored times 0, 0.2, …, 1: v0 = (143/6, −269/6), a0 = (−1000/3, 800), v1 = (143/6, −563/12), a1 = (1000/3, −9025/12)", () => {
    // By hand (five-step differences on h = 1/5): v0x = 5 · (−137/60·1 + 5·2 − 5·2 + 10/3·3 − 5/4·3 + 1/5·4) = 143/6,
    // the others likewise; 0.2 as a double stands for 1/5 (its simplest rational).
    const six = { points: EXERCISE1_POINTS.map((p) => [p[0], p[1]] as [number, number]), times: [0, 0.2, 0.4, 0.6, 0.8, 1] };
    const data = exactSixPointData(six, (_, __, stored) => standsFor(stored));
    expect(show(data)).toEqual(["(1, 0)", "(143/6, -269/6)", "(-1000/3, 800)", "(4, 1)", "(143/6, -563/12)", "(1000/3, -9025/12)"]);
  });

  test("typed fractions are used as typed: y = t⁵ at t = 0, 1/3, …, 5/3 gives v1 = 5·(5/3)⁴ = 3125/81, a1 = 20·(5/3)³ = 2500/27", () => {
    const times = [0, 1, 2, 3, 4, 5].map((i) => rational(BigInt(i), 3n));
    const ys = times.map((t) => rational(t.n ** 5n, t.d ** 5n)); // 0, 1/243, 32/243, 1, 1024/243, 3125/243
    const six = { points: times.map((t, i) => [Number(t.n) / Number(t.d), Number(ys[i].n) / Number(ys[i].d)] as [number, number]), times: times.map((t) => Number(t.n) / Number(t.d)) };
    const typed = (kind: "x" | "y" | "t", i: number, stored: number): Rational => standsFor(stored, kind === "y" ? ys[i] : times[i]);
    expect(show(exactSixPointData(six, typed))).toEqual(["(0, 0)", "(1, 0)", "(0, 0)", "(5/3, 3125/243)", "(1, 3125/81)", "(0, 2500/27)"]);
  });

  test("a typed rational stands for itself only while the stored double is its rounding", () => {
    const typed = parseRational("0.1000000000000000000001")!; // rounds to the double 0.1, whose simplest rational is 1/10
    expect(formatRational(standsFor(0.1, typed))).toBe("1000000000000000000001/10000000000000000000000");
    expect(formatRational(standsFor(0.1))).toBe("1/10");
    expect(formatRational(standsFor(0.25, typed))).toBe("1/4"); // typed for another value: the stored double's own
    expect(formatRational(standsFor(143 / 6))).toBe("143/6");
  });

  test("two times standing for one rational: no answer (null), not an exception", () => {
    const six = { points: EXERCISE1_POINTS.map((p) => [p[0], p[1]] as [number, number]), times: [0, 0.2, 0.4, 0.6, 0.8, 1] };
    expect(exactSixPointData(six, (kind, i, stored) => (kind === "t" && i === 2 ? rational(1n, 5n) : standsFor(stored)))).toBeNull();
  });
});
