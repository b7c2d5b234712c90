import { describe, expect, it } from "vitest";
import { WHEEL_ZOOM_MAX, shouldZoom, wheelZoomFactor } from "../../../src/input/wheel";

describe("wheelZoomFactor", () => {
  it("is 1 for no delta, > 1 scrolling up, < 1 scrolling down", () => {
    expect(wheelZoomFactor(0, 0)).toBe(1);
    expect(wheelZoomFactor(-100, 0)).toBeGreaterThan(1);
    expect(wheelZoomFactor(100, 0)).toBeLessThan(1);
    expect(wheelZoomFactor(100, 0)).toBeCloseTo(Math.exp(-0.15), 12);
  });

  it("is symmetric: opposite deltas give reciprocal factors", () => {
    expect(wheelZoomFactor(37, 0) * wheelZoomFactor(-37, 0)).toBeCloseTo(1, 12);
  });

  it("is monotone decreasing in deltaY and clamped", () => {
    let prev = Infinity;
    for (let d = -2000; d <= 2000; d += 10) {
      const f = wheelZoomFactor(d, 0);
      expect(f).toBeLessThanOrEqual(prev);
      expect(f).toBeLessThanOrEqual(WHEEL_ZOOM_MAX + 1e-12);
      expect(f).toBeGreaterThanOrEqual(1 / WHEEL_ZOOM_MAX - 1e-12);
      prev = f;
    }
    expect(wheelZoomFactor(1e6, 0)).toBeCloseTo(1 / WHEEL_ZOOM_MAX, 12);
    expect(wheelZoomFactor(-1e6, 0)).toBeCloseTo(WHEEL_ZOOM_MAX, 12);
  });

  it("scales line and page deltas to more than pixels", () => {
    expect(wheelZoomFactor(3, 1)).toBeLessThan(wheelZoomFactor(3, 0));
    expect(wheelZoomFactor(1, 2)).toBeLessThan(wheelZoomFactor(1, 1));
  });

  it("speeds up Ctrl (trackpad pinch) deltas; ignores non-finite", () => {
    expect(wheelZoomFactor(-5, 0, true)).toBeCloseTo(wheelZoomFactor(-50, 0), 12);
    expect(wheelZoomFactor(NaN, 0)).toBe(1);
  });
});

describe("shouldZoom", () => {
  it("zooms only with Ctrl or ⌘: a plain wheel scrolls the page, focused or not", () => {
    expect(shouldZoom(false, false)).toBe(false);
    expect(shouldZoom(true, false)).toBe(true);
    expect(shouldZoom(false, true)).toBe(true);
    expect(shouldZoom(true, true)).toBe(true);
  });
});
