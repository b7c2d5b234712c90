import { describe, expect, it } from "vitest";
import { add, cross, distance, dot, length, lerp, scale, sub, vec2 } from "../../../src/core/index";

describe("vec helpers", () => {
  it("compute the usual operations on [x, y] tuples", () => {
    expect(vec2(1, 2)).toEqual([1, 2]);
    expect(add([1, 2], [3, -5])).toEqual([4, -3]);
    expect(sub([1, 2], [3, -5])).toEqual([-2, 7]);
    expect(scale([1, -2], 3)).toEqual([3, -6]);
    expect(dot([1, 2], [3, 4])).toBe(11);
    expect(cross([1, 0], [0, 1])).toBe(1); // counter-clockwise is positive
    expect(cross([0, 1], [1, 0])).toBe(-1);
    expect(length([3, 4])).toBe(5);
    expect(length([3e200, 4e200]) / 5e200).toBeCloseTo(1, 14); // no overflow in the squares
    expect(distance([1, 1], [4, 5])).toBe(5);
    expect(lerp([0, 0], [2, 4], 0.25)).toEqual([0.5, 1]);
    expect(lerp([0, 0], [2, 4], 1)).toEqual([2, 4]);
  });
});
