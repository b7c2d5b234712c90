import fc from "fast-check";
import { describe, expect, test, vi } from "vitest";
import { QuinticSpline } from "../../../src/core/index";
import { defaultState } from "../../../src/model/defaults";
import { moveHandle } from "../../../src/model/edit-handles";
import { addSegment } from "../../../src/model/knot-commands";
import { setMode } from "../../../src/model/mode";
import { parseState } from "../../../src/model/parse-state";
import type { AppState } from "../../../src/model/state";
import { PROPERTY_TIMEOUT, chainArb, deepFreeze, expectClose, stateArb } from "./helpers";

vi.setConfig({ testTimeout: PROPERTY_TIMEOUT });

function piecewise(knots: AppState["knots"]): AppState {
  return { ...defaultState(), mode: "piecewise", knots, t: knots[0].t };
}

describe("setMode", () => {
  test("the same mode returns the state itself", () => {
    const s = defaultState();
    expect(setMode(s, "segment")).toBe(s);
  });

  test("segment → piecewise without a chain keeps the two knots at t = 0, 1", () => {
    const s = deepFreeze(defaultState());
    const p = setMode(s, "piecewise");
    expect(p.mode).toBe("piecewise");
    expect(p.knots).toEqual(s.knots);
    expect(p.chain).toBeNull();
    expect(p.t).toBe(0.5);
  });

  test("piecewise → segment shows the chain's first segment, same curve, and keeps the chain", () => {
    fc.assert(
      fc.property(chainArb(), fc.double({ min: 0, max: 1, noNaN: true }), (knots, tau) => {
        const p = deepFreeze(piecewise(knots));
        const s = setMode(p, "segment");
        expect(s.mode).toBe("segment");
        expect(s.knots.map((k) => k.t)).toEqual([0, 1]);
        expect(s.chain).toEqual(knots);
        const h = knots[1].t - knots[0].t;
        const unit = new QuinticSpline(s.knots);
        const chain = new QuinticSpline(knots);
        expectClose(unit.point(tau), chain.point(knots[0].t + tau * h), 1e-9);
        expect(parseState(s).ok).toBe(true);
      }),
    );
  });

  test("piecewise → segment → piecewise is exact", () => {
    fc.assert(
      fc.property(chainArb(), (knots) => {
        const p = deepFreeze(piecewise(knots));
        const back = setMode(setMode(p, "segment"), "piecewise");
        expect(back.knots).toEqual(p.knots);
        expect(back.chain).toBeNull();
        expect(Math.abs(back.t - p.t)).toBeLessThanOrEqual(1e-9 * (1 + Math.abs(p.t)));
      }),
    );
  });

  test("segment → piecewise → segment keeps the segment (to rounding) and the chain", () => {
    fc.assert(
      fc.property(stateArb, (s0) => {
        const s = deepFreeze(setMode(s0, "segment"));
        const back = setMode(setMode(s, "piecewise"), "segment");
        expect(back.chain).toEqual(setMode(s, "piecewise").knots);
        for (let i = 0; i < 2; i++) {
          expect(back.knots[i].p).toEqual(s.knots[i].p);
          expectClose(back.knots[i].v, s.knots[i].v, 1e-12);
          expectClose(back.knots[i].a, s.knots[i].a, 1e-12);
        }
        expect(Math.abs(back.t - s.t)).toBeLessThanOrEqual(1e-9);
      }),
    );
  });

  test("an edited segment replaces the chain's first segment, the rest untouched", () => {
    fc.assert(
      fc.property(chainArb(), fc.double({ min: -5, max: 5, noNaN: true }), (knots, dx) => {
        const s = setMode(piecewise(knots), "segment");
        const edited = deepFreeze(moveHandle(s, { knot: 1, kind: "v" }, [s.knots[1].p[0] + s.knots[1].v[0] + dx, 0]));
        const p = setMode(edited, "piecewise");
        expect(p.knots.slice(2)).toEqual(knots.slice(2));
        expect(p.knots.map((k) => k.t)).toEqual(knots.map((k) => k.t));
        expect(p.knots[0]).toEqual(knots[0]);
        const unit = new QuinticSpline(edited.knots);
        const chain = new QuinticSpline(p.knots);
        const h = knots[1].t - knots[0].t;
        for (const tau of [0, 0.25, 0.5, 0.75, 1]) expectClose(chain.point(knots[0].t + tau * h), unit.point(tau), 1e-9);
      }),
    );
  });

  test("a longer chain built in piecewise mode survives a visit to segment mode", () => {
    const p = addSegment(addSegment(defaultState()));
    expect(setMode(setMode(p, "segment"), "piecewise")).toEqual(p);
  });
});
