import fc from "fast-check";
import { describe, expect, test, vi } from "vitest";
import { QuinticSpline, type Knot, type Vec2 } from "../../../src/core/index";
import { defaultState } from "../../../src/model/defaults";
import { curveView, fittedView, fitView, fitViewPadded, viewFollowing, viewIncluding } from "../../../src/model/fit-view";
import { handleIds, handlePosition } from "../../../src/model/handles";
import { MAX_COORD, MAX_VIEW, MIN_VIEW_SPAN } from "../../../src/model/limits";
import { PROPERTY_TIMEOUT, deepFreeze, stateArb } from "./helpers";

vi.setConfig({ testTimeout: PROPERTY_TIMEOUT });

describe("fitView", () => {
  test("frames the curve and every handle with a margin", () => {
    fc.assert(
      fc.property(stateArb, fc.option(fc.double({ min: 0.2, max: 5, noNaN: true }), { nil: undefined }), (s0, aspect) => {
        const s = fitView(deepFreeze(s0), aspect);
        const v = s.view;
        const w = v.xmax - v.xmin;
        const h = v.ymax - v.ymin;
        const inset = 0.05 * Math.min(w, h) / (aspect === undefined ? 1 : Math.max(aspect, 1 / aspect));
        const inside = ([x, y]: readonly [number, number]): void => {
          expect(x).toBeGreaterThanOrEqual(v.xmin + inset * 0.5);
          expect(x).toBeLessThanOrEqual(v.xmax - inset * 0.5);
          expect(y).toBeGreaterThanOrEqual(v.ymin + inset * 0.5);
          expect(y).toBeLessThanOrEqual(v.ymax - inset * 0.5);
        };
        for (const id of handleIds(s)) inside(handlePosition(s, id));
        const spline = new QuinticSpline(s.knots);
        const t0 = s.knots[0].t, t1 = s.knots[s.knots.length - 1].t;
        for (let i = 0; i <= 50; i++) inside(spline.point(t0 + ((t1 - t0) * i) / 50));
        if (aspect !== undefined) expect(Math.abs(w / h - aspect)).toBeLessThanOrEqual(1e-6 * aspect);
      }),
    );
  });

  test("the default view has an 8% margin around the handles", () => {
    const v = defaultState().view;
    // Handles span x ∈ [0, 5], y ∈ [−3, 5]; the curve lies inside; margin 0.08 × 8.
    expect(v.xmin).toBeCloseTo(-0.64, 12);
    expect(v.xmax).toBeCloseTo(5.64, 12);
    expect(v.ymin).toBeCloseTo(-3.64, 12);
    expect(v.ymax).toBeCloseTo(5.64, 12);
  });

  test("never degenerate, always finite, even for extreme data", () => {
    const zero: Knot[] = [
      { t: 0, p: [3, 3], v: [0, 0], a: [0, 0] },
      { t: 1, p: [3, 3], v: [0, 0], a: [0, 0] },
    ];
    const z = fittedView(zero);
    expect(z.xmax - z.xmin).toBeGreaterThanOrEqual(MIN_VIEW_SPAN);
    expect(z.xmin).toBeLessThan(3);
    const M = MAX_COORD;
    const huge: Knot[] = [
      { t: -M, p: [M, -M], v: [M, M], a: [-M, M] },
      { t: M, p: [-M, M], v: [M, -M], a: [M, M] },
    ];
    const far: Knot[] = [
      { t: 0, p: [M, M], v: [0, 0], a: [0, 0] },
      { t: 1e-9, p: [M, M], v: [0, 0], a: [0, 0] },
    ];
    for (const ks of [huge, far]) {
      for (const aspect of [undefined, 1e-9, 1e9, 1.5]) {
        const v = fittedView(ks, aspect);
        for (const x of Object.values(v)) {
          expect(Number.isFinite(x)).toBe(true);
          expect(Math.abs(x)).toBeLessThanOrEqual(MAX_VIEW);
        }
        expect(v.xmin).toBeLessThan(v.xmax);
        expect(v.ymin).toBeLessThan(v.ymax);
      }
    }
  });

  test("ignores an unusable aspect", () => {
    const s = defaultState();
    for (const a of [0, -1, NaN, Infinity]) expect(fitView(s, a).view).toEqual(s.view);
  });
});

describe("curveView", () => {
  test("frames the curve and the given points but not far handles (exercise 1's accelerations)", () => {
    const knots = [
      { t: 0, p: [0, 0] as const, v: [1, 0] as const, a: [0, 500] as const },
      { t: 1, p: [2, 0] as const, v: [1, 0] as const, a: [0, -500] as const },
    ];
    const points: [number, number][] = [[0.5, 0.3], [1.5, -0.3]];
    const v = curveView(knots, points);
    for (const [x, y] of [...points, [0, 0], [2, 0]]) {
      expect(x).toBeGreaterThan(v.xmin);
      expect(x).toBeLessThan(v.xmax);
      expect(y).toBeGreaterThan(v.ymin);
      expect(y).toBeLessThan(v.ymax);
    }
    const all = fittedView(knots);
    expect(v.ymax - v.ymin).toBeLessThan((all.ymax - all.ymin) / 10);
    expect(all.ymax).toBeGreaterThan(500);
  });
});

