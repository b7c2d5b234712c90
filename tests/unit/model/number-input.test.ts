import { describe, expect, test } from "vitest";
import { parseNumberInput } from "../../../src/model/number-input";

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
    ["1e400", "v0 x: 1e400 is too large (magnitude at most 1e+9)"],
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
});
