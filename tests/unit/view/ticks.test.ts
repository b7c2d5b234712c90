// tickValues (src/view/ticks.ts): bounded, ascending, inside the range, for any input.
import fc from "fast-check";
import { runs } from "../runs";
import { describe, expect, test } from "vitest";
import { MAX_TICKS, tickValues } from "../../../src/view/ticks";

describe("tickValues", () => {
  test("the multiples of the step in the range", () => {
    expect(tickValues(-1, 1, 0.5)).toEqual([-1, -0.5, 0, 0.5, 1]);
    expect(tickValues(0.05, 0.35, 0.1)).toEqual([0.1, 0.2, 0.30000000000000004]);
    expect(tickValues(2, 1, 0.5)).toEqual([]);
    expect(tickValues(0, 1, 0)).toEqual([]);
    expect(tickValues(0, 1, NaN)).toEqual([]);
    expect(tickValues(0, Infinity, 1)).toEqual([]);
    expect(tickValues(0, 1000, 1)).toEqual([]); // 1001 > MAX_TICKS + 1
    expect(tickValues(0, 10, 1, 5)).toEqual([]);
  });

  test("far from 0: none once the step is too fine for the doubles there (the old loop spun here)", () => {
    expect(tickValues(5e8, 5e8 + 1e-6, 1e-7)).toEqual([]); // k ≈ 5e15, above 2^52
    expect(tickValues(1e12, 1e12 + 1e-6, 1e-7)).toEqual([]);
    expect(tickValues(1e4, 1e4 + 1e-9, 1e-10)).toEqual([]); // safe k, but only ~55 ulps apart
    expect(tickValues(5e8, 5e8 + 2, 0.5)).toEqual([5e8, 5e8 + 0.5, 5e8 + 1, 5e8 + 1.5, 5e8 + 2]);
  });

  test("any input: at most max + 1 ticks, strictly ascending, inside [lo, hi]", () => {
    const num = fc.oneof(fc.double(), fc.double({ min: -1e13, max: 1e13, noNaN: true }));
    const step = fc.oneof(fc.double(), fc.double({ min: 1e-12, max: 1e3, noNaN: true }));
    fc.assert(
      fc.property(num, num, step, (a, b, s) => {
        const [lo, hi] = a <= b ? [a, b] : [b, a];
        const ts = tickValues(lo, hi, s);
        expect(ts.length).toBeLessThanOrEqual(MAX_TICKS + 1);
        for (let i = 0; i < ts.length; i++) {
          expect(ts[i]).toBeGreaterThanOrEqual(lo);
          expect(ts[i]).toBeLessThanOrEqual(hi);
          if (i > 0) expect(ts[i]).toBeGreaterThan(ts[i - 1]);
        }
      }),
      runs(2000),
    );
  });
});
