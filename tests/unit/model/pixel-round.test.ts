import fc from "fast-check";
import { describe, expect, test, vi } from "vitest";
import { defaultState } from "../../../src/model/defaults";
import { moveHandle } from "../../../src/model/edit-handles";
import { handleIds, handlePosition } from "../../../src/model/handles";
import { roundRectToPixel, roundToPixel, roundVecToPixel } from "../../../src/model/pixel-round";
import { PROPERTY_TIMEOUT } from "./helpers";

vi.setConfig({ testTimeout: PROPERTY_TIMEOUT });

/** Significant digits of a finite number as JavaScript prints it (1.25e-7 → 3, 1200 → 2). */
function sigDigits(x: number): number {
  const m = Math.abs(x).toExponential().split("e")[0].replace(".", "").replace(/0+$/, "");
  return Math.max(1, m.length);
}

const scaleArb = fc.double({ min: -6, max: 12, noNaN: true }).map((e) => 10 ** e);

describe("roundToPixel", () => {
  test("examples: 200 px per unit keeps three decimals; 5 px per unit keeps one", () => {
    expect(roundToPixel(1.234567891, 200)).toBe(1.235);
    expect(roundToPixel(-0.0004, 200)).toBe(0);
    expect(Object.is(roundToPixel(-0.0004, 200), -0)).toBe(false);
    expect(roundToPixel(12.3456, 5)).toBe(12.3);
    expect(roundToPixel(123456.7, 0.01)).toBe(123500);
  });

  test("non-finite input or scale gives the value back", () => {
    expect(roundToPixel(1.23456789, 0)).toBe(1.23456789);
    expect(roundToPixel(1.23456789, Number.NaN)).toBe(1.23456789);
    expect(roundToPixel(Number.POSITIVE_INFINITY, 10)).toBe(Number.POSITIVE_INFINITY);
  });

  test("property: within half a pixel, idempotent, ≤ 6 significant digits within 1e5 px of 0", () => {
    fc.assert(
      fc.property(fc.double({ min: -1e7, max: 1e7, noNaN: true }), scaleArb, (x, scale) => {
        const r = roundToPixel(x, scale);
        expect(Math.abs(r - x) * scale).toBeLessThanOrEqual(0.5 + 1e-9);
        expect(roundToPixel(r, scale)).toBe(r);
        if (Math.abs(x) * scale <= 1e5) expect(sigDigits(r)).toBeLessThanOrEqual(6);
      }),
    );
  });

  test("property: a rounded point is within one pixel of the unrounded one", () => {
    fc.assert(
      fc.property(fc.tuple(fc.double({ min: -1e4, max: 1e4, noNaN: true }), fc.double({ min: -1e4, max: 1e4, noNaN: true })), scaleArb, (v, scale) => {
        const r = roundVecToPixel(v, scale);
        expect(Math.hypot(r[0] - v[0], r[1] - v[1]) * scale).toBeLessThanOrEqual(1);
      }),
    );
  });
});

describe("moveHandle with a drag's rounding", () => {
  test("property: every handle lands within one pixel of the pointer, its stored value short", () => {
    const s = defaultState();
    const ids = handleIds(s);
    fc.assert(
      fc.property(fc.nat(ids.length - 1), fc.double({ min: -5, max: 5, noNaN: true }), fc.double({ min: -5, max: 5, noNaN: true }), fc.double({ min: 20, max: 2000, noNaN: true }), (i, x, y, scale) => {
        const id = ids[i];
        const next = moveHandle(s, id, [x, y], (v) => roundVecToPixel(v, scale));
        const at = handlePosition(next, id);
        expect(Math.hypot(at[0] - x, at[1] - y) * scale).toBeLessThanOrEqual(1);
        const stored = next.knots[id.knot][id.kind];
        for (const c of stored) expect(sigDigits(c)).toBeLessThanOrEqual(6);
      }),
    );
  });

  test("without a rounding the value is kept exactly (typed values)", () => {
    const s = defaultState();
    const next = moveHandle(s, { knot: 0, kind: "p" }, [0.123456789012, -1 / 3]);
    expect(next.knots[0].p).toEqual([0.123456789012, -1 / 3]);
  });
});

describe("roundRectToPixel", () => {
  test("each side moves by at most half a pixel and reads in ≤ 6 significant digits", () => {
    fc.assert(
      fc.property(fc.double({ min: -50, max: 50, noNaN: true }), fc.double({ min: -50, max: 50, noNaN: true }), fc.double({ min: 20, max: 2000, noNaN: true }), (a, b, scale) => {
        const r = { xmin: a, xmax: a + 1.5, ymin: b, ymax: b + 0.75 };
        const out = roundRectToPixel(r, scale);
        for (const k of ["xmin", "xmax", "ymin", "ymax"] as const) {
          expect(Math.abs(out[k] - r[k]) * scale).toBeLessThanOrEqual(0.5 + 1e-9);
          expect(sigDigits(out[k])).toBeLessThanOrEqual(6);
        }
      }),
    );
  });
});
