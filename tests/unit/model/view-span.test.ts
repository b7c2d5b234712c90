// clampView (src/model/view-span.ts) and its use in setView and parseView.
import fc from "fast-check";
import { runs } from "../runs";
import { describe, expect, test } from "vitest";
import { setView } from "../../../src/model/display-commands";
import { MAX_VIEW, MIN_DRAWN_SPAN, REL_VIEW_SPAN } from "../../../src/model/limits";
import { defaultState } from "../../../src/model/defaults";
import { parseView } from "../../../src/model/parse-state";
import { clampView, isDrawableSpan } from "../../../src/model/view-span";

/** Doubles within ±MAX_VIEW, crowded near round far-away values as well as spread out. */
const coord = fc.oneof(
  fc.double({ min: -MAX_VIEW, max: MAX_VIEW, noNaN: true }),
  fc.tuple(fc.constantFrom(0, 1, -1, 5e8, -5e8, 1e12 - 1, -1e12 + 1), fc.double({ min: -1e-3, max: 1e-3, noNaN: true })).map(([a, d]) => a + d),
);
const interval = fc.tuple(coord, coord).map(([a, b]) => (a <= b ? [a, b] : [b, a]) as [number, number]);
const viewArb = fc.tuple(interval, interval).map(([[xmin, xmax], [ymin, ymax]]) => ({ xmin, xmax, ymin, ymax }));

describe("clampView", () => {
  test("a tiny view far from the origin is widened around its centre", () => {
    const r = clampView({ xmin: 1e12 - 1e-6, xmax: 1e12, ymin: 5e8, ymax: 5e8 + 1e-6 });
    expect(r.clamped).toBe(true);
    expect(r.view.xmax - r.view.xmin).toBeGreaterThanOrEqual(1e3);
    expect(r.view.xmax).toBeLessThanOrEqual(MAX_VIEW);
    expect(r.view.ymax - r.view.ymin).toBeCloseTo(0.5005, 6);
    expect((r.view.ymin + r.view.ymax) / 2).toBeCloseTo(5e8 + 5e-7, 6);
  });

  test("usual views are returned as they are", () => {
    const v = { xmin: -2, xmax: 3, ymin: 1e-7, ymax: 2e-7 };
    expect(clampView(v)).toEqual({ view: v, clamped: false });
    expect(clampView(v).view).toBe(v);
  });

  test("properties: finite, within ±MAX_VIEW, drawable, contains the centre, unchanged when drawable, idempotent", () => {
    fc.assert(
      fc.property(viewArb, (v) => {
        const { view: w, clamped } = clampView(v);
        for (const [lo, hi, lo0, hi0] of [[w.xmin, w.xmax, v.xmin, v.xmax], [w.ymin, w.ymax, v.ymin, v.ymax]]) {
          expect(Number.isFinite(lo) && Number.isFinite(hi)).toBe(true);
          expect(Math.abs(lo)).toBeLessThanOrEqual(MAX_VIEW);
          expect(Math.abs(hi)).toBeLessThanOrEqual(MAX_VIEW);
          expect(hi - lo).toBeGreaterThanOrEqual(Math.max(MIN_DRAWN_SPAN, REL_VIEW_SPAN * Math.max(Math.abs(lo), Math.abs(hi))));
          const centre = lo0 / 2 + hi0 / 2;
          expect(lo).toBeLessThanOrEqual(centre);
          expect(hi).toBeGreaterThanOrEqual(centre);
          if (isDrawableSpan(lo0, hi0)) expect([lo, hi]).toEqual([lo0, hi0]);
        }
        expect(clamped).toBe(!(isDrawableSpan(v.xmin, v.xmax) && isDrawableSpan(v.ymin, v.ymax)));
        expect(clampView(w)).toEqual({ view: w, clamped: false });
      }),
      runs(1000),
    );
  });
});

describe("setView and parseView widen a tiny far view instead of refusing it", () => {
  // (1e12 − 1e-6 would round to 1e12: at 1e12 doubles are 1.2e-4 apart.)
  const tiny = { xmin: 1e12 - 1e-3, xmax: 1e12, ymin: -1e12, ymax: -1e12 + 1e-3 };

  test("setView", () => {
    const s = setView(defaultState(), tiny);
    expect(s.view).toEqual(clampView(tiny).view);
    expect(s.view.xmax - s.view.xmin).toBeGreaterThanOrEqual(1e3);
  });

  test("parseView", () => {
    expect(parseView(tiny)).toEqual({ ok: true, value: clampView(tiny).view });
    // Still refused: non-finite, out of range, degenerate.
    expect(parseView({ ...tiny, xmax: 1e13 }).ok).toBe(false);
    expect(parseView({ ...tiny, xmax: NaN }).ok).toBe(false);
    expect(parseView({ ...tiny, xmax: tiny.xmin }).ok).toBe(false);
  });
});
