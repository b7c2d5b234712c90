import { describe, expect, test } from "vitest";
import { handlesFromKnots, QuinticSpline } from "../../../src/core/index";
import { DEFAULT_HANDLES, defaultKnotTimes, defaultState } from "../../../src/model/defaults";
import { parseState } from "../../../src/model/parse-state";
import { expectValidState } from "./helpers";

describe("defaultState", () => {
  test("is valid: segment, all basis functions, cubic off, t = 0.5, no motion, no chain", () => {
    const s = defaultState();
    expectValidState(s);
    expect(s.mode).toBe("segment");
    expect(s.basis).toEqual({ visible: true, quintic: [true, true, true, true, true, true], cubic: false, scaled: false, derivative: 0, septic: false });
    expect(s.t).toBe(0.5);
    expect(s.motion).toBe(false);
    expect(s.chain).toBeNull();
    expect(parseState(s).ok).toBe(true);
  });

  test("comes from the documented handles", () => {
    const s = defaultState();
    expect(handlesFromKnots(s.knots[0], s.knots[1])).toEqual(DEFAULT_HANDLES);
  });

  test("is a fresh object every time", () => {
    const a = defaultState();
    a.knots[0].p = [9, 9];
    a.basis.quintic[0] = false;
    expect(defaultState().knots[0].p).toEqual([0, 0]);
    expect(defaultState().basis.quintic[0]).toBe(true);
  });

  test("is a visibly bending quintic: it crosses its chord (an S) and no two handles pile up", () => {
    const s = defaultState();
    const c = new QuinticSpline(s.knots);
    const ys = Array.from({ length: 11 }, (_, i) => c.point(i / 10)[1]);
    expect(Math.max(...ys)).toBeGreaterThan(0.5);
    expect(Math.min(...ys)).toBeLessThan(-0.5);
    for (let i = 0; i < 6; i++) {
      for (let j = i + 1; j < 6; j++) {
        const d = Math.hypot(DEFAULT_HANDLES[i][0] - DEFAULT_HANDLES[j][0], DEFAULT_HANDLES[i][1] - DEFAULT_HANDLES[j][1]);
        expect(d).toBeGreaterThan(1.5);
      }
    }
  });

  test("defaultKnotTimes", () => {
    expect(defaultKnotTimes(4)).toEqual([0, 1, 2, 3]);
  });
});
