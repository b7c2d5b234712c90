import { describe, expect, it } from "vitest";
import fc from "fast-check";
import { nearestT } from "../../../src/input/nearest-t";

describe("nearestT", () => {
  it("finds the foot of the perpendicular on a straight line (closed form)", () => {
    // Line (t, 2t) for t in [0, 10]; nearest point to (5, 0) is t = 1 (projection: (5·1 + 0·2)/5).
    const r = nearestT((t) => [t, 2 * t], 0, 10, [5, 0]);
    expect(r).not.toBeNull();
    expect(Math.abs(r!.t - 1)).toBeLessThan(1e-6);
    expect(Math.abs(r!.distance - Math.sqrt(20))).toBeLessThan(1e-6);
  });

  it("finds the nearest angle on a circle, for any pointer outside it", () => {
    fc.assert(
      fc.property(fc.double({ min: 0.1, max: 6.1, noNaN: true }), fc.double({ min: 1.5, max: 10, noNaN: true }), (angle, radius) => {
        const r = nearestT((t) => [Math.cos(t), Math.sin(t)], 0, 2 * Math.PI, [radius * Math.cos(angle), radius * Math.sin(angle)], 64);
        expect(Math.abs(r!.t - angle)).toBeLessThan(1e-5);
        expect(Math.abs(r!.distance - (radius - 1))).toBeLessThan(1e-9);
      }),
    );
  });

  it("clamps to the interval ends", () => {
    expect(nearestT((t) => [t, 0], 0, 1, [-3, 0])!.t).toBe(0);
    expect(nearestT((t) => [t, 0], 0, 1, [4, 1])!.t).toBeCloseTo(1, 7);
  });

  it("sees inside a span a few denormals wide (its sample step underflows to 0)", () => {
    // A segment from t = 0 to 1e-323 (two denormal steps) drawn from (0, 0) to (4, 0): its middle is t = 5e-324.
    const point = (t: number): [number, number] => [(t / 1e-323) * 4, 0];
    const r = nearestT(point, 0, 1e-323, [2, 0], 48);
    expect(r).toEqual({ t: 5e-324, distance: 0 });
  });

  it("returns null when no point is finite", () => {
    expect(nearestT(() => [NaN, 0], 0, 1, [0, 0])).toBeNull();
  });
});
