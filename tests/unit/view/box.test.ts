import { describe, expect, it } from "vitest";
import { boxAround, boxOfPoints, intersects, outset, snapToPixels, union } from "../../../src/view/box";

describe("boxes", () => {
  it("bound the finite points only, and none when there are none", () => {
    expect(boxOfPoints([3, 4, NaN, 0, -1, 9, 2, Infinity])).toEqual({ x0: -1, y0: 4, x1: 3, y1: 9 });
    expect(boxOfPoints([NaN, NaN])).toBeNull();
    expect(boxAround(NaN, 0, 3)).toBeNull();
  });

  it("grow, join and meet as boxes do (touching counts)", () => {
    const a = { x0: 0, y0: 0, x1: 10, y1: 5 };
    expect(outset(a, 2)).toEqual({ x0: -2, y0: -2, x1: 12, y1: 7 });
    expect(union(a, null)).toBe(a);
    expect(union(a, { x0: -3, y0: 2, x1: 4, y1: 8 })).toEqual({ x0: -3, y0: 0, x1: 10, y1: 8 });
    expect(intersects(a, { x0: 10, y0: 5, x1: 11, y1: 6 })).toBe(true);
    expect(intersects(a, { x0: 10.01, y0: 0, x1: 11, y1: 1 })).toBe(false);
    expect(intersects(a, null)).toBe(false);
  });

  it("snap outwards to whole device pixels within the canvas", () => {
    expect(snapToPixels({ x0: 1.2, y0: -5, x1: 3.3, y1: 2.26 }, 100, 50, 2)).toEqual({ x0: 1, y0: 0, x1: 3.5, y1: 2.5 });
    expect(snapToPixels({ x0: 98.7, y0: 40, x1: 130, y1: 60 }, 100, 50, 1)).toEqual({ x0: 98, y0: 40, x1: 100, y1: 50 });
    expect(snapToPixels({ x0: 120, y0: 0, x1: 130, y1: 10 }, 100, 50, 1)).toBeNull();
  });
});
