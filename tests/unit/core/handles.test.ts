import { describe, expect, it } from "vitest";
import fc from "fast-check";
import { handlesFromKnots, knotsFromHandles, QuinticSpline, type Knot } from "../../../src/core/index";
import { expectVecClose, vec } from "./helpers";

describe("handles", () => {
  it("knotsFromHandles follows the notes: p0 = q0, v0 = q1 − q0, a0 = q2 − q0, p1 = q3, v1 = q4 − q3, a1 = q5 − q3", () => {
    const [k0, k1] = knotsFromHandles([[0, 0], [1, 0], [1, 2], [4, 1], [5, 3], [2, 2]]);
    expect(k0).toEqual({ t: 0, p: [0, 0], v: [1, 0], a: [1, 2] });
    expect(k1).toEqual({ t: 1, p: [4, 1], v: [1, 2], a: [-2, 1] });
  });

  it("round-trips handles → knots → handles and knots → handles → knots (1 rounding per coordinate)", () => {
    fc.assert(
      fc.property(fc.array(vec(100), { minLength: 6, maxLength: 6 }), (q) => {
        const back = handlesFromKnots(...knotsFromHandles(q));
        expect(back).toHaveLength(6);
        back.forEach((p, i) => expectVecClose(p, q[i], 4e-14 * 100));
      }),
    );
    fc.assert(
      fc.property(fc.array(vec(100), { minLength: 6, maxLength: 6 }), ([p0, v0, a0, p1, v1, a1]) => {
        const k0: Knot = { t: 0, p: p0, v: v0, a: a0 }, k1: Knot = { t: 1, p: p1, v: v1, a: a1 };
        const [b0, b1] = knotsFromHandles(handlesFromKnots(k0, k1));
        for (const [x, y] of [[b0, k0], [b1, k1]] as const) {
          expect(x.t).toBe(y.t);
          expectVecClose(x.p, y.p, 0);
          expectVecClose(x.v, y.v, 8e-14 * 100);
          expectVecClose(x.a, y.a, 8e-14 * 100);
        }
      }),
    );
  });

  it("the curve of knotsFromHandles starts at q0 heading towards q1 and ends at q3", () => {
    const q = [[0, 0], [1, 0], [1, 2], [4, 1], [5, 3], [2, 2]] as const;
    const s = new QuinticSpline(knotsFromHandles(q));
    expectVecClose(s.point(0), [0, 0], 1e-15);
    expectVecClose(s.derivative(0, 1), [1, 0], 1e-14);
    expectVecClose(s.point(1), [4, 1], 1e-14);
  });
});
