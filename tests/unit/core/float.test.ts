import { describe, expect, it } from "vitest";
import { exponentOf, ldexp } from "../../../src/core/float";

describe("binary scaling helpers", () => {
  it("exponentOf brackets |x| between powers of two, subnormals included", () => {
    for (const x of [1, 1.5, 3, 0.75, 5e-324, 1e-310, 2.2250738585072014e-308, 1.7976931348623157e308, -6]) {
      const e = exponentOf(x);
      expect(2 ** e <= Math.abs(x) && Math.abs(x) < 2 ** (e + 1)).toBe(true);
    }
  });
  it("ldexp is exact by powers of two and rounds once into the subnormals", () => {
    for (const x of [1, 1.5, 3, 0.75, 1e-310, 2.2250738585072014e-308, -6, 1e300]) {
      expect(ldexp(ldexp(x, -500), 500)).toBe(Math.abs(x) < 1e-300 ? x * 0 : x);
      if (Math.abs(x) < 1e290) expect(ldexp(ldexp(x, 40), -40)).toBe(x);
    }
    expect(ldexp(1.5, -1074)).toBe(1e-323); // 1.5·2^−1074 rounds to even: 2·2^−1074
    expect(ldexp(3, 1023)).toBe(Infinity);
    expect(ldexp(1, 1023)).toBe(2 ** 1023);
    expect(ldexp(5e-324, 2097)).toBe(2 ** 1023);
  });
});