describe("viewIncluding (Add segment) and viewFollowing (arrow keys)", () => {
  const view = { xmin: -1, xmax: 6, ymin: -4, ymax: 6 };
  test("a view that already holds the knots is kept; else it grows to hold them all, keeping what it showed", () => {
    const s = defaultState();
    expect(viewIncluding(fittedView(s.knots), s.knots)).toEqual(fittedView(s.knots));
    const far: Knot[] = [s.knots[1], { t: 2, p: [20, 1], v: [1, 0], a: [0, 0] }];
    const v = viewIncluding(view, far);
    expect(v.xmax).toBeGreaterThan(21);
    expect(v.xmin).toBe(view.xmin);
    const b = fittedView(far);
    expect(v.xmin <= b.xmin && v.xmax >= b.xmax && v.ymin <= b.ymin && v.ymax >= b.ymax).toBe(true);
  });

  test("property: the followed point ends inside the shifted view; the size never changes", () => {
    fc.assert(
      fc.property(fc.double({ min: -100, max: 100, noNaN: true }), fc.double({ min: -100, max: 100, noNaN: true }), (x, y) => {
        const v = viewFollowing(view, view, [x, y]);
        expect(v.xmax - v.xmin).toBeCloseTo(7, 9);
        expect(v.ymax - v.ymin).toBeCloseTo(10, 9);
        expect(x).toBeGreaterThanOrEqual(v.xmin - 1e-9);
        expect(x).toBeLessThanOrEqual(v.xmax + 1e-9);
        expect(y).toBeGreaterThanOrEqual(v.ymin - 1e-9);
        expect(y).toBeLessThanOrEqual(v.ymax + 1e-9);
        if (x > 0 && x < 5 && y > -3 && y < 5) expect(v).toBe(view);
      }),
    );
  });
});

describe("fitViewPadded", () => {
  test("keeps the pad free in pixels on every side, at the canvas's aspect", () => {
    fc.assert(
      fc.property(stateArb, fc.integer({ min: 120, max: 1600 }), fc.integer({ min: 120, max: 1200 }), (s0, width, height) => {
        const s = fitViewPadded(deepFreeze(s0), width, height, 24);
        const v = s.view;
        for (const x of [v.xmin, v.xmax, v.ymin, v.ymax]) expect(Number.isFinite(x)).toBe(true);
        const k = (v.xmax - v.xmin) / width; // world units per px
        // the corners are doubles: each is within half an ulp of its magnitude, so a small view
        // far from the origin (span 1e-5 at x = −100) has its aspect only to ~1e-9 (seed 1107215233)
        const ulp = Math.max(...[v.xmin, v.xmax, v.ymin, v.ymax].map(Math.abs)) * Number.EPSILON;
        expect(Math.abs((v.ymax - v.ymin) / height - k)).toBeLessThanOrEqual(1e-9 * k + (4 * ulp) / Math.min(width, height));
        const plain = fitView(s0, (width - 48) / (height - 48)).view;
        // Unless extreme data made it fall back, the plain fit sits 24 px inside on every side.
        if (Math.max(v.xmax - v.xmin, v.ymax - v.ymin) < MAX_VIEW / 2) {
          for (const [a, b] of [[plain.xmin - v.xmin, 24], [v.xmax - plain.xmax, 24], [plain.ymin - v.ymin, 24], [v.ymax - plain.ymax, 24]]) {
            expect(a / k).toBeCloseTo(b, 3);
          }
        }
      }),
    );
  });

  test("seed 1107215233 (fuzz): a curve 1.5e-5 long at x = −100 on a 120 × 120 stage keeps its aspect to the corners' rounding", () => {
    const s0 = { ...defaultState(), mode: "piecewise" as const, knots: [
      { t: 0, p: [-99.99998993097094, 0] as Vec2, v: [0, 0] as Vec2, a: [0, 0] as Vec2 },
      { t: 0.25, p: [-99.99998532947883, 0] as Vec2, v: [0, 0] as Vec2, a: [0, 0] as Vec2 },
    ] };
    const v = fitViewPadded(s0, 120, 120, 24).view;
    const k = (v.xmax - v.xmin) / 120;
    expect(Math.abs((v.ymax - v.ymin) / 120 - k)).toBeLessThanOrEqual(1e-9 * k + (4 * 100 * Number.EPSILON) / 120);
    expect(v.xmin).toBeLessThan(-99.99998993097094);
    expect(v.xmax).toBeGreaterThan(-99.99998532947883);
  });

  test("the default state on a 372 × 279 phone stage: 24 px round the 8% margin", () => {
    const v = fitViewPadded(defaultState(), 372, 279, 24).view;
    const inner = fitView(defaultState(), 324 / 231).view;
    const k = (inner.ymax - inner.ymin) / 231;
    expect(inner.ymax + 24 * k).toBeCloseTo(v.ymax, 9);
    expect(v.xmax - v.xmin).toBeCloseTo(372 * k, 9);
  });
});
