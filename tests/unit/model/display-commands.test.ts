import { describe, expect, test } from "vitest";
import { defaultState } from "../../../src/model/defaults";
import {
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
    expect(b.basis).toEqual({ visible: false, quintic: q, cubic: false, scaled: false });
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
