import { describe, expect, test } from "vitest";
import { summarize, THUMB_HEIGHT, THUMB_WIDTH, thumbnailPath } from "../../../src/embed/work-summary";
import { defaultState } from "../../../src/model/defaults";

describe("summarize / thumbnailPath", () => {
  test("names the mode and knot count", () => {
    expect(summarize(defaultState())).toBe("segment, 2 knots");
    const knots = Array.from({ length: 7 }, (_, i) => ({ t: i, p: [i, i % 2] as [number, number], v: [1, 0] as [number, number], a: [0, 0] as [number, number] }));
    expect(summarize({ ...defaultState(), mode: "piecewise", knots })).toBe("chain, 7 knots");
  });

  test("the thumbnail path stays inside its box and has a bounded number of points", () => {
    const d = thumbnailPath(defaultState().knots);
    expect(d.startsWith("M")).toBe(true);
    const nums = d.split(/[ML ]+/).filter(Boolean).map(Number);
    expect(nums.length).toBe(2 * 25);
    nums.forEach((v, i) => {
      expect(v).toBeGreaterThanOrEqual(0);
      expect(v).toBeLessThanOrEqual(i % 2 ? THUMB_HEIGHT : THUMB_WIDTH);
    });
    const long = Array.from({ length: 1000 }, (_, i) => ({ t: i, p: [i, Math.sin(i)] as [number, number], v: [1, 0] as [number, number], a: [0, 0] as [number, number] }));
    expect(thumbnailPath(long).split("L").length).toBe(161);
    expect(thumbnailPath([])).toBe("");
  });
});
