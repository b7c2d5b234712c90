import { describe, expect, test } from "vitest";
import fc from "fast-check";
import { formatRational } from "../../../src/core/rational";
import { parseExactInput, parseNumberInput } from "../../../src/model/number-input";
import { runs } from "../runs";

describe("parseNumberInput", () => {
  test.each([
    ["1", 1],
    [" -2.5 ", -2.5],
    ["1e-3", 1e-3],
    ["1E3", 1000],
    ["\u22121", -1],
    ["\u22121.5e\u22122", -0.015],
    ["+3", 3],
    [".5", 0.5],
    ["5.", 5],
    ["1e9", 1e9],
  ])("%j → %d", (text, value) => {
    expect(parseNumberInput(text, "v0 x")).toEqual({ ok: true, value });
  });

  test("-0 becomes 0", () => {
    const r = parseNumberInput("-0", "x");
    expect(r.ok && Object.is(r.value, -0)).toBe(false);
    expect(r.ok && r.value).toBe(0);
  });

  test.each([
    ["", "v0 x: enter a number"],
    ["   ", "v0 x: enter a number"],
    ["abc", 'v0 x: "abc" is not a number'],
    ["NaN", 'v0 x: "NaN" is not a number'],
    ["Infinity", 'v0 x: "Infinity" is not a number'],
    ["-Infinity", 'v0 x: "-Infinity" is not a number'],
    ["0x10", 'v0 x: "0x10" is not a number'],
    ["1,5", 'v0 x: "1,5" is not a number'],
    ["1 2", 'v0 x: "1 2" is not a number'],
    ["--1", 'v0 x: "--1" is not a number'],
    ["e5", 'v0 x: "e5" is not a number'],
    ["2.5.1", 'v0 x: "2.5.1" is not a number (expected a number such as 2.5, −1000/3 or 1e-3)'],
    ["143/", 'v0 x: "143/" is not a number'],
    ["1/-3", 'v0 x: "1/-3" is not a number'],
    ["1/2/3", 'v0 x: "1/2/3" is not a number'],
    ["143/0", 'v0 x: "143/0" divides by zero'],
    ["1/0.0e5", 'v0 x: "1/0.0e5" divides by zero'],
    ["1e99999", 'v0 x: "1e99999" has an exponent of more than 4 digits'],
    ["1e400", "v0 x: 1e400 is too large (magnitude at most 1e+9)"],
    ["1e999", "v0 x: 1e999 is too large (magnitude at most 1e+9)"],
    ["-1e999", "v0 x: -1e999 is too large"],
    ["3000000001/3", "v0 x: 3000000001/3 is too large"],
    ["2e9", "v0 x: 2e9 is too large"],
    ["-1000000001", "v0 x: -1000000001 is too large"],
  ])("%j is rejected", (text, message) => {
    const r = parseNumberInput(text, "v0 x");
    expect(r).toEqual({ ok: false, error: expect.stringContaining(message) });
  });

  test("a custom bound", () => {
    expect(parseNumberInput("11", "t", 10).ok).toBe(false);
    expect(parseNumberInput("10", "t", 10).ok).toBe(true);
  });

  test("fractions as the notes print them: 143/6, −1000/3, +9025/12, a typeset minus, spaces round the slash", () => {
    const cases: [string, string, number][] = [
      ["143/6", "143/6", 143 / 6],
      ["-1000/3", "-1000/3", -1000 / 3],
      ["\u22121000/3", "-1000/3", -1000 / 3],
      ["+9025/12", "9025/12", 9025 / 12],
      [" -563 / 12 ", "-563/12", -563 / 12],
      ["2.5/0.5", "5", 5],
      ["1e3/3", "1000/3", 1000 / 3],
      ["0.2", "1/5", 0.2],
      ["-0/7", "0", 0],
    ];
    for (const [text, exact, value] of cases) {
      const r = parseExactInput(text, "v0 x");
      expect(r.ok && formatRational(r.value.exact), text).toBe(exact);
      expect(r.ok && r.value.value, text).toBe(value);
    }
  });

  test("exactly the bound is allowed, a hair above is not (compared exactly, not after rounding)", () => {
    expect(parseNumberInput("3000000000/3", "x")).toEqual({ ok: true, value: 1e9 });
    expect(parseNumberInput("1000000000.0000000001", "x").ok).toBe(false);
  });

  test("n/d is the double nearest n/d (JS division of safe integers is correctly rounded)", () => {
    fc.assert(
      fc.property(fc.integer({ min: -1e9, max: 1e9 }), fc.integer({ min: 1, max: 1e6 }), (n, d) => {
        const r = parseNumberInput(`${n}/${d}`, "x");
        expect(r).toEqual({ ok: true, value: n / d === 0 ? 0 : n / d });
      }),
      runs(300),
    );
  });
});
