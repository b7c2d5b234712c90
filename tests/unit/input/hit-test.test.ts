import { describe, expect, it } from "vitest";
import { HIT_RADIUS, hitCurve, hitTest } from "../../../src/input/hit-test";
import type { HandleId } from "../../../src/model/state";

const p0: HandleId = { knot: 0, kind: "p" };
const v0: HandleId = { knot: 0, kind: "v" };
const a0: HandleId = { knot: 0, kind: "a" };

describe("hitTest", () => {
  it("has a 44 px target", () => {
    expect(HIT_RADIUS).toBe(22);
  });

  it("returns null for no handles", () => {
    expect(hitTest([], [0, 0])).toBeNull();
  });

  it("picks the nearest handle within the radius", () => {
    const pts = [
      { id: p0, screen: [100, 100] as const },
      { id: v0, screen: [120, 100] as const },
      { id: a0, screen: [300, 300] as const },
    ];
    expect(hitTest(pts, [108, 100])).toBe(p0);
    expect(hitTest(pts, [112, 101])).toBe(v0);
    expect(hitTest(pts, [290, 310])).toBe(a0);
    expect(hitTest(pts, [200, 200])).toBeNull();
  });

  it("includes the radius boundary and excludes beyond it", () => {
    const pts = [{ id: p0, screen: [0, 0] as const }];
    expect(hitTest(pts, [22, 0])).toBe(p0);
    expect(hitTest(pts, [22.001, 0])).toBeNull();
    expect(hitTest(pts, [3, 4], 5)).toBe(p0);
    expect(hitTest(pts, [3, 4.01], 5)).toBeNull();
  });

  it("on a tie picks the later (drawn on top)", () => {
    const pts = [
      { id: p0, screen: [0, 0] as const },
      { id: v0, screen: [0, 0] as const },
    ];
    expect(hitTest(pts, [1, 1])).toBe(v0);
  });

  it("ignores non-finite positions", () => {
    expect(hitTest([{ id: p0, screen: [NaN, 0] as const }], [0, 0])).toBeNull();
  });
});

describe("hitCurve", () => {
  const line = new Float64Array([0, 0, 100, 0, 100, 100]);

  it("projects onto the nearest segment", () => {
    const h = hitCurve(line, [25, 5], 22)!;
    expect(h.index).toBe(0);
    expect(h.fraction).toBeCloseTo(0.25, 12);
    expect(h.distance).toBeCloseTo(5, 12);
    const k = hitCurve(line, [110, 60], 22)!;
    expect(k.index).toBe(1);
    expect(k.fraction).toBeCloseTo(0.6, 12);
    expect(k.distance).toBeCloseTo(10, 12);
  });

  it("clamps the fraction to the segment's ends", () => {
    const h = hitCurve(line, [-10, 0], 22)!;
    expect(h).toMatchObject({ index: 0, fraction: 0 });
    expect(h.distance).toBeCloseTo(10, 12);
  });

  it("reports a shared vertex as the end of the earlier segment", () => {
    expect(hitCurve(line, [105, -5], 22)).toMatchObject({ index: 0, fraction: 1 });
  });

  it("returns null beyond the radius, for fewer than two vertices", () => {
    expect(hitCurve(line, [50, 30], 22)).toBeNull();
    expect(hitCurve(line, [50, 22], 22)).not.toBeNull();
    expect(hitCurve(new Float64Array([0, 0]), [0, 0], 22)).toBeNull();
    expect(hitCurve(new Float64Array(0), [0, 0], 22)).toBeNull();
  });

  it("handles zero-length segments", () => {
    const h = hitCurve(new Float64Array([5, 5, 5, 5]), [8, 9], 22)!;
    expect(h).toMatchObject({ index: 0, fraction: 0 });
    expect(h.distance).toBeCloseTo(5, 12);
  });
});
