import { describe, expect, it } from "vitest";
import fc from "fast-check";
import { formatTick, niceStep } from "../../../src/view/nice-step";

describe("niceStep", () => {
  it.each([
    [10, 10, 1],
    [10, 5, 2],
    [10, 2, 5],
    [1, 10, 0.1],
    [0.3, 3, 0.1],
    [7, 1, 5],
    [9, 1, 10],
    [2.5e9, 5, 5e8],
  ])("niceStep(%f, %i) = %f", (span, n, step) => {
    expect(niceStep(span, n)).toBeCloseTo(step, 12);
  });

  it("is always 1, 2 or 5 × 10^k and gives about targetCount intervals", () => {
    fc.assert(
      fc.property(fc.double({ min: 1e-9, max: 1e12, noNaN: true }), fc.integer({ min: 1, max: 50 }), (span, n) => {
        const s = niceStep(span, n);
        const m = s / Math.pow(10, Math.floor(Math.log10(s) + 1e-9));
        expect([1, 2, 5].some((k) => Math.abs(m - k) < 1e-9)).toBe(true);
        const count = span / s;
        expect(count).toBeGreaterThanOrEqual(n * 0.7 * (1 - 1e-12));
        expect(count).toBeLessThanOrEqual(n * 1.75 * (1 + 1e-12));
      }),
    );
  });

  it("falls back to 1 on degenerate input", () => {
    expect(niceStep(0, 5)).toBe(1);
    expect(niceStep(NaN, 5)).toBe(1);
    expect(niceStep(Infinity, 5)).toBe(1);
  });
});

describe("formatTick", () => {
  it("prints as many decimals as the step needs", () => {
    expect(formatTick(0.1 + 0.2, 0.1)).toBe("0.3");
    expect(formatTick(3 * 0.1, 0.1)).toBe("0.3");
    expect(formatTick(1.5, 0.5)).toBe("1.5");
    expect(formatTick(2, 0.5)).toBe("2.0");
    expect(formatTick(4, 2)).toBe("4");
    expect(formatTick(-0.25, 0.05)).toBe("-0.25");
    expect(formatTick(0.000123, 0.00001)).toBe("0.00012");
  });

  it("never prints -0", () => {
    expect(formatTick(-0, 1)).toBe("0");
    expect(formatTick(-1e-17, 0.1)).toBe("0");
    expect(formatTick(-0.00001, 0.5)).toBe("0");
  });

  it("uses exponent form for huge values", () => {
    expect(formatTick(3e9, 1e9)).toBe("3e+9");
    expect(formatTick(1.5e9, 5e8)).toBe("1.5e+9");
  });

  it("round-trips every grid value k·step to a short label", () => {
    fc.assert(
      fc.property(fc.integer({ min: -1000, max: 1000 }), fc.constantFrom(0.01, 0.02, 0.05, 0.1, 0.2, 0.5, 1, 2, 5, 10), (k, step) => {
        const text = formatTick(k * step, step);
        expect(Number(text)).toBeCloseTo(k * step, 9);
        expect(text).not.toMatch(/^-0(\.0*)?$/);
        expect(text.length).toBeLessThanOrEqual(8);
      }),
    );
  });
});
