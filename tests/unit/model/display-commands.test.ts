import { describe, expect, test } from "vitest";
import { defaultState } from "../../../src/model/defaults";
import {
  setArrows,
  setBasis,
  setCubic,
  setCursor,
  setMotion,
  setView,
  toggleBasisFunction,
} from "../../../src/model/display-commands";
import { deepFreeze } from "./helpers";

describe("display commands", () => {
  const s = deepFreeze(defaultState());

  test("setBasis changes only the given fields and copies quintic", () => {
    const q = [true, false, true, false, true, false];
    const b = setBasis(s, { quintic: q, visible: false });
    expect(b.basis).toEqual({ visible: false, quintic: q, cubic: false, scaled: false, derivative: 0, septic: false });
    expect(b.basis.quintic).not.toBe(q);
    expect(b.knots).toBe(s.knots);
    expect(setBasis(s, { quintic: [true] }).basis.quintic).toEqual(s.basis.quintic);
    expect(setBasis(s, { scaled: true }).basis).toEqual({ ...s.basis, scaled: true });
  });

  test("toggleBasisFunction flips one function", () => {
    expect(toggleBasisFunction(s, 2).basis.quintic).toEqual([true, true, false, true, true, true]);
    expect(toggleBasisFunction(toggleBasisFunction(s, 2), 2).basis).toEqual(s.basis);
    expect(toggleBasisFunction(s, 6)).toBe(s);
  });

  test("setCubic and setMotion", () => {
    expect(setCubic(s, true).basis.cubic).toBe(true);
    expect(setCubic(s, true).basis.quintic).toBe(s.basis.quintic);
    expect(setMotion(s, true).motion).toBe(true);
  });

  test("setBasis: the derivative shown (0, 1, 2; anything else ignored) and the septic overlay; setArrows", () => {
    expect(setBasis(s, { derivative: 2 }).basis).toEqual({ ...s.basis, derivative: 2 });
    expect(setBasis(setBasis(s, { derivative: 1 }), { derivative: 3 as never }).basis.derivative).toBe(1);
    expect(setBasis(s, { septic: true }).basis).toEqual({ ...s.basis, septic: true });
    expect(setBasis(s, { septic: true }).knots).toBe(s.knots);
    expect(setArrows(s, true).arrows).toBe(true);
    expect(setArrows(setArrows(s, true), false)).toEqual(s);
  });

  test("setView accepts proper rectangles only", () => {
    expect(setView(s, { xmin: -1, xmax: 1, ymin: 0, ymax: 2 }).view).toEqual({ xmin: -1, xmax: 1, ymin: 0, ymax: 2 });
    for (const bad of [
      { xmin: 1, xmax: 1, ymin: 0, ymax: 2 },
      { xmin: 0, xmax: 1, ymin: 3, ymax: 2 },
      { xmin: NaN, xmax: 1, ymin: 0, ymax: 2 },
      { xmin: 0, xmax: Infinity, ymin: 0, ymax: 2 },
      { xmin: 0, xmax: 1e13, ymin: 0, ymax: 2 },
    ]) {
      expect(setView(s, bad)).toBe(s);
    }
  });

  test("setCursor clamps into the range", () => {
    expect(setCursor(s, 0.25).t).toBe(0.25);
    expect(setCursor(s, -3).t).toBe(0);
    expect(setCursor(s, 7).t).toBe(1);
    expect(setCursor(s, Infinity).t).toBe(1);
    expect(setCursor(s, NaN)).toBe(s);
    expect(Object.is(setCursor(s, -0).t, -0)).toBe(false);
  });
});
