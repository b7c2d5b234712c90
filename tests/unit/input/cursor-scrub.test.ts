import { describe, expect, it } from "vitest";
import { scrubCursorT } from "../../../src/input/cursor-scrub";
import type { Vec2 } from "../../../src/input/types";

/** A chain of straight unit segments along x (knots at t = 0..n), screen = world × 100. */
function line(n: number) {
  return {
    knots: Array.from({ length: n + 1 }, (_, t) => ({ t })),
    point: (t: number): Vec2 => [t, 0],
    segmentIndex: (t: number) => Math.min(n - 1, Math.max(0, Math.floor(t))),
  };
}
const screen = (p: Vec2): Vec2 => [p[0] * 100, p[1] * 100];

describe("scrubCursorT", () => {
  it("follows the pointer along the curve: the foot of the perpendicular (closed form t = x/100)", () => {
    expect(scrubCursorT(line(5), screen, [230, 40], 2.1)).toBeCloseTo(2.3, 6);
    expect(scrubCursorT(line(5), screen, [310, -15], 2.9)).toBeCloseTo(3.1, 6); // into the next segment
  });

  it("looks only at the cursor's segment and its neighbours: a pointer far along stops at their end", () => {
    expect(scrubCursorT(line(10), screen, [800, 0], 1.5)).toBeCloseTo(3, 6);
  });

  it("keeps t when nothing is finite", () => {
    expect(scrubCursorT({ ...line(2), point: () => [NaN, 0] }, screen, [10, 0], 0.5)).toBe(0.5);
  });
});
